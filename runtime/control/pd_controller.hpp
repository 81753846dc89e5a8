// Proportional-derivative law of paper 1 eq. (23), tau_1 = Kp (q2_des - q2) - Kd q2_dot: the
// torque of one (working) joint computed from the error of another coordinate (there, the
// failed joint 2). A term with torque_joint == error_coordinate is an ordinary joint PD loop;
// several terms on one joint add up.
//
// Sign: whether tau_1 drives q2 towards its set point depends on the sign of the input gain
// (H^-1)_21 from tau_1 to q2dd. In the descriptions' convention (every angle counter-clockwise
// about z), the Fig. 3 arm has (H^-1)_21 < 0 at the paper's initial state (h12 > 0, eq. A2), so
// eq. (23) as printed is positive feedback there and diverges; `sign = -1` applies the law with
// the opposite torque direction, which is eq. (23) in a convention where tau_1 and q2 turn the
// same way (the paper's figures are lost, so its sign convention cannot be checked).
#pragma once

#include "runtime/control/controller.hpp"

#include <vector>

namespace recoverdyn::runtime {

struct PdTerm {
  int torque_joint = 0;      // index of the coordinate whose torque this term drives
  int error_coordinate = 0;  // index of the coordinate whose error is fed back
  double kp = 0;             // N m / rad (or N / m)
  double kd = 0;             // N m s / rad
  double set_point = 0;      // rad (or m)
  double sign = 1;           // +1: eq. (23) as printed; -1: torque in the opposite direction
};

class PdController : public Controller {
 public:
  PdController(const RobotModel& model, std::vector<PdTerm> terms);
  std::string description() const override;
  ControlResult compute(double t, const Vector& q, const Vector& qd, Vector& tau) const override;
  // Exact: each term adds -sign kp and -sign kd to its torque row at its error coordinate.
  ControlResult jacobian(double t, const Vector& q, const Vector& qd, const Vector& z, ControlJacobian& J) const override;
  bool exact_jacobian() const override { return true; }
  const std::vector<PdTerm>& terms() const { return terms_; }

 private:
  const RobotModel& model_;
  std::vector<PdTerm> terms_;
};

}  // namespace recoverdyn::runtime
