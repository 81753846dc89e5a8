#include "generator/cli/dynamics_derivatives.hpp"

#include "generator/dynamics/binding_program.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/dynamics/spatial_recursions.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/dynamics/tape_derivatives.hpp"
#include "generator/model/kinematic_model.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace recoverdyn {

using namespace GiNaC;

namespace {

std::vector<symbol> state_symbols(const std::vector<Coordinate>& coordinates, const std::vector<symbol>& qdd) {
  std::vector<symbol> in;
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const Coordinate& c = coordinates[i];
    if (c.trigonometric()) {
      in.push_back(c.c);
      in.push_back(c.s);
    }
    in.push_back(c.q);
    in.push_back(c.qd);
    in.push_back(qdd[i]);
  }
  return in;
}

std::vector<symbol> acceleration_symbols(const std::vector<Coordinate>& coordinates) {
  std::vector<symbol> qdd;
  for (const auto& c : coordinates) qdd.emplace_back("qdd_" + c.name);
  return qdd;
}

Matrix reshape(const std::vector<double>& v, std::size_t offset, std::size_t n) {
  Matrix m(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) m[i][j] = v[offset + i * n + j];
  return m;
}

Eigen::MatrixXd to_eigen(const Matrix& m) {
  Eigen::MatrixXd e(m.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) e(i, j) = m[i][j];
  return e;
}

Matrix from_eigen(const Eigen::MatrixXd& e) {
  Matrix m(e.rows(), std::vector<double>(e.cols()));
  for (Eigen::Index i = 0; i < e.rows(); ++i)
    for (Eigen::Index j = 0; j < e.cols(); ++j) m[i][j] = e(i, j);
  return m;
}

}  // namespace

DynamicsDerivatives::DynamicsDerivatives(const RobotDescription& robot) {
  if (recursive_evaluation_applies(robot)) build_recursive(robot);
  else build_symbolic(robot);
}

DynamicsDerivatives::~DynamicsDerivatives() = default;

// Outputs, in order: H (row-major), tau, then the columns dtau/dq_k and dtau/dqd_k, each the
// forward derivative of tau's bindings (the derivative bindings follow the originals).
void DynamicsDerivatives::build_recursive(const RobotDescription& robot) {
  const KinematicModel kin = build_kinematics(robot);
  coordinates_ = kin.coordinates();
  const std::size_t n = coordinates_.size();
  const std::vector<symbol> qdd = acceleration_symbols(coordinates_);
  std::vector<ex> qd_ex, qdd_ex(qdd.begin(), qdd.end());
  for (const auto& c : coordinates_) qd_ex.push_back(c.qd);
  std::vector<ex> H, tau;
  Bindings bindings;
  if (robot.base.mode == BaseMode::fixed) {
    SpatialRecursions recursions(kin);
    const matrix Hm = recursions.inertia();
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) H.push_back(Hm(i, j));
    std::vector<ex> minus_g;  // gravity as the base acceleration -g (base frame = world)
    if (robot.gravity)
      for (int r = 0; r < 3; ++r) minus_g.push_back(-(*robot.gravity)[r].expr);
    tau = recursions.newton_euler(qd_ex, qdd_ex, minus_g);
    bindings = recursions.bindings();
  } else {
    std::vector<ex> twist;  // placeholders, replaced by the zero-momentum twist
    for (int r = 0; r < (robot.geometry == Geometry::planar ? 3 : 6); ++r) twist.push_back(symbol("nu_b" + std::to_string(r)));
    SpatialRecursions recursions(kin, twist);
    const SpatialRecursions::ReducedDynamics reduced = recursions.reduced_dynamics(true, qd_ex, qdd_ex);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) H.push_back(reduced.inertia(i, j));
    tau = reduced.forces;
    bindings = recursions.bindings();
  }
  std::vector<ex> outputs = H;
  outputs.insert(outputs.end(), tau.begin(), tau.end());
  const StateDerivatives derivatives = differentiate_along_state(bindings, tau, coordinates_);
  Bindings all = bindings;
  all.insert(all.end(), derivatives.bindings.begin(), derivatives.bindings.end());
  for (const auto& column : derivatives.by_coordinate) outputs.insert(outputs.end(), column.begin(), column.end());
  for (const auto& column : derivatives.by_rate) outputs.insert(outputs.end(), column.begin(), column.end());
  exmap parameters;
  for (const auto& name : robot.symbol_order) parameters[robot.symbols.at(name)] = robot.symbol_defaults.at(name);
  program_ = std::make_unique<BindingProgram>(state_symbols(coordinates_, qdd), parameters, all, outputs);
}

// The Lagrangian model with its Christoffel symbols (C qd as an expression, the Euler-Poincare
// terms of a quasi-velocity base folded in): tau on a tape, differentiated by forward tangents.
void DynamicsDerivatives::build_symbolic(const RobotDescription& robot) {
  symbolic_ = std::make_unique<SymbolicDynamics>(derive_dynamics(robot));
  const SymbolicDynamics& d = *symbolic_;
  coordinates_ = d.coordinates;
  const std::size_t n = coordinates_.size();
  const std::vector<symbol> qdd = acceleration_symbols(coordinates_);
  std::vector<ex> outputs;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) outputs.push_back(d.inertia(i, j));
  for (unsigned i = 0; i < n; ++i) {
    ex t = d.velocity.bias(i, 0);
    for (unsigned j = 0; j < n; ++j) t += d.inertia(i, j) * qdd[j];
    if (d.gravity) t += (*d.gravity)(i, 0);
    if (d.spring_force) t += (*d.spring_force)(i, 0) + (*d.damping_force)(i, 0);
    outputs.push_back(t);
  }
  std::vector<symbol> in = state_symbols(coordinates_, qdd);
  for (const auto& name : robot.symbol_order) {
    in.push_back(robot.symbols.at(name));
    parameter_values_.push_back(ex_to<numeric>(robot.symbol_defaults.at(name).evalf()).to_double());
  }
  tape_ = std::make_unique<ExpressionTape>(in, outputs);
}

std::vector<double> DynamicsDerivatives::inputs(const std::vector<double>& q, const std::vector<double>& qd,
                                                const std::vector<double>& qdd) const {
  const std::size_t n = coordinates_.size();
  if (q.size() != n || qd.size() != n || qdd.size() != n)
    throw std::invalid_argument("DynamicsDerivatives: expected " + std::to_string(n) + " values per vector");
  std::vector<double> in;
  for (std::size_t i = 0; i < n; ++i) {
    if (coordinates_[i].trigonometric()) {
      in.push_back(std::cos(q[i]));
      in.push_back(std::sin(q[i]));
    }
    in.push_back(q[i]);
    in.push_back(qd[i]);
    in.push_back(qdd[i]);
  }
  in.insert(in.end(), parameter_values_.begin(), parameter_values_.end());
  return in;
}

InverseDynamicsDerivatives DynamicsDerivatives::inverse(const std::vector<double>& q, const std::vector<double>& qd,
                                                        const std::vector<double>& qdd) const {
  const std::size_t n = coordinates_.size();
  const std::vector<double> in = inputs(q, qd, qdd);
  std::vector<double> out;
  if (program_) {
    out = program_->evaluate(in);
  } else {
    // One tangent per coordinate (dc = -s dq, ds = c dq, the explicit q) and per rate.
    TapePoint point(*tape_, in);
    out = point.outputs();
    out.resize(n * n + n);
    std::size_t slot = 0;
    std::vector<std::vector<double>> q_columns, qd_columns;
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> dq(in.size(), 0.0), dqd(in.size(), 0.0);
      if (coordinates_[k].trigonometric()) {
        dq[slot] = -in[slot + 1];
        dq[slot + 1] = in[slot];
        slot += 2;
      }
      dq[slot] = 1;
      dqd[slot + 1] = 1;
      slot += 3;
      std::vector<double> tq = point.tangent(dq), tqd = point.tangent(dqd);
      q_columns.emplace_back(tq.begin() + static_cast<long>(n * n), tq.end());
      qd_columns.emplace_back(tqd.begin() + static_cast<long>(n * n), tqd.end());
    }
    for (const auto& c : q_columns) out.insert(out.end(), c.begin(), c.end());
    for (const auto& c : qd_columns) out.insert(out.end(), c.begin(), c.end());
  }
  InverseDynamicsDerivatives r;
  r.H = reshape(out, 0, n);
  r.tau.assign(out.begin() + static_cast<long>(n * n), out.begin() + static_cast<long>(n * n + n));
  // The derivative blocks hold columns (k = the variable): transpose into dtau_i/dx_k.
  const Matrix dq_t = reshape(out, n * n + n, n), dqd_t = reshape(out, 2 * n * n + n, n);
  r.dtau_dq = r.dtau_dqd = Matrix(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      r.dtau_dq[i][k] = dq_t[k][i];
      r.dtau_dqd[i][k] = dqd_t[k][i];
    }
  return r;
}

ForwardDynamicsDerivatives DynamicsDerivatives::forward(const std::vector<double>& q, const std::vector<double>& qd,
                                                        const std::vector<double>& tau) const {
  const std::size_t n = coordinates_.size();
  if (tau.size() != n) throw std::invalid_argument("DynamicsDerivatives: expected " + std::to_string(n) + " torques");
  const InverseDynamicsDerivatives rest = inverse(q, qd, std::vector<double>(n, 0.0));
  const Eigen::LLT<Eigen::MatrixXd> llt(to_eigen(rest.H));
  if (llt.info() != Eigen::Success) throw std::domain_error("the inertia matrix is not positive definite at this q");
  Eigen::VectorXd rhs(n);
  for (std::size_t i = 0; i < n; ++i) rhs(i) = tau[i] - rest.tau[i];
  const Eigen::VectorXd qdd = llt.solve(rhs);
  const InverseDynamicsDerivatives at = inverse(q, qd, std::vector<double>(qdd.data(), qdd.data() + n));
  ForwardDynamicsDerivatives r;
  r.qdd.assign(qdd.data(), qdd.data() + n);
  r.dqdd_dq = from_eigen(-llt.solve(to_eigen(at.dtau_dq)));
  r.dqdd_dqd = from_eigen(-llt.solve(to_eigen(at.dtau_dqd)));
  r.dqdd_dtau = from_eigen(llt.solve(Eigen::MatrixXd::Identity(n, n)));
  return r;
}

}  // namespace recoverdyn
