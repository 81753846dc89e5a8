#include "generator/dynamics/numeric_evaluation.hpp"

#include "generator/dynamics/tape_derivatives.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

DynamicsEvaluator::DynamicsEvaluator(const SymbolicDynamics& dynamics, const std::map<std::string, ex>& overrides)
    : dynamics_(dynamics) {
  const auto& coords = dynamics.coordinates;
  n_ = coords.size();
  for (const auto& c : coords) {
    CoordinateInputs slots;
    if (c.trigonometric()) {
      slots.c = static_cast<int>(inputs_.size());
      inputs_.push_back(c.c);
      slots.s = static_cast<int>(inputs_.size());
      inputs_.push_back(c.s);
    }
    slots.q = static_cast<int>(inputs_.size());
    inputs_.push_back(c.q);  // revolute q appears itself only in elastic potentials
    inputs_.push_back(c.qd);
    coordinate_inputs_.push_back(slots);
  }
  for (const auto& name : dynamics.robot->symbol_order) {
    inputs_.push_back(dynamics.robot->symbols.at(name));
    auto it = overrides.find(name);
    ex v = it != overrides.end() ? it->second : dynamics.robot->symbol_defaults.at(name);
    parameter_values_.push_back(ex_to<numeric>(v.evalf()).to_double());
  }
  for (const auto& [name, value] : overrides)
    if (!dynamics.robot->symbols.count(name)) throw std::invalid_argument("DynamicsEvaluator: an override names the unknown symbol '" + name + "'");
  std::vector<ex> outputs;
  for (unsigned i = 0; i < n_; ++i)
    for (unsigned j = 0; j < n_; ++j) outputs.push_back(dynamics.inertia(i, j));
  for (unsigned i = 0; i < n_; ++i) outputs.push_back(dynamics.euler_poincare_bias(i, 0));
  for (unsigned i = 0; i < 3; ++i) outputs.push_back(dynamics.end_effector(i, 0));
  if (dynamics.gravity)
    for (unsigned i = 0; i < n_; ++i) outputs.push_back((*dynamics.gravity)(i, 0));
  if (dynamics.spring_force) {
    for (unsigned i = 0; i < n_; ++i) outputs.push_back((*dynamics.spring_force)(i, 0));
    for (unsigned i = 0; i < n_; ++i) outputs.push_back((*dynamics.damping_force)(i, 0));
  }
  if (dynamics.free_floating) {
    const auto& ff = *dynamics.free_floating;
    n_base_angular_ = ff.base_angular_map.rows();
    n_base_linear_ = ff.base_linear_map.rows();
    for (unsigned r = 0; r < n_base_angular_; ++r) {
      ex w = 0;
      for (unsigned j = 0; j < n_; ++j) w += ff.base_angular_map(r, j) * coords[j].qd;
      outputs.push_back(w);
    }
    for (unsigned r = 0; r < n_base_linear_; ++r) {
      ex v = 0;
      for (unsigned j = 0; j < n_; ++j) v += ff.base_linear_map(r, j) * coords[j].qd;
      outputs.push_back(v);
    }
  }
  tape_ = std::make_unique<ExpressionTape>(inputs_, outputs);
}

// sum_jk c_ijk qd_j qd_k = (Hdot qd)_i - d/dq_i (1/2 qd^T H qd), both first derivatives of H
// along the coordinates, by automatic differentiation on the tape (q enters as c, s and q:
// dc = -s dq, ds = c dq), in place of the n^3 symbolic Christoffel symbols.
std::vector<double> DynamicsEvaluator::velocity_products(const TapePoint& point, const std::vector<double>& in,
                                                         const std::vector<double>& qd) const {
  std::vector<double> direction(inputs_.size(), 0.0);
  for (std::size_t i = 0; i < n_; ++i) {
    const CoordinateInputs& x = coordinate_inputs_[i];
    if (x.c >= 0) {
      direction[x.c] = -in[x.s] * qd[i];
      direction[x.s] = in[x.c] * qd[i];
    }
    direction[x.q] = qd[i];
  }
  std::vector<double> h_dot = point.tangent(direction);
  std::vector<double> weights(tape_->output_slots().size(), 0.0);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j) weights[i * n_ + j] = 0.5 * qd[i] * qd[j];
  std::vector<double> g = point.gradient(weights);
  std::vector<double> b(n_, 0.0);
  for (std::size_t i = 0; i < n_; ++i) {
    const CoordinateInputs& x = coordinate_inputs_[i];
    double dT = g[x.q];
    if (x.c >= 0) dT += -in[x.s] * g[x.c] + in[x.c] * g[x.s];
    for (std::size_t j = 0; j < n_; ++j) b[i] += h_dot[i * n_ + j] * qd[j];
    b[i] -= dT;
  }
  return b;
}

NumericDynamics DynamicsEvaluator::evaluate(const std::vector<double>& q, const std::vector<double>& qd) const {
  if (q.size() != n_ || qd.size() != n_)
    throw std::invalid_argument("expected " + std::to_string(n_) + " values for q and for qd");
  std::vector<double> in;
  in.reserve(inputs_.size());
  for (std::size_t i = 0; i < n_; ++i) {
    const Coordinate& c = dynamics_.coordinates[i];
    if (c.trigonometric()) {
      in.push_back(std::cos(q[i]));
      in.push_back(std::sin(q[i]));
    }
    in.push_back(q[i]);
    in.push_back(qd[i]);
  }
  in.insert(in.end(), parameter_values_.begin(), parameter_values_.end());
  TapePoint point(*tape_, in);
  std::vector<double> out = point.outputs();
  NumericDynamics r;
  for (const auto& c : dynamics_.coordinates) r.coordinates.push_back(c.name);
  std::size_t k = 0;
  r.H.assign(n_, std::vector<double>(n_));
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j) r.H[i][j] = out[k++];
  r.bias = velocity_products(point, in, qd);
  for (std::size_t i = 0; i < n_; ++i) r.bias[i] += out[k++];  // Euler-Poincare terms
  r.kinetic_energy = 0;
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j) r.kinetic_energy += 0.5 * qd[i] * r.H[i][j] * qd[j];
  r.end_effector.assign(out.begin() + k, out.begin() + k + 3);
  k += 3;
  if (dynamics_.gravity) {
    r.gravity = std::vector<double>(out.begin() + k, out.begin() + k + n_);
    k += n_;
  }
  if (dynamics_.spring_force) {
    r.spring_force = std::vector<double>(out.begin() + k, out.begin() + k + n_);
    k += n_;
    r.damping_force = std::vector<double>(out.begin() + k, out.begin() + k + n_);
    k += n_;
  }
  if (dynamics_.free_floating) {
    r.base_angular_velocity = std::vector<double>(out.begin() + k, out.begin() + k + n_base_angular_);
    k += n_base_angular_;
    r.base_linear_velocity = std::vector<double>(out.begin() + k, out.begin() + k + n_base_linear_);
  }
  return r;
}

}  // namespace recoverdyn
