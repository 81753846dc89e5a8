#include "generator/dynamics/recursive_evaluation.hpp"

#include "generator/dynamics/spatial_recursions.hpp"
#include "generator/model/kinematic_model.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

bool recursive_evaluation_applies(const RobotDescription& robot) {
  if (robot.flexible() || robot.links.empty()) return false;
  if (robot.base.mode == BaseMode::fixed) return true;
  return robot.base.mode == BaseMode::free_floating && !robot.gravity;
}

RecursiveEvaluator::RecursiveEvaluator(const RobotDescription& robot, const std::map<std::string, ex>& overrides) {
  if (!recursive_evaluation_applies(robot))
    throw std::invalid_argument("RecursiveEvaluator: needs a rigid chain on a fixed or free-floating base");
  for (const auto& [name, value] : overrides)
    if (!robot.symbols.count(name))
      throw std::invalid_argument("RecursiveEvaluator: an override names the unknown symbol '" + name + "'");
  const KinematicModel kin = build_kinematics(robot);
  coordinates_ = kin.coordinates();
  const std::size_t n = coordinates_.size();
  const bool planar = robot.geometry == Geometry::planar;
  std::vector<ex> qd, zeros(n, ex(0));
  for (const auto& c : coordinates_) qd.push_back(c.qd);

  // Outputs: H (row-major), C qd, the end effector, g (fixed base in gravity), the base twist
  // (free-floating: angular rows, then linear).
  std::vector<ex> outputs;
  Bindings bindings;
  if (robot.base.mode == BaseMode::fixed) {
    SpatialRecursions recursions(kin);
    const matrix H = recursions.inertia();
    const std::vector<ex> bias = recursions.newton_euler(qd, zeros);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) outputs.push_back(H(i, j));
    outputs.insert(outputs.end(), bias.begin(), bias.end());
    for (unsigned r = 0; r < 3; ++r) outputs.push_back(kin.end_effector(r, 0));
    if (robot.gravity) {
      // Gravity as the base acceleration -g (base frame = world for a fixed base).
      std::vector<ex> minus_g;
      for (int r = 0; r < 3; ++r) minus_g.push_back(-(*robot.gravity)[r].expr);
      const std::vector<ex> g = recursions.newton_euler(zeros, zeros, minus_g);
      outputs.insert(outputs.end(), g.begin(), g.end());
      gravity_ = true;
    }
    bindings = recursions.bindings();
  } else {
    const std::size_t nb = planar ? 3 : 6;
    std::vector<ex> twist;
    for (std::size_t r = 0; r < nb; ++r) twist.push_back(symbol("nu_b" + std::to_string(r)));
    SpatialRecursions recursions(kin, twist);
    const SpatialRecursions::ReducedDynamics reduced = recursions.reduced_dynamics(true, qd);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) outputs.push_back(reduced.inertia(i, j));
    outputs.insert(outputs.end(), reduced.forces.begin(), reduced.forces.end());
    for (unsigned r = 0; r < 3; ++r) outputs.push_back(kin.end_effector(r, 0));
    // The twist of the base (its CM, base frame): planar (vx, vy, w), spatial (v, w).
    const std::vector<ex>& nu = recursions.base_twist();
    base_linear_ = planar ? 2 : 3;
    base_angular_ = planar ? 1 : 3;
    for (std::size_t r = 0; r < base_angular_; ++r) outputs.push_back(nu[base_linear_ + r]);
    for (std::size_t r = 0; r < base_linear_; ++r) outputs.push_back(nu[r]);
    bindings = recursions.bindings();
  }

  std::vector<symbol> inputs;
  for (const auto& c : coordinates_) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);
    inputs.push_back(c.qd);
  }
  exmap parameters;
  for (const auto& name : robot.symbol_order) {
    auto it = overrides.find(name);
    parameters[robot.symbols.at(name)] = it != overrides.end() ? it->second : robot.symbol_defaults.at(name);
  }
  program_ = std::make_unique<BindingProgram>(inputs, parameters, bindings, outputs);
}

NumericDynamics RecursiveEvaluator::evaluate(const std::vector<double>& q, const std::vector<double>& qd) const {
  const std::size_t n = coordinates_.size();
  if (q.size() != n || qd.size() != n)
    throw std::invalid_argument("expected " + std::to_string(n) + " values for q and for qd");
  std::vector<double> in;
  for (std::size_t i = 0; i < n; ++i) {
    if (coordinates_[i].trigonometric()) {
      in.push_back(std::cos(q[i]));
      in.push_back(std::sin(q[i]));
    }
    in.push_back(q[i]);
    in.push_back(qd[i]);
  }
  const std::vector<double> out = program_->evaluate(in);
  NumericDynamics r;
  for (const auto& c : coordinates_) r.coordinates.push_back(c.name);
  std::size_t k = 0;
  r.H.assign(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) r.H[i][j] = out[k++];
  r.bias.assign(out.begin() + static_cast<long>(k), out.begin() + static_cast<long>(k + n));
  k += n;
  r.kinetic_energy = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) r.kinetic_energy += 0.5 * qd[i] * r.H[i][j] * qd[j];
  r.end_effector.assign(out.begin() + static_cast<long>(k), out.begin() + static_cast<long>(k + 3));
  k += 3;
  if (gravity_) {
    r.gravity = std::vector<double>(out.begin() + static_cast<long>(k), out.begin() + static_cast<long>(k + n));
    k += n;
  }
  if (base_angular_ + base_linear_ > 0) {
    r.base_angular_velocity = std::vector<double>(out.begin() + static_cast<long>(k),
                                                  out.begin() + static_cast<long>(k + base_angular_));
    k += base_angular_;
    r.base_linear_velocity = std::vector<double>(out.begin() + static_cast<long>(k),
                                                 out.begin() + static_cast<long>(k + base_linear_));
  }
  return r;
}

RecursiveInertia::RecursiveInertia(const KinematicModel& model, bool with_base, const std::vector<symbol>& inputs) {
  if (!spatial_recursions_apply(model)) throw std::invalid_argument("RecursiveInertia: needs a rigid serial chain");
  std::vector<ex> twist;  // placeholders: H does not depend on the base twist
  if (with_base)
    for (int r = 0; r < (model.geometry == Geometry::planar ? 3 : 6); ++r)
      twist.push_back(symbol("nu_b" + std::to_string(r)));
  SpatialRecursions crba(model, twist);
  const matrix H = crba.inertia();
  dimension_ = H.rows();
  std::vector<ex> outputs;
  for (unsigned i = 0; i < dimension_; ++i)
    for (unsigned j = 0; j < dimension_; ++j) outputs.push_back(H(i, j));
  program_ = std::make_unique<BindingProgram>(inputs, exmap{}, crba.bindings(), outputs);
}

std::vector<ex> RecursiveInertia::exact(const std::vector<ex>& input_values) const {
  return program_->evaluate_exact(input_values);
}

}  // namespace recoverdyn
