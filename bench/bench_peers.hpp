// Native peer engines for the kernel benchmarks, built from the cross-validation's PeerRobot
// (tests/peers/support/peer_robot.hpp: the very RobotDescription recoverdyn derives from, at the
// design symbols' defaults) with the same construction as tests/peers/support/{mujoco,dart,kdl}_peer.cpp.
// Each engine exposes the four timed operations on preallocated storage, through the engine's
// leanest public calls (no allocation, no stage the quantity does not need), so that the
// comparison favours the peer, not recoverdyn:
//   mass_matrix        H(q)                 (free-joint bases: the full (6+N)^2 H)
//   inverse_dynamics   tau = H qdd + C qd + g
//   forward_dynamics   qdd = H^-1 (tau - C qd - g)
// State vectors are the engine's own (free joint first); q holds the joint angles only, and the
// base pose is fixed at the benchmark's pose.
#pragma once

#include "tests/peers/support/peer_robot.hpp"

#include <memory>
#include <string>

namespace recoverdyn::bench {

class BenchEngine {
 public:
  virtual ~BenchEngine() = default;
  virtual std::string name() const = 0;
  virtual int velocity_dim() const = 0;
  // The state used by the next calls (not timed separately; every timed call sets it, since
  // engines cache position-dependent stages).
  virtual void mass_matrix(const double* q, double* H) = 0;
  virtual void inverse_dynamics(const double* q, const double* nu, const double* nud, double* tau) = 0;
  virtual void forward_dynamics(const double* q, const double* nu, const double* tau, double* nud) = 0;
};

std::unique_ptr<BenchEngine> make_mujoco_engine(const peers::PeerRobot& robot);
std::unique_ptr<BenchEngine> make_dart_engine(const peers::PeerRobot& robot);
std::unique_ptr<BenchEngine> make_kdl_engine(const peers::PeerRobot& robot);  // fixed bases only

}  // namespace recoverdyn::bench
