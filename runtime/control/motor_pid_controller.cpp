#include "runtime/control/motor_pid_controller.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace recoverdyn::runtime {

MotorPidController::MotorPidController(const RobotModel& model, MotorPidGains gains,
                                       std::shared_ptr<const LinkReference> reference)
    : model_(model), gains_(std::move(gains)), reference_(std::move(reference)) {
  if (!model.flexible()) throw std::invalid_argument("the motor PID (paper 2 eq. 34) needs a robot with motors on its joints");
  motors_ = model.motor_count();
  first_motor_ = model.first_motor_coordinate();
  if (gains_.kp.size() != motors_ || gains_.kd.size() != motors_ || gains_.ki.size() != motors_)
    throw std::invalid_argument(fmt::format("the motor PID needs {} gains of each kind", motors_));
  if (gains_.reaction_wheel && !model.attitude_controlled())
    throw std::invalid_argument("a reaction-wheel attitude loop (eq. 41b) needs an attitude-controlled base");
  if (!reference_ || reference_->state_size() != 0)
    throw std::invalid_argument("the motor PID follows a joint-space reference without states");
  input_ = model.motor_input();
}

std::string MotorPidController::description() const {
  return fmt::format("motor PID (paper 2 eq. 34){}, {}", gains_.reaction_wheel ? " + reaction-wheel PID (eq. 41b)" : "",
                     reference_->description());
}

int MotorPidController::state_size() const { return motors_ + (gains_.reaction_wheel ? 1 : 0); }

Vector MotorPidController::initial_state(const Vector&, const Vector&) const { return Vector::Zero(state_size()); }

ControlResult MotorPidController::compute_with_state(double t, const Vector& q, const Vector& qd, const Vector& z,
                                                     Vector& tau) const {
  LinkReferenceSample ref;
  ControlResult status = reference_->sample(t, Vector(), ref);
  tau = Vector::Zero(model_.dof());
  if (!status.ok) return status;
  Vector motor_torque(motors_);
  for (int k = 0; k < motors_; ++k) {
    const double e = ref.q[k] - q[first_motor_ + k], e_dot = ref.qd[k] - qd[first_motor_ + k];
    motor_torque[k] = gains_.kp[k] * e + gains_.kd[k] * e_dot + gains_.ki[k] * z[k];
  }
  tau = input_ * motor_torque;  // Q = N tau_m (eq. 19c)
  if (gains_.reaction_wheel) {
    const ReactionWheelGains& w = *gains_.reaction_wheel;
    tau[0] += w.kp * (w.set_point - q[0]) - w.kd * qd[0] + w.ki * z[motors_];
  }
  return ControlResult::success();
}

void MotorPidController::state_derivative(double t, const Vector& q, const Vector&, const Vector&, Vector& dz) const {
  LinkReferenceSample ref;
  reference_->sample(t, Vector(), ref);
  dz.resize(state_size());
  for (int k = 0; k < motors_; ++k) dz[k] = ref.q[k] - q[first_motor_ + k];
  if (gains_.reaction_wheel) dz[motors_] = gains_.reaction_wheel->set_point - q[0];
}

ControlResult MotorPidController::jacobian(double t, const Vector&, const Vector&, const Vector&, ControlJacobian& J) const {
  J.reset(model_.dof(), state_size());
  LinkReferenceSample ref;
  ControlResult status = reference_->sample(t, Vector(), ref);
  if (!status.ok) return status;
  // tau = N tau_m: column first_motor_ + k of dtau/dq is -Kp_k N e_k, and so on.
  Vector motor_rate(motors_);
  for (int k = 0; k < motors_; ++k) {
    J.dtau_dq.col(first_motor_ + k) = -gains_.kp[k] * input_.col(k);
    J.dtau_dqd.col(first_motor_ + k) = -gains_.kd[k] * input_.col(k);
    J.dtau_dz.col(k) = gains_.ki[k] * input_.col(k);
    motor_rate[k] = gains_.kp[k] * ref.qd[k] + gains_.kd[k] * ref.qdd[k];
    J.dzdot_dq(k, first_motor_ + k) = -1.0;
    J.dzdot_dt[k] = ref.qd[k];
  }
  J.dtau_dt = input_ * motor_rate;
  if (gains_.reaction_wheel) {
    const ReactionWheelGains& w = *gains_.reaction_wheel;
    J.dtau_dq(0, 0) -= w.kp;
    J.dtau_dqd(0, 0) -= w.kd;
    J.dtau_dz(0, motors_) += w.ki;
    J.dzdot_dq(motors_, 0) = -1.0;
  }
  return ControlResult::success();
}

std::vector<std::string> MotorPidController::output_columns() const {
  std::vector<std::string> c;
  for (int k = 0; k < motors_; ++k) c.push_back(model_.coordinate_names()[model_.first_link_coordinate() + k] + "_des");
  return c;
}

std::vector<double> MotorPidController::outputs(double t, const Vector&, const Vector&, const Vector&) const {
  LinkReferenceSample ref;
  reference_->sample(t, Vector(), ref);
  return std::vector<double>(ref.q.data(), ref.q.data() + ref.q.size());
}

}  // namespace recoverdyn::runtime
