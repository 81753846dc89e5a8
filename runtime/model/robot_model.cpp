#include "runtime/model/robot_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace recoverdyn::runtime {

RobotModel::RobotModel(const KernelTable& table) : table_(&table) {
  name_ = table.name ? table.name : "<unnamed>";
  auto need = [&](bool present, const char* kernel) {
    if (!present) throw std::invalid_argument("robot '" + name_ + "': kernel table lacks " + kernel);
  };
  need(table.dof > 0, "a positive dof");
  need(table.coordinate_names != nullptr, "coordinate_names");
  need(table.mass_matrix != nullptr, "mass_matrix");
  need(table.bias != nullptr, "bias");
  need(table.end_effector != nullptr, "end_effector");
  if (table.base == BaseKind::free_floating) {
    need(table.base_velocity != nullptr, "base_velocity (free-floating base)");
    need(table.base_cm_from_system_cm != nullptr, "base_cm_from_system_cm (free-floating base)");
  }
  if (table.base == BaseKind::attitude_controlled) {
    need(table.base_cm_from_system_cm != nullptr, "base_cm_from_system_cm (attitude-controlled base)");
    need(table.coordinate_names != nullptr && table.dof > 0 && std::string(table.coordinate_names[0]) == "theta0",
         "theta0 as its first coordinate (attitude-controlled base)");
  }
  if (table.motor_count > 0) {
    need(table.spring_force && table.damping_force && table.motor_input, "spring_force, damping_force and motor_input (motors)");
    need(2 * table.motor_count <= table.dof, "2 motor_count <= dof (coordinates q and theta_m)");
  }
  for (int i = 0; i < table.dof; ++i) names_.emplace_back(table.coordinate_names[i]);
  need(table.parameter_count == 0 || (table.parameter_names && table.parameter_defaults),
       "parameter_names and parameter_defaults (design parameters)");
  for (int k = 0; k < table.parameter_count; ++k) {
    parameter_names_.emplace_back(table.parameter_names[k]);
    parameter_values_.push_back(table.parameter_defaults[k]);
  }
  // Featherstone's parent array: parents first (lambda(k) < k), -1 the base.
  for (int k = 0; k < table.link_count; ++k) {
    link_parents_.push_back(table.link_parents ? table.link_parents[k] : k - 1);
    need(link_parents_.back() >= -1 && link_parents_.back() < k, "link_parents with -1 <= link_parents[k] < k");
  }
  need(table.end_effector_count >= 0, "a non-negative end_effector_count");
  if (table.end_effector_count > 0) {
    need(table.end_effector_names && table.end_effector_links, "end_effector_names and end_effector_links");
    need(table.end_effectors && table.end_effectors_jacobian, "end_effectors and end_effectors_jacobian (named end effectors)");
    for (int e = 0; e < table.end_effector_count; ++e) {
      end_effector_names_.emplace_back(table.end_effector_names[e]);
      end_effector_links_.push_back(table.end_effector_links[e]);
      need(end_effector_links_.back() >= 0 && end_effector_links_.back() < table.link_count,
           "end_effector_links within 0 .. link_count - 1");
    }
  }
}

void RobotModel::set_parameter(const std::string& name, double value) {
  for (std::size_t k = 0; k < parameter_names_.size(); ++k)
    if (parameter_names_[k] == name) {
      parameter_values_[k] = value;
      return;
    }
  std::string known;
  for (const auto& n : parameter_names_) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("robot '" + name_ + "' has no design parameter '" + name + "' (parameters: " +
                              (known.empty() ? "none" : known) + ")");
}

const RecoveryKernels* RobotModel::recovery_kernel(int failed, int sacrificed) const {
  for (int k = 0; k < table_->recovery_count; ++k)
    if (table_->recovery[k].failed == failed && table_->recovery[k].sacrificed == sacrificed) return &table_->recovery[k];
  return nullptr;
}

KernelStatus RobotModel::failure_recovery_torque(const RecoveryKernels& kernels, const Vector& q, const Vector& qd,
                                                 const Vector& z_des, const Vector& kp, const Vector& kd,
                                                 double singular_threshold, Vector& tau) const {
  const Eigen::Index reduced = dof() - 1;
  if (!kernels.failure_recovery_torque || z_des.size() != reduced || kp.size() != reduced || kd.size() != reduced)
    throw std::invalid_argument("robot '" + name_ + "': failure-recovery kernel missing or gains not of size dof - 1");
  tau.resize(dof());
  return kernels.failure_recovery_torque(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), parameter_data(),
                                         singular_threshold);
}

int RobotModel::index_of(const std::string& coordinate) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == coordinate) return static_cast<int>(i);
  return -1;
}

Matrix RobotModel::mass_matrix(const Vector& q) const {
  Matrix H(dof(), dof());
  table_->mass_matrix(q.data(), H.data(), parameter_data());
  return H;
}

Vector RobotModel::bias(const Vector& q, const Vector& qd) const {
  Vector b(dof());
  table_->bias(q.data(), qd.data(), b.data(), parameter_data());
  return b;
}

Vector RobotModel::gravity(const Vector& q) const {
  Vector g = Vector::Zero(dof());
  if (table_->gravity) table_->gravity(q.data(), g.data(), parameter_data());
  return g;
}

Matrix RobotModel::gravity_derivative(const Vector& q) const {
  if (!table_->gravity) return Matrix::Zero(dof(), dof());
  if (!table_->gravity_derivative) return central_differences(q, [&](const Vector& x) { return gravity(x); });
  Matrix dg(dof(), dof());
  table_->gravity_derivative(q.data(), dg.data(), parameter_data());
  return dg;
}

void RobotModel::dynamics(const Vector& q, const Vector& qd, Matrix& H, Vector& h) const {
  H.resize(dof(), dof());
  h.resize(dof());
  if (table_->dynamics) {
    table_->dynamics(q.data(), qd.data(), H.data(), h.data(), parameter_data());
    return;
  }
  H = mass_matrix(q);
  h = bias(q, qd) + joint_forces(q, qd);
}

Vector RobotModel::nonlinear_effects(const Vector& q, const Vector& qd) const {
  if (!table_->nonlinear_effects) return bias(q, qd) + joint_forces(q, qd);
  Vector h(dof());
  table_->nonlinear_effects(q.data(), qd.data(), h.data(), parameter_data());
  return h;
}

std::optional<Vector> RobotModel::forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const {
  Vector qdd(dof());
  if (table_->forward_dynamics) {
    if (table_->forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data(), parameter_data()) != KernelStatus::ok) return std::nullopt;
    return qdd;
  }
  // H is symmetric positive definite for any physical configuration: Cholesky (LLT) both
  // solves and detects the loss of definiteness.
  Matrix H;
  Vector h;
  dynamics(q, qd, H, h);
  Eigen::LLT<Matrix> llt(H);
  if (llt.info() != Eigen::Success) return std::nullopt;
  qdd = llt.solve(tau - h);
  return qdd;
}

Vector RobotModel::inverse_dynamics_value(const Vector& q, const Vector& qd, const Vector& qdd) const {
  Vector tau(dof());
  if (table_->inverse_dynamics) {
    table_->inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), parameter_data());
    return tau;
  }
  Matrix H;
  Vector h;
  dynamics(q, qd, H, h);
  return H * qdd + h;
}

template <class Function>
Matrix RobotModel::central_differences(const Vector& x, const Function& f) {
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  Matrix J;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = step * (1.0 + std::abs(x[k]));
    Vector plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const Vector column = (f(plus) - f(minus)) / (2 * h);
    if (k == 0) J.resize(column.size(), x.size());
    J.col(k) = column;
  }
  return J;
}

InverseDynamicsDerivatives RobotModel::inverse_dynamics_derivatives(const Vector& q, const Vector& qd,
                                                                    const Vector& qdd) const {
  InverseDynamicsDerivatives d;
  d.tau = inverse_dynamics_value(q, qd, qdd);
  d.dtau_dq.resize(dof(), dof());
  d.dtau_dqd.resize(dof(), dof());
  if (table_->inverse_dynamics_derivatives) {
    table_->inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), d.dtau_dq.data(), d.dtau_dqd.data(),
                                         parameter_data());
    return d;
  }
  d.dtau_dq = central_differences(q, [&](const Vector& x) { return inverse_dynamics_value(x, qd, qdd); });
  d.dtau_dqd = central_differences(qd, [&](const Vector& x) { return inverse_dynamics_value(q, x, qdd); });
  return d;
}

std::optional<ForwardDynamicsDerivatives> RobotModel::forward_dynamics_derivatives(const Vector& q, const Vector& qd,
                                                                                   const Vector& tau) const {
  std::optional<Vector> qdd = forward_dynamics(q, qd, tau);
  if (!qdd) return std::nullopt;
  ForwardDynamicsDerivatives d;
  d.qdd = *qdd;
  const int n = dof();
  d.dqdd_dq.resize(n, n);
  d.dqdd_dqd.resize(n, n);
  d.dqdd_dtau.resize(n, n);
  if (table_->forward_dynamics_derivatives) {
    if (table_->forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), d.dqdd_dq.data(), d.dqdd_dqd.data(),
                                             d.dqdd_dtau.data(), parameter_data()) != KernelStatus::ok)
      return std::nullopt;
    return d;
  }
  // Differentiating H qdd + h = tau at fixed tau: H dqdd/dx = -dtau/dx (x = q, qd) at qdd = FD.
  const Eigen::LLT<Matrix> llt(mass_matrix(q));
  if (llt.info() != Eigen::Success) return std::nullopt;
  const InverseDynamicsDerivatives at = inverse_dynamics_derivatives(q, qd, d.qdd);
  d.dqdd_dq = -llt.solve(at.dtau_dq);
  d.dqdd_dqd = -llt.solve(at.dtau_dqd);
  d.dqdd_dtau = llt.solve(Matrix::Identity(n, n));
  return d;
}

double RobotModel::kinetic_energy(const Vector& q, const Vector& qd) const {
  if (table_->kinetic_energy) return table_->kinetic_energy(q.data(), qd.data(), parameter_data());
  return 0.5 * qd.dot(mass_matrix(q) * qd);
}

double RobotModel::potential_energy(const Vector& q) const {
  return table_->potential_energy ? table_->potential_energy(q.data(), parameter_data()) : 0.0;
}

BaseVelocity RobotModel::base_velocity(const Vector& q, const Vector& qd) const {
  BaseVelocity v;
  if (!free_floating()) return v;
  double w[3] = {0, 0, 0}, lin[3] = {0, 0, 0};
  table_->base_velocity(q.data(), qd.data(), w, lin, parameter_data());
  v.angular = Eigen::Vector3d(w[0], planar() ? 0.0 : w[1], planar() ? 0.0 : w[2]);
  v.linear = Eigen::Vector3d(lin[0], lin[1], planar() ? 0.0 : lin[2]);
  return v;
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> RobotModel::link_origins(const Vector& q) const {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> p =
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero(link_count(), 3);
  if (table_->link_origins && link_count() > 0) table_->link_origins(q.data(), p.data(), parameter_data());
  return p;
}

Eigen::Vector3d RobotModel::end_effector(const Vector& q) const {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  table_->end_effector(q.data(), x.data(), parameter_data());
  return x;
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> RobotModel::end_effectors(const Vector& q) const {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> x(end_effector_count(), 3);
  if (end_effector_count() > 0) table_->end_effectors(q.data(), x.data(), parameter_data());
  return x;
}

Matrix RobotModel::end_effectors_jacobian(const Vector& q) const {
  Matrix J(3 * end_effector_count(), dof());
  if (end_effector_count() > 0) table_->end_effectors_jacobian(q.data(), J.data(), parameter_data());
  return J;
}

Matrix RobotModel::end_effectors_generalized_jacobian(const Vector& q) const {
  const int E = end_effector_count();
  Matrix J = Matrix::Zero(3 * E, dof());
  if (!free_floating() || E == 0) return J;
  if (table_->end_effectors_generalized_jacobian) {
    table_->end_effectors_generalized_jacobian(q.data(), J.data(), parameter_data());
    return J;
  }
  return differenced_generalized_jacobian(q, [&](const Vector& x) {
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> p = end_effectors(x);
    p.rowwise() += base_cm_from_system_cm(x).transpose();
    return p;
  });
}

template <class Points>
Matrix RobotModel::differenced_generalized_jacobian(const Vector& q, const Points& points) const {
  const auto p = points(q);
  Matrix J = Matrix::Zero(3 * p.rows(), dof());
  for (int k = 0; k < dof(); ++k) {
    const double h = 1e-6 * (1.0 + std::abs(q[k]));
    Vector plus = q, minus = q, unit = Vector::Zero(dof());
    plus[k] += h;
    minus[k] -= h;
    unit[k] = 1.0;
    const Eigen::Vector3d w0 = base_velocity(q, unit).angular;
    const Eigen::Vector3d omega = planar() ? Eigen::Vector3d(0, 0, w0[0]) : w0;
    const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> dp = (points(plus) - points(minus)) / (2 * h);
    for (Eigen::Index e = 0; e < p.rows(); ++e)
      J.block<3, 1>(3 * e, k) = omega.cross(Eigen::Vector3d(p.row(e).transpose())) + dp.row(e).transpose();
  }
  return J;
}

Eigen::Vector3d RobotModel::base_cm_from_system_cm(const Vector& q) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  if ((free_floating() || attitude_controlled()) && table_->base_cm_from_system_cm)
    table_->base_cm_from_system_cm(q.data(), r.data(), parameter_data());
  return r;
}

Vector RobotModel::spring_force(const Vector& q) const {
  Vector f = Vector::Zero(dof());
  if (flexible()) table_->spring_force(q.data(), f.data(), parameter_data());
  return f;
}

Vector RobotModel::damping_force(const Vector& qd) const {
  Vector f = Vector::Zero(dof());
  if (flexible()) table_->damping_force(qd.data(), f.data(), parameter_data());
  return f;
}

Matrix RobotModel::motor_input() const {
  Matrix N = Matrix::Zero(dof(), motor_count());
  if (flexible()) table_->motor_input(N.data(), parameter_data());
  return N;
}

Vector RobotModel::joint_forces(const Vector& q, const Vector& qd) const {
  Vector f = gravity(q);
  if (flexible()) f += spring_force(q) + damping_force(qd);
  return f;
}

Matrix RobotModel::generalized_jacobian(const Vector& q) const {
  Matrix J = Matrix::Zero(3, dof());
  if (!free_floating()) return J;
  if (table_->generalized_jacobian) {
    table_->generalized_jacobian(q.data(), J.data(), parameter_data());
    return J;
  }
  return differenced_generalized_jacobian(q, [&](const Vector& x) {
    return Eigen::Matrix<double, 1, 3, Eigen::RowMajor>((end_effector(x) + base_cm_from_system_cm(x)).transpose());
  });
}

RobotModel::Momentum RobotModel::momentum(const Vector& q, const Vector& qd) const {
  Momentum m;
  if (!has_momentum()) return m;
  const int nb = table_->base_twist_dim, n = dof() + nb;
  Matrix H(n, n);
  table_->full_mass_matrix(q.data(), H.data(), parameter_data());
  BaseVelocity v = base_velocity(q, qd);
  Vector x(n);
  if (planar()) {
    x << v.linear[0], v.linear[1], v.angular[0], qd;
  } else {
    x << v.linear, v.angular, qd;
  }
  Vector p = H.topRows(nb) * x;
  const int angular_rows = planar() ? 1 : 3, linear_rows = planar() ? 2 : 3;
  for (int r = 0; r < linear_rows; ++r) m.linear[r] = p[r];
  if (planar()) m.angular[2] = p[2];
  else m.angular = p.segment<3>(3);
  for (int k = 0; k < n; ++k)
    m.scale = std::max(m.scale, (H.block(linear_rows, k, angular_rows, 1) * x[k]).norm());
  return m;
}

}  // namespace recoverdyn::runtime
