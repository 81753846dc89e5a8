#include "runtime/simulation/simulator.hpp"

#include "runtime/setup_error.hpp"
#include "runtime/simulation/simulation_stop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace recoverdyn::runtime {

namespace {

Eigen::Matrix3d planar_rotation(double theta) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(0, 0) = std::cos(theta);
  R(0, 1) = -std::sin(theta);
  R(1, 0) = std::sin(theta);
  R(1, 1) = std::cos(theta);
  return R;
}

// A tree or named end effectors: the CSV also says how the links hang together (for `plot`).
bool has_structure_columns(const RobotModel& model) {
  bool tree = false;
  for (int k = 0; k < model.link_count(); ++k) tree = tree || model.link_parents()[k] != k - 1;
  return tree || model.end_effector_count() > 0;
}

}  // namespace

std::size_t SimulationResult::column(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("no column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

bool SimulationResult::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::vector<double> SimulationResult::series(const std::string& name) const {
  std::size_t c = column(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[c]);
  return out;
}

Simulator::Simulator(const RobotModel& model, const Controller& controller, SimulationSetup setup)
    : model_(model), controller_(controller), setup_(std::move(setup)) {
  const int n = model_.dof();
  if (setup_.q0.size() != n || setup_.qd0.size() != n)
    throw std::invalid_argument(fmt::format("initial state needs {} coordinates and {} rates", n, n));
  for (int i : setup_.failed_joints)
    if (i < 0 || i >= n) throw std::invalid_argument("failed joint index out of range");
  if (!(setup_.duration > 0)) throw std::invalid_argument("duration must be positive");
  if (!(setup_.output_period > 0)) throw std::invalid_argument("output period must be positive");
  if (model_.free_floating()) {
    attitude_ = model_.planar() ? Attitude::planar_angle : Attitude::quaternion;
    attitude_size_ = model_.planar() ? 1 : 4;
    setup_.base_attitude0.normalize();
  } else if (model_.base() == BaseKind::floating) {
    if (!model_.planar())
      throw SetupError("the simulator does not support spatial floating bases (quasi-velocity base "
                       "coordinates); use a fixed or free-floating base");
    planar_floating_x_ = model_.index_of("x0");
    planar_floating_y_ = model_.index_of("y0");
    planar_floating_theta_ = model_.index_of("theta0");
  } else if (model_.attitude_controlled()) {
    if (!model_.planar())
      throw SetupError("the simulator supports planar attitude-controlled bases only (theta0 a coordinate)");
    attitude_coordinate_ = model_.index_of("theta0");
  }
  stateful_ = dynamic_cast<const StatefulController*>(&controller_);
  if (stateful_) controller_states_ = stateful_->state_size();
}

std::size_t Simulator::state_size() const {
  return controller_offset() + static_cast<std::size_t>(controller_states_);
}

std::vector<std::string> Simulator::column_names() const {
  const auto& names = model_.coordinate_names();
  std::vector<std::string> c{"t"};
  for (const auto& s : names) c.push_back(s);
  if (attitude_ == Attitude::planar_angle) c.push_back("theta0");
  if (attitude_ == Attitude::quaternion)
    for (const char* s : {"base_qw", "base_qx", "base_qy", "base_qz"}) c.emplace_back(s);
  for (const auto& s : names) c.push_back(s + "_dot");
  if (attitude_ == Attitude::planar_angle) c.push_back("theta0_dot");
  if (attitude_ == Attitude::quaternion)
    for (const char* s : {"base_wx", "base_wy", "base_wz"}) c.emplace_back(s);
  for (const auto& s : names) c.push_back("tau_" + s);
  const bool spatial = !model_.planar();
  auto point = [&](const std::string& p) {
    c.push_back(p + "_x");
    c.push_back(p + "_y");
    if (spatial) c.push_back(p + "_z");
  };
  point("base");
  for (int k = 1; k <= model_.link_count(); ++k) point("joint" + std::to_string(k));
  point("ee");
  // Named end effectors, then the tree's structure for plotting (constant columns, 1-based like
  // joint<k>: joint<k>_parent is the joint whose link joint k is mounted on, 0 the base;
  // <ee>_link the joint of the link the end effector is on).
  for (const auto& e : model_.end_effector_names()) point(e);
  if (has_structure_columns(model_)) {
    for (int k = 1; k <= model_.link_count(); ++k) c.push_back("joint" + std::to_string(k) + "_parent");
    for (const auto& e : model_.end_effector_names()) c.push_back(e + "_link");
  }
  c.emplace_back("kinetic_energy");
  c.emplace_back("power_balance");
  c.emplace_back("energy_balance");
  if (model_.has_momentum()) {
    if (model_.planar()) {
      c.emplace_back("angular_momentum");
    } else {
      for (const char* s : {"angular_momentum_x", "angular_momentum_y", "angular_momentum_z"}) c.emplace_back(s);
    }
    c.emplace_back("momentum_scale");
  }
  if (attitude_ == Attitude::quaternion) c.emplace_back("quaternion_norm_error");
  // Flexible joints: the motor torques tau_m (N tau_m is tau_theta_m, eq. 19c).
  for (int k = 1; k <= model_.motor_count(); ++k) c.push_back("motor_torque" + std::to_string(k));
  if (stateful_)
    for (const auto& name : stateful_->output_columns()) c.push_back(name);
  return c;
}

ControlResult Simulator::applied_torque(double t, const Vector& q, const Vector& qd, Vector& tau) const {
  if (stateful_) return applied_torque(t, q, qd, stateful_->initial_state(q, qd), tau);
  return applied_torque(t, q, qd, Vector(), tau);
}

ControlResult Simulator::applied_torque(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& tau) const {
  ControlResult status = stateful_ ? stateful_->compute_with_state(t, q, qd, z, tau) : controller_.compute(t, q, qd, tau);
  if (tau.size() != model_.dof()) tau.conservativeResize(model_.dof());
  // A failed joint's actuator produces no torque at all (paper 1 eq. 2): exactly 0.
  for (int i : setup_.failed_joints) tau[i] = 0.0;
  return status;
}

void Simulator::derivative(const OdeState& x, OdeState& dxdt, double t) const {
  const int n = model_.dof();
  Eigen::Map<const Vector> q(x.data(), n), qd(x.data() + n, n);
  dxdt.resize(x.size());
  Vector tau;
  const Vector z = Eigen::Map<const Vector>(x.data() + controller_offset(), controller_states_);
  ControlResult status = applied_torque(t, q, qd, z, tau);
  if (!status.ok) throw SimulationStop{fmt::format("t = {:.6g} s: {}", t, status.message)};
  std::optional<Vector> qdd = model_.forward_dynamics(q, qd, tau);
  if (!qdd || !qdd->allFinite())
    throw SimulationStop{fmt::format("t = {:.6g} s: the mass matrix is singular (no forward dynamics)", t)};
  std::copy(qd.data(), qd.data() + n, dxdt.begin());
  std::copy(qdd->data(), qdd->data() + n, dxdt.begin() + n);
  const std::size_t a = static_cast<std::size_t>(2 * n);
  if (attitude_ != Attitude::none) {
    BaseVelocity v = model_.base_velocity(q, qd);
    if (attitude_ == Attitude::planar_angle) {
      dxdt[a] = v.angular[0];
    } else {
      // qdot = 1/2 q (x) (0, w_base) for a body-frame angular velocity; the added
      // lambda/2 (1 - |q|^2) q vanishes on the unit sphere and pulls the integrated quaternion
      // back to it, so integration errors do not accumulate in its norm.
      const double w = x[a], qx = x[a + 1], qy = x[a + 2], qz = x[a + 3];
      const double wx = v.angular[0], wy = v.angular[1], wz = v.angular[2];
      const double pull = 0.5 * setup_.quaternion_stabilization * (1.0 - (w * w + qx * qx + qy * qy + qz * qz));
      dxdt[a] = 0.5 * (-qx * wx - qy * wy - qz * wz) + pull * w;
      dxdt[a + 1] = 0.5 * (w * wx + qy * wz - qz * wy) + pull * qx;
      dxdt[a + 2] = 0.5 * (w * wy + qz * wx - qx * wz) + pull * qy;
      dxdt[a + 3] = 0.5 * (w * wz + qx * wy - qy * wx) + pull * qz;
    }
  }
  // W = integral of the joint power, less what the drive dampers dissipate (eq. 16b).
  dxdt[a + static_cast<std::size_t>(attitude_size_)] = tau.dot(qd) - model_.damping_force(qd).dot(qd);
  if (stateful_) {
    Vector dz;
    stateful_->state_derivative(t, q, qd, z, dz);
    std::copy(dz.data(), dz.data() + controller_states_, dxdt.begin() + static_cast<std::ptrdiff_t>(controller_offset()));
  }
}

std::vector<double> Simulator::sample(const OdeState& x, double t, double energy0) const {
  const int n = model_.dof();
  const Vector q = Eigen::Map<const Vector>(x.data(), n), qd = Eigen::Map<const Vector>(x.data() + n, n);
  const std::size_t a = static_cast<std::size_t>(2 * n);
  std::vector<double> row{t};
  row.insert(row.end(), q.data(), q.data() + n);

  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // inertial position of the base frame origin
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  double quaternion_norm = 1;
  if (attitude_ == Attitude::planar_angle) {
    row.push_back(x[a]);
    R0 = planar_rotation(x[a]);
  } else if (attitude_ == Attitude::quaternion) {
    attitude = Eigen::Quaterniond(x[a], x[a + 1], x[a + 2], x[a + 3]);
    quaternion_norm = attitude.norm();
    attitude.normalize();
    for (double v : {attitude.w(), attitude.x(), attitude.y(), attitude.z()}) row.push_back(v);
    R0 = attitude.toRotationMatrix();
  } else if (planar_floating_theta_ >= 0) {
    R0 = planar_rotation(q[planar_floating_theta_]);
    if (planar_floating_x_ >= 0) origin[0] = q[planar_floating_x_];
    if (planar_floating_y_ >= 0) origin[1] = q[planar_floating_y_];
  } else if (attitude_coordinate_ >= 0) {
    R0 = planar_rotation(q[attitude_coordinate_]);  // CM fixed at the origin (eq. 27)
  }
  row.insert(row.end(), qd.data(), qd.data() + n);
  BaseVelocity v = model_.base_velocity(q, qd);
  if (attitude_ == Attitude::planar_angle) row.push_back(v.angular[0]);
  if (attitude_ == Attitude::quaternion)
    for (int k = 0; k < 3; ++k) row.push_back(v.angular[k]);

  Vector tau;
  const Vector z = Eigen::Map<const Vector>(x.data() + controller_offset(), controller_states_);
  ControlResult status = applied_torque(t, q, qd, z, tau);
  if (!status.ok) throw SimulationStop{fmt::format("t = {:.6g} s: {}", t, status.message)};
  row.insert(row.end(), tau.data(), tau.data() + n);

  const int dim = model_.position_dim();
  const Eigen::Vector3d offset = model_.base_cm_from_system_cm(q);  // zero unless free-floating
  auto put = [&](const Eigen::Vector3d& p_base_frame) {
    Eigen::Vector3d r = origin + R0 * (p_base_frame + offset);
    for (int k = 0; k < dim; ++k) row.push_back(r[k]);
  };
  put(Eigen::Vector3d::Zero());
  auto origins = model_.link_origins(q);
  for (int k = 0; k < model_.link_count(); ++k) put(origins.row(k).transpose());
  put(model_.end_effector(q));
  if (model_.end_effector_count() > 0) {
    const auto points = model_.end_effectors(q);
    for (int e = 0; e < model_.end_effector_count(); ++e) put(points.row(e).transpose());
  }
  if (has_structure_columns(model_)) {
    for (int parent : model_.link_parents()) row.push_back(parent + 1);
    for (int link : model_.end_effector_links()) row.push_back(link + 1);
  }

  const double T = model_.kinetic_energy(q, qd);
  const double V = model_.potential_energy(q);
  row.push_back(T);
  // dT/dt along the motion, by a central difference of the T kernel in the direction (qd, qdd):
  // truncation O(h^2) and round-off O(eps T / h) are both ~1e-10 relative for this h.
  std::optional<Vector> qdd = model_.forward_dynamics(q, qd, tau);
  double power_balance = std::numeric_limits<double>::quiet_NaN();
  if (qdd) {
    const double h = 1e-5 / (1.0 + qd.lpNorm<Eigen::Infinity>() + std::sqrt(qdd->lpNorm<Eigen::Infinity>()));
    const double dTdt = (model_.kinetic_energy(q + h * qd, qd + h * *qdd) -
                         model_.kinetic_energy(q - h * qd, qd - h * *qdd)) / (2 * h);
    power_balance = dTdt + model_.joint_forces(q, qd).dot(qd) - tau.dot(qd);  // + springs, dampers
  }
  row.push_back(power_balance);
  row.push_back(T + V - energy0 - x[a + static_cast<std::size_t>(attitude_size_)]);
  if (model_.has_momentum()) {
    RobotModel::Momentum m = model_.momentum(q, qd);
    if (model_.planar()) {
      row.push_back(m.angular[2]);
    } else {
      const Eigen::Vector3d L = R0 * m.angular;  // inertial axes
      for (int k = 0; k < 3; ++k) row.push_back(L[k]);
    }
    row.push_back(m.scale);
  }
  if (attitude_ == Attitude::quaternion) row.push_back(quaternion_norm - 1.0);
  if (model_.motor_count() > 0) {
    // tau_m from N tau_m = tau (least squares; exact for N = [0; n]).
    const Matrix N = model_.motor_input();
    const Vector motor = N.colPivHouseholderQr().solve(tau);
    row.insert(row.end(), motor.data(), motor.data() + motor.size());
  }
  if (stateful_) {
    const std::vector<double> extra = stateful_->outputs(t, q, qd, z);
    row.insert(row.end(), extra.begin(), extra.end());
  }
  return row;
}

void Simulator::closed_loop_derivative(const OdeState& x, OdeState& dxdt, double t) const {
  try {
    derivative(x, dxdt, t);
  } catch (const SimulationStop& stop) {
    throw std::runtime_error(stop.reason);
  }
}

bool Simulator::analytic_jacobian_used() const {
  switch (setup_.stiff.jacobian) {
    case StiffJacobian::analytic: return true;
    case StiffJacobian::finite_difference: return false;
    case StiffJacobian::automatic: break;
  }
  return model_.has_dynamics_derivatives() && (stateful_ ? stateful_->exact_jacobian() : controller_.exact_jacobian());
}

Vector Simulator::controller_state(const OdeState& x) const {
  return Eigen::Map<const Vector>(x.data() + controller_offset(), controller_states_);
}

OdeState Simulator::initial_state() const {
  const int n = model_.dof();
  OdeState x(state_size(), 0.0);
  std::copy(setup_.q0.data(), setup_.q0.data() + n, x.begin());
  std::copy(setup_.qd0.data(), setup_.qd0.data() + n, x.begin() + n);
  const std::size_t a = static_cast<std::size_t>(2 * n);
  if (attitude_ == Attitude::planar_angle) x[a] = setup_.base_angle0;
  if (attitude_ == Attitude::quaternion) {
    x[a] = setup_.base_attitude0.w();
    x[a + 1] = setup_.base_attitude0.x();
    x[a + 2] = setup_.base_attitude0.y();
    x[a + 3] = setup_.base_attitude0.z();
  }
  if (stateful_) {
    const Vector z0 = stateful_->initial_state(setup_.q0, setup_.qd0);
    std::copy(z0.data(), z0.data() + controller_states_, x.begin() + static_cast<std::ptrdiff_t>(controller_offset()));
  }
  return x;
}

SimulationResult Simulator::run(const ProgressCallback& progress) const {
  SimulationResult result;
  result.columns = column_names();
  OdeState x = initial_state();
  const double energy0 = model_.kinetic_energy(setup_.q0, setup_.qd0) + model_.potential_energy(setup_.q0);
  const std::vector<double> times = sample_times(0.0, setup_.duration, setup_.output_period);
  auto rhs = [&](const OdeState& s, OdeState& d, double t) { derivative(s, d, t); };
  auto observe = [&](const OdeState& s, double t) {
    for (double v : s)
      if (!std::isfinite(v)) throw SimulationStop{fmt::format("t = {:.6g} s: the state is no longer finite", t)};
    result.rows.push_back(sample(s, t, energy0));
    if (progress) progress(t, setup_.duration);
  };
  try {
    const auto start = std::chrono::steady_clock::now();
    struct Clock {  // wall time also when the run ends early
      std::chrono::steady_clock::time_point start;
      double& seconds;
      ~Clock() { seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
    } clock{start, result.wall_seconds};
    if (setup_.stiff.enabled) {
      // The closed-loop Jacobian of closed_loop_jacobian.cpp where the scenario asks for it, and by
      // default where it is exact (emitted derivative kernels, a law with exact partials).
      Matrix J;
      OdeJacobian analytic;
      if (analytic_jacobian_used())
        analytic = [&](const OdeState& s, double t, std::vector<double>& dfdx, OdeState& dfdt) {
          jacobian(s, t, J, dfdt);
          dfdx.assign(J.data(), J.data() + J.size());  // row-major
        };
      StiffStatistics stats = integrate_sampled_stiff(rhs, x, times, setup_.stiff, observe, analytic);
      result.rhs_evaluations = stats.rhs_evaluations;
      result.jacobian_evaluations = stats.jacobian_evaluations;
      result.steps = stats.steps;
      result.rejected_steps = stats.rejected_steps;
      result.analytic_jacobian = stats.analytic_jacobian;
    } else {
      IntegratorSettings settings = setup_.integrator;
      result.rhs_evaluations = integrate_sampled(rhs, x, times, settings, observe, &result.steps);
    }
  } catch (const SimulationStop& stop) {
    result.completed = false;
    result.stop_reason = stop.reason;
  } catch (const IntegrationStalled& stall) {
    result.completed = false;
    result.stop_reason = stall.what();
  }
  result.final_state = x;
  return result;
}

}  // namespace recoverdyn::runtime
