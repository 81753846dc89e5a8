// Numeric values of the symbolic model at a state, straight from the symbolic expressions
// (compiled once to an ExpressionTape, one slot per shared subexpression). This is the reference
// the generated kernels are tested against, and `recoverdyn evaluate` for the models the
// recursions do not cover (recursive_evaluation.hpp: rigid chains on fixed and free-floating
// bases). C(q, qd) qd comes from automatic differentiation of H on the tape, so the model may be
// derived without the Christoffel symbols (DerivationOptions{false}): the cost stays linear in
// the size of H's DAG.
#pragma once

#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

struct NumericDynamics {
  std::vector<std::string> coordinates;
  std::vector<std::vector<double>> H;
  std::vector<double> bias;  // C(q, qd) qd
  double kinetic_energy = 0;
  std::optional<std::vector<double>> gravity;
  std::optional<std::vector<double>> base_angular_velocity;  // free-floating (base frame)
  std::optional<std::vector<double>> base_linear_velocity;   // free-floating (base frame)
  std::vector<double> end_effector;                          // base frame (fixed: world)
  std::optional<std::vector<double>> spring_force;   // flexible joints: dV_el/dTheta (eq. 16a)
  std::optional<std::vector<double>> damping_force;  // flexible joints: dD/dTheta_dot (eq. 16b)
};

class TapePoint;

class DynamicsEvaluator {
 public:
  // overrides: design symbol -> exact value (defaults otherwise).
  explicit DynamicsEvaluator(const SymbolicDynamics& dynamics,
                             const std::map<std::string, GiNaC::ex>& overrides = {});
  NumericDynamics evaluate(const std::vector<double>& q, const std::vector<double>& qd) const;

 private:
  struct CoordinateInputs {
    int c = -1, s = -1, q = -1;  // tape input indices (c, s: trigonometric coordinates only)
  };
  std::vector<double> velocity_products(const TapePoint& point, const std::vector<double>& in,
                                        const std::vector<double>& qd) const;
  std::vector<CoordinateInputs> coordinate_inputs_;
  const SymbolicDynamics& dynamics_;
  std::vector<GiNaC::symbol> inputs_;
  std::vector<double> parameter_values_;
  std::unique_ptr<ExpressionTape> tape_;
  std::size_t n_ = 0, n_base_angular_ = 0, n_base_linear_ = 0;
};

}  // namespace recoverdyn
