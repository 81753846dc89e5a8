// inverse_dynamics_with_drives (Khalil's customized Newton-Euler with SYMORO's drive and load data)
// for the RX-90: the drive terms are exactly IA_j qdd_j + FV_j qd_j + FS_j sign(qd_j) on top of the
// rigid-body inverse dynamics (itself cross-checked against the Lagrangian model in
// test_generated_kernels.cpp), and the environment's wrench on link 6 enters as -J^T w: a pure
// moment about z6 (joint 6's axis, modified DH) costs joint 6 exactly -CZ6, a force at the
// wrist centre (the common origin of frames 4, 5, 6) no torque on joints 4-6, and the wrench term is
// linear in the wrench.
#include "generated/rx90_general/rx90_general.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

namespace rx90 = recoverdyn::generated::rx90_general;

namespace {
using Vec6 = std::array<double, 6>;
Vec6 with_drives(const Vec6& q, const Vec6& qd, const Vec6& qdd, const rx90::Parameters& p) {
  Vec6 tau{};
  rx90::inverse_dynamics_with_drives(q.data(), qd.data(), qdd.data(), tau.data(), p);
  return tau;
}
}  // namespace

TEST_CASE("RX-90 inverse dynamics with drives: friction, rotor inertia and the link-6 wrench", "[codegen][drives]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    Vec6 q, qd, qdd;
    for (int i = 0; i < 6; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    rx90::Parameters p;
    Vec6 rigid{};
    rx90::inverse_dynamics(q.data(), qd.data(), qdd.data(), rigid.data(), p);
    const Vec6 tau = with_drives(q, qd, qdd, p);
    const double IA[6] = {p.IA1, p.IA2, p.IA3, p.IA4, p.IA5, p.IA6};
    const double FV[6] = {p.FV1, p.FV2, p.FV3, p.FV4, p.FV5, p.FV6};
    const double FS[6] = {p.FS1, p.FS2, p.FS3, p.FS4, p.FS5, p.FS6};
    for (int j = 0; j < 6; ++j) {
      const double sign = qd[j] > 0 ? 1.0 : (qd[j] < 0 ? -1.0 : 0.0);
      CHECK(tau[j] - rigid[j] == Approx(IA[j] * qdd[j] + FV[j] * qd[j] + FS[j] * sign).margin(1e-10));
    }

    // Pure moment about z6.
    rx90::Parameters moment = p;
    moment.CZ6 = u(rng);
    const Vec6 with_moment = with_drives(q, qd, qdd, moment);
    CHECK(with_moment[5] - tau[5] == Approx(-moment.CZ6).margin(1e-10));

    // Force at the wrist centre: no torque on the wrist joints; linear in the wrench.
    rx90::Parameters force = p, both = p;
    force.FX6 = u(rng), force.FY6 = u(rng), force.FZ6 = u(rng);
    both.FX6 = force.FX6, both.FY6 = force.FY6, both.FZ6 = force.FZ6, both.CZ6 = moment.CZ6;
    const Vec6 with_force = with_drives(q, qd, qdd, force), with_both = with_drives(q, qd, qdd, both);
    for (int j = 3; j < 6; ++j) CHECK(with_force[j] - tau[j] == Approx(0.0).margin(1e-10));
    for (int j = 0; j < 6; ++j)
      CHECK(with_both[j] - tau[j] == Approx((with_force[j] - tau[j]) + (with_moment[j] - tau[j])).margin(1e-10));
    double moved = 0;
    for (int j = 0; j < 3; ++j) moved += std::abs(with_force[j] - tau[j]);
    CHECK(moved > 1e-6);  // the force does load the arm joints
  }
}
