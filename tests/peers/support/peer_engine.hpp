// What the cross-validation needs from an independent dynamics engine: its joint-space (or
// floating-base) mass matrix and bias C(q, nu) nu + g(q) at a state given in the engine's own
// velocity convention, and the exact map from recoverdyn's base twist to that convention.
#pragma once

#include <Eigen/Dense>

#include <string>

namespace recoverdyn::peers {

// Pose of the base frame (origin = base CM) in the world; ignored for fixed bases.
struct BasePose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // base frame -> world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

using Matrix6d = Eigen::Matrix<double, 6, 6>;

class PeerEngine {
 public:
  virtual ~PeerEngine() = default;
  virtual std::string name() const = 0;
  // Generalized velocity dimension: 6 + N for a free-joint base, N for a fixed base.
  virtual int velocity_dim() const = 0;
  // q: joint angles; nu: the engine's generalized velocity (base part first, if any).
  virtual void set_state(const BasePose& base, const Eigen::VectorXd& q, const Eigen::VectorXd& nu) = 0;
  virtual Eigen::MatrixXd mass_matrix() = 0;  // at the last set_state
  virtual Eigen::VectorXd bias() = 0;         // C nu + g at the last set_state
  // Engine base velocity = map * [v; w], with v the velocity of the base frame origin and w the
  // angular velocity, both in the base frame (recoverdyn's base twist).
  virtual Matrix6d base_velocity_map(const BasePose& base) const = 0;
  // Time derivative of that map along a motion whose base-frame angular velocity is w.
  virtual Matrix6d base_velocity_map_rate(const BasePose& base, const Eigen::Vector3d& w) const = 0;
};

}  // namespace recoverdyn::peers
