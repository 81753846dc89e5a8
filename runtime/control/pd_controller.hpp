// Proportional-derivative law of paper 1 eq. (23), tau_1 = Kp (q2_des - q2) - Kd q2_dot: the
// torque of one (working) joint computed from the error of another coordinate (there, the
// failed joint 2). A term with torque_joint == error_coordinate is an ordinary joint PD loop;
// several terms on one joint add up.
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
};

class PdController : public Controller {
 public:
  PdController(const RobotModel& model, std::vector<PdTerm> terms);
  std::string description() const override;
  ControlResult compute(double t, const Vector& q, const Vector& qd, Vector& tau) const override;
  const std::vector<PdTerm>& terms() const { return terms_; }

 private:
  const RobotModel& model_;
  std::vector<PdTerm> terms_;
};

}  // namespace recoverdyn::runtime
