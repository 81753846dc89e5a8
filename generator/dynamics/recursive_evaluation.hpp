// Numeric dynamics at one state from the O(n^2) / O(n) recursions of spatial_recursions.hpp,
// for `recoverdyn evaluate`: H by the composite rigid body algorithm, C qd and g(q) by recursive
// Newton-Euler (at qdd = 0, without and with the base acceleration -g), a free-floating base
// eliminated in closed form through the system CM (H*, C* qd and the zero-momentum base twist).
// The recursions are built once as bindings in the joint cosines, sines and rates and compiled
// to a BindingProgram at the design parameters' values; nothing is expanded or substituted into
// anything else, so the cost grows like the recursions (O(n^2) for H) and not like H's
// base-frame expression (O(n^3) nodes). The numbers are those of the symbolic model
// (DynamicsEvaluator) to round-off: the same model, evaluated in another order.
// Applies to rigid serial chains (no flexible-joint rotors) on a fixed base or a free-floating
// one without gravity; other robots go through the DynamicsEvaluator.
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/dynamics/binding_program.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/model/kinematic_model.hpp"
#include "generator/symbolic/coordinates.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace recoverdyn {

bool recursive_evaluation_applies(const RobotDescription& robot);

class RecursiveEvaluator {
 public:
  // overrides: design symbol -> exact value (defaults otherwise).
  explicit RecursiveEvaluator(const RobotDescription& robot, const std::map<std::string, GiNaC::ex>& overrides = {});
  NumericDynamics evaluate(const std::vector<double>& q, const std::vector<double>& qd) const;
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  std::size_t dof() const { return coordinates_.size(); }

 private:
  std::vector<Coordinate> coordinates_;
  std::unique_ptr<BindingProgram> program_;
  bool gravity_ = false;
  std::size_t base_angular_ = 0, base_linear_ = 0;  // free-floating base twist rows (0: fixed)
};

// H of a rigid chain (fixed base), or the full floating-base H (base twist first, planar vx, vy,
// w; spatial v, w: the order of mass_matrix_blocks), compiled from the composite rigid body
// algorithm: exact values at rational points in O(n^2) operations, where the base-frame
// expression of H has O(n^3) nodes. For zero tests of H's entries (coupled joint pairs).
class RecursiveInertia {
 public:
  // inputs: the symbols given values (the coordinates' c, s, q and the design parameters).
  RecursiveInertia(const KinematicModel& model, bool with_base, const std::vector<GiNaC::symbol>& inputs);
  unsigned dimension() const { return dimension_; }
  std::vector<GiNaC::ex> exact(const std::vector<GiNaC::ex>& input_values) const;  // row-major

 private:
  unsigned dimension_ = 0;
  std::unique_ptr<BindingProgram> program_;
};

}  // namespace recoverdyn
