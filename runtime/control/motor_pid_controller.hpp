// Paper 2 eq. (34): motor-side PID on the gear-output angles,
//     tau_m = Kp e_m + Kd e_m_dot + KI int_0^t e_m dt,   e_m = theta_m,d - theta_m   (34a, 34b),
// with theta_m,d = q_d(t) (undeflected drive at the desired link angle) and the generalized force
// N tau_m on the motor coordinates (eq. 19c). Optionally, on an attitude-controlled base (eq. 27),
// the reaction-wheel attitude PID of eq. (41b),
//     tau_rw = kp (theta0_d - theta0) + kd (theta0_d_dot - theta0_dot) + ki int (theta0_d - theta0) dt,
// on the theta0 coordinate (theta0_d constant, theta0_d_dot = 0). The integrals are controller
// states. Signs: a positive tau_m turns theta_m positively (Q = n tau, eq. 19c), so (34) is
// negative feedback as printed; likewise (41b) with (41a).
#pragma once

#include "runtime/control/stateful_controller.hpp"
#include "runtime/trajectory/link_reference.hpp"

#include <memory>
#include <optional>

namespace recoverdyn::runtime {

struct ReactionWheelGains {
  double kp = 0, kd = 0, ki = 0;  // N m/rad, N m s/rad, N m/(rad s)
  double set_point = 0;           // theta0_d (rad)
};

struct MotorPidGains {
  Vector kp, kd, ki;  // per motor (N m/rad, N m s/rad, N m/(rad s)), motor-torque side
  std::optional<ReactionWheelGains> reaction_wheel;
};

class MotorPidController : public StatefulController {
 public:
  // Throws std::invalid_argument unless the robot has motors (and, with a reaction wheel, an
  // attitude-controlled base).
  MotorPidController(const RobotModel& model, MotorPidGains gains, std::shared_ptr<const LinkReference> reference);
  std::string description() const override;
  int state_size() const override;
  Vector initial_state(const Vector& q0, const Vector& qd0) const override;
  ControlResult compute_with_state(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& tau) const override;
  void state_derivative(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& dz) const override;
  // Exact: (34) and (41b) are linear in (q, qd, z); in t only through the reference, so
  // d tau_m/dt = Kp qd_d + Kd qdd_d and, for the integral states (zdot = e_m), d zdot/dt = qd_d.
  ControlResult jacobian(double t, const Vector& q, const Vector& qd, const Vector& z, ControlJacobian& J) const override;
  bool exact_jacobian() const override { return true; }
  std::vector<std::string> output_columns() const override;
  std::vector<double> outputs(double t, const Vector& q, const Vector& qd, const Vector& z) const override;

 private:
  const RobotModel& model_;
  MotorPidGains gains_;
  std::shared_ptr<const LinkReference> reference_;
  Matrix input_;  // N
  int motors_, first_motor_;
};

}  // namespace recoverdyn::runtime
