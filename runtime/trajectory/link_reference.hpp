// Desired link motion q_d(t), qd_d, qdd_d for the paper 2 controllers, with optional states of
// their own (integrated by the simulator with the controller):
//   QuinticLinkReference   joint-space quintic (Example 1)
//   FreeFloatingPathReference  Cartesian path following on a free-floating base (Example 2,
//     Fig. 11): the desired joint rates come from the desired end-effector velocity through the
//     generalized Jacobian J* with angular-momentum conservation (zero momentum). Its state is
//     the reference motion itself, (q_d, theta0_d): a rigid-joint kinematic model of the robot
//     (theta_m = q, theta_m_dot = q_dot: the rotor terms of J* and of the momentum map are kept
//     with the gear output following its link) driven along the path:
//         qd_d = (R(theta0_d) J*_rigid(q_d))_xy^-1 (v_d(t) + k_path (x_d(t) - x(q_d, theta0_d)))
//         theta0_d_dot = w0(q_d, qd_d)      (momentum map, eq. 48)
//     qdd_d is the central time difference of qd_d along that ODE (O(h^2), h = 1e-4 s).
//     The controller tracks q_d; the spacecraft attitude is not controlled, so the end effector
//     is on the path when q = q_d and the rotors' contribution to the momentum (theta_m_dot - q_dot
//     times n I_m, about 1e-7 of the links') is negligible (paper 2 after eq. 48).
#pragma once

#include "runtime/control/controller.hpp"
#include "runtime/model/robot_model.hpp"
#include "runtime/trajectory/trajectory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::runtime {

struct LinkReferenceSample {
  Vector q, qd, qdd;                        // link coordinates (motor_count entries)
  std::optional<Eigen::Vector2d> ee_desired;  // Cartesian references: x_d(t), inertial
};

class LinkReference {
 public:
  virtual ~LinkReference() = default;
  virtual std::string description() const = 0;
  virtual int state_size() const { return 0; }
  virtual Vector initial_state(const Vector& /*q0*/) const { return Vector(); }
  virtual ControlResult sample(double t, const Vector& z, LinkReferenceSample& out) const = 0;
  virtual void state_derivative(double /*t*/, const Vector& /*z*/, Vector& dz) const { dz.resize(0); }
  virtual bool cartesian() const { return false; }
};

class QuinticLinkReference : public LinkReference {
 public:
  explicit QuinticLinkReference(JointQuintic motion) : motion_(std::move(motion)) {}
  std::string description() const override;
  ControlResult sample(double t, const Vector& z, LinkReferenceSample& out) const override;
  const JointQuintic& motion() const { return motion_; }

 private:
  JointQuintic motion_;
};

class FreeFloatingPathReference : public LinkReference {
 public:
  // Planar free-floating robots (with or without motors). q0: full coordinates at t = 0;
  // theta0: initial base attitude. Singular (dynamic singularity) when the 2 x N Jacobian's
  // |det| falls below singular_threshold times the product of its column norms.
  FreeFloatingPathReference(const RobotModel& model, CirclePath path, double theta0, double path_gain = 0,
                            double singular_threshold = 1e-6);
  std::string description() const override;
  int state_size() const override;
  Vector initial_state(const Vector& q0) const override;
  ControlResult sample(double t, const Vector& z, LinkReferenceSample& out) const override;
  void state_derivative(double t, const Vector& z, Vector& dz) const override;
  bool cartesian() const override { return true; }
  const CirclePath& path() const { return path_; }

  // Full coordinates of the rigid-joint configuration with links q_links (theta_m = q).
  Vector rigid_configuration(const Vector& q_links) const;
  // Inertial end-effector position (system CM at the origin) of full coordinates q at attitude theta0.
  Eigen::Vector2d end_effector(const Vector& q, double theta0) const;
  // Newton's method from the guess: full coordinates (theta_m = q) that put the end effector on
  // the path's start point at attitude theta0. Throws std::runtime_error if it does not converge.
  Vector start_configuration(const Vector& q_guess) const;

 private:
  const RobotModel& model_;
  CirclePath path_;
  double theta0_, gain_, threshold_;
  int links_, first_link_;
  // qd_d and theta0_d_dot at (t, z); false when singular.
  bool rates(double t, const Vector& z, Vector& qd_links, double& theta0_dot, std::string* why) const;
};

}  // namespace recoverdyn::runtime
