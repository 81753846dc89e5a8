// The controller interface of the simulator: joint torques from the sensed state. All joint
// encoders work, including those of failed joints (paper 1, Sec. III after eq. 12); the
// simulator then forces tau_i = 0 on every failed joint, whatever a controller returns.
#pragma once

#include "runtime/control/control_jacobian.hpp"
#include "runtime/model/robot_model.hpp"

#include <memory>
#include <string>

namespace recoverdyn::runtime {

struct ControlResult {
  bool ok = true;
  std::string message;  // why the law cannot be evaluated (singular configuration)
  static ControlResult success() { return {}; }
  static ControlResult singular(std::string why) { return {false, std::move(why)}; }
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string description() const = 0;
  // tau has the robot's dof entries on return (those of failed joints are ignored).
  virtual ControlResult compute(double t, const Vector& q, const Vector& qd, Vector& tau) const = 0;
  // The law's partials at (t, q, qd, z) (control_jacobian.hpp; z empty without controller
  // states). Default: central differences of the law; laws override it with exact partials.
  virtual ControlResult jacobian(double t, const Vector& q, const Vector& qd, const Vector& z, ControlJacobian& J) const;
  // True when jacobian() is exact (not differenced).
  virtual bool exact_jacobian() const { return false; }
};

// tau = 0: the arm drifts passively.
class ZeroTorqueController : public Controller {
 public:
  explicit ZeroTorqueController(int dof) : dof_(dof) {}
  std::string description() const override { return "zero torque (passive)"; }
  ControlResult compute(double, const Vector&, const Vector&, Vector& tau) const override {
    tau = Vector::Zero(dof_);
    return ControlResult::success();
  }
  ControlResult jacobian(double, const Vector&, const Vector&, const Vector&, ControlJacobian& J) const override {
    J.reset(dof_, 0);
    return ControlResult::success();
  }
  bool exact_jacobian() const override { return true; }

 private:
  int dof_;
};

}  // namespace recoverdyn::runtime
