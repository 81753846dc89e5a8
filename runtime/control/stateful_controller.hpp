// Controllers with their own states, integrated with the robot by the simulator:
// the integral terms of the paper 2 laws (34), (41b), (45) and the reference model of Cartesian
// path following. The simulator appends state_size() entries to the ODE state; compute_with_state
// returns the generalized forces (dof entries; for flexible joints N tau_motor, eq. 19c).
// Controllers may add output columns (desired end-effector position, ...).
#pragma once

#include "runtime/control/controller.hpp"

#include <string>
#include <vector>

namespace recoverdyn::runtime {

class StatefulController : public Controller {
 public:
  virtual int state_size() const = 0;
  virtual Vector initial_state(const Vector& q0, const Vector& qd0) const = 0;
  virtual ControlResult compute_with_state(double t, const Vector& q, const Vector& qd, const Vector& z,
                                           Vector& tau) const = 0;
  virtual void state_derivative(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& dz) const = 0;
  virtual std::vector<std::string> output_columns() const { return {}; }
  virtual std::vector<double> outputs(double /*t*/, const Vector& /*q*/, const Vector& /*qd*/, const Vector& /*z*/) const {
    return {};
  }
  // Without a controller state: as at the start of a run from (q, qd) (zero integrals).
  ControlResult compute(double t, const Vector& q, const Vector& qd, Vector& tau) const override {
    return compute_with_state(t, q, qd, initial_state(q, qd), tau);
  }
};

}  // namespace recoverdyn::runtime
