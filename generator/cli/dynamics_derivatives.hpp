// Exact first derivatives of the equations of motion at one state, from the symbolic model,
// for `recoverdyn evaluate --derivatives` and `recoverdyn linearize`:
//   inverse dynamics  tau = H(q) qdd + C(q, qd) qd + g(q) (+ spring and damper forces of
//                     flexible joints, paper 2 eqs. 16a, 16b): dtau/dq, dtau/dqd (dtau/dqdd = H);
//   forward dynamics  qdd = H^-1 (tau - C qd - g ...): dqdd/dq = -H^-1 dtau/dq and
//                     dqdd/dqd = -H^-1 dtau/dqd at qdd = FD(q, qd, tau), dqdd/dtau = H^-1.
// No finite differences: rigid chains on fixed and free-floating bases differentiate the
// Newton-Euler recursion's binding sequence forward along every coordinate and rate
// (binding_derivatives.hpp, so each derivative keeps the O(n) recursion structure); the other
// models (moving bases, flexible joints) differentiate the Lagrangian expressions, compiled to
// an ExpressionTape, in forward mode (tape_derivatives.hpp). tau is the generalized force of
// every row (flexible joints: the motor rows carry the motor torques, the link rows zero).
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/symbolic/coordinates.hpp"

#include <memory>
#include <vector>

namespace recoverdyn {

struct SymbolicDynamics;
class BindingProgram;
class ExpressionTape;

using Matrix = std::vector<std::vector<double>>;  // row-major

struct InverseDynamicsDerivatives {
  std::vector<double> tau;
  Matrix H, dtau_dq, dtau_dqd;
};

struct ForwardDynamicsDerivatives {
  std::vector<double> qdd;
  Matrix dqdd_dq, dqdd_dqd, dqdd_dtau;
};

class DynamicsDerivatives {
 public:
  // The description's symbol defaults are the design parameters' values (apply --set first).
  explicit DynamicsDerivatives(const RobotDescription& robot);
  ~DynamicsDerivatives();
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  std::size_t dof() const { return coordinates_.size(); }

  InverseDynamicsDerivatives inverse(const std::vector<double>& q, const std::vector<double>& qd,
                                     const std::vector<double>& qdd) const;
  // Throws std::domain_error where H is not positive definite at q.
  ForwardDynamicsDerivatives forward(const std::vector<double>& q, const std::vector<double>& qd,
                                     const std::vector<double>& tau) const;

 private:
  std::vector<double> inputs(const std::vector<double>& q, const std::vector<double>& qd,
                             const std::vector<double>& qdd) const;
  void build_recursive(const RobotDescription& robot);
  void build_symbolic(const RobotDescription& robot);
  std::vector<Coordinate> coordinates_;
  std::unique_ptr<SymbolicDynamics> symbolic_;
  std::unique_ptr<BindingProgram> program_;  // outputs H, tau, dtau/dq_k, dtau/dqd_k
  std::unique_ptr<ExpressionTape> tape_;     // outputs H, tau
  std::vector<double> parameter_values_;     // tape inputs after the state
};

}  // namespace recoverdyn
