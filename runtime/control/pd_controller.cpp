#include "runtime/control/pd_controller.hpp"

#include <fmt/format.h>

namespace recoverdyn::runtime {

PdController::PdController(const RobotModel& model, std::vector<PdTerm> terms)
    : model_(model), terms_(std::move(terms)) {}

std::string PdController::description() const {
  std::string out = "PD (paper 1 eq. 23):";
  for (const PdTerm& t : terms_)
    out += fmt::format(" tau_{} = {}[{} ({} - {}) - {} {}_dot];", model_.coordinate_names()[t.torque_joint],
                       t.sign < 0 ? "-" : "", t.kp,
                       t.set_point, model_.coordinate_names()[t.error_coordinate], t.kd,
                       model_.coordinate_names()[t.error_coordinate]);
  return out;
}

ControlResult PdController::compute(double, const Vector& q, const Vector& qd, Vector& tau) const {
  tau = Vector::Zero(model_.dof());
  for (const PdTerm& t : terms_)
    tau[t.torque_joint] += t.sign * (t.kp * (t.set_point - q[t.error_coordinate]) - t.kd * qd[t.error_coordinate]);
  return ControlResult::success();
}

ControlResult PdController::jacobian(double, const Vector&, const Vector&, const Vector&, ControlJacobian& J) const {
  J.reset(model_.dof(), 0);
  for (const PdTerm& t : terms_) {
    J.dtau_dq(t.torque_joint, t.error_coordinate) -= t.sign * t.kp;
    J.dtau_dqd(t.torque_joint, t.error_coordinate) -= t.sign * t.kd;
  }
  return ControlResult::success();
}

}  // namespace recoverdyn::runtime
