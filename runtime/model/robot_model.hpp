// Eigen view of one generated robot (a KernelTable): the quantities the simulator and the
// controllers need, with the table's optional kernels filled in from the mandatory ones
// (forward dynamics from H and b, kinetic energy from H) so hand-written and generated tables
// behave the same. The model holds the current values of the robot's design parameters
// (the description's defaults until set) and passes them to every kernel, so a run can change
// a link length or a mass without regenerating the kernels.
#pragma once

#include "runtime/model/kernel_table.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::runtime {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BaseVelocity {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // base frame; planar: only [0] is used (about z)
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // base-CM velocity, base frame (planar: x, y)
};

// Exact first derivatives of the equations of motion (eq. 1) at one state; row-major dof x dof,
// entry (i, k) = d(output_i)/d(input_k). dtau/dqdd = H (mass_matrix), dqdd/dtau = H^-1.
struct InverseDynamicsDerivatives {
  Vector tau;             // H qdd + C qd + joint_forces
  Matrix dtau_dq, dtau_dqd;
};
struct ForwardDynamicsDerivatives {
  Vector qdd;             // forward_dynamics
  Matrix dqdd_dq, dqdd_dqd, dqdd_dtau;
};

class RobotModel {
 public:
  // Throws std::invalid_argument when a kernel the runtime cannot do without is missing.
  explicit RobotModel(const KernelTable& table);

  const KernelTable& table() const { return *table_; }
  const std::string& name() const { return name_; }
  int dof() const { return table_->dof; }
  bool planar() const { return table_->planar; }
  BaseKind base() const { return table_->base; }
  bool free_floating() const { return table_->base == BaseKind::free_floating; }
  int link_count() const { return table_->link_count; }
  const std::vector<std::string>& coordinate_names() const { return names_; }
  // Index of a coordinate by name, -1 if none.
  int index_of(const std::string& coordinate) const;
  // Spatial dimension of positions: 2 planar, 3 spatial.
  int position_dim() const { return planar() ? 2 : 3; }

  // Design parameters (the description's symbols) in the kernels' order, and their current values.
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  const std::vector<double>& parameter_values() const { return parameter_values_; }
  // Throws std::invalid_argument for a name that is not a parameter of this robot.
  void set_parameter(const std::string& name, double value);

  // Paper 1 failure recovery: the generated kernels of the pair (failed, sacrificed), nullptr
  // when the table has none for it (not coupled, or not generated).
  const RecoveryKernels* recovery_kernel(int failed, int sacrificed) const;
  // The generated eq. (12) law of `kernels`: tau~ = C~ + H~ (Kp (z_des - z) - Kd zdot) in the
  // working rows, 0 at the failed joint; z_des, kp, kd have dof - 1 entries (z = q without the
  // sacrificed joint). Singular (tau = 0) when |h_ij| < singular_threshold sqrt(|h_ii h_jj|).
  KernelStatus failure_recovery_torque(const RecoveryKernels& kernels, const Vector& q, const Vector& qd,
                                       const Vector& z_des, const Vector& kp, const Vector& kd,
                                       double singular_threshold, Vector& tau) const;

  Matrix mass_matrix(const Vector& q) const;
  Vector bias(const Vector& q, const Vector& qd) const;           // C(q, qd) qd
  Vector gravity(const Vector& q) const;                          // zero without gravity
  // dg/dq (symmetric; zero without gravity): the kernel, else central differences of gravity.
  Matrix gravity_derivative(const Vector& q) const;
  bool has_gravity() const { return table_->gravity != nullptr; }
  // H and h = C qd + joint_forces at one state (tau = H qdd + h, eq. 1): the fused kernel (one
  // trigonometric pass) when the table has it.
  void dynamics(const Vector& q, const Vector& qd, Matrix& H, Vector& h) const;
  // h = C qd + joint_forces, the inverse dynamics at qdd = 0.
  Vector nonlinear_effects(const Vector& q, const Vector& qd) const;
  // qdd = H^-1 (tau - b - g); nullopt when H is singular (not numerically positive definite).
  std::optional<Vector> forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const;
  // The partials of tau = H qdd + h and of qdd = H^-1 (tau - h): the emitted kernels when the
  // table has them (has_dynamics_derivatives), else central differences of the value kernels
  // (forward: through dtau/dq and dtau/dqd at qdd = forward_dynamics, dqdd/dq = -H^-1 dtau/dq,
  // with one Cholesky factor of H). nullopt where forward_dynamics is singular.
  InverseDynamicsDerivatives inverse_dynamics_derivatives(const Vector& q, const Vector& qd, const Vector& qdd) const;
  std::optional<ForwardDynamicsDerivatives> forward_dynamics_derivatives(const Vector& q, const Vector& qd,
                                                                         const Vector& tau) const;
  bool has_dynamics_derivatives() const {
    return table_->inverse_dynamics_derivatives != nullptr && table_->forward_dynamics_derivatives != nullptr;
  }
  double kinetic_energy(const Vector& q, const Vector& qd) const;
  double potential_energy(const Vector& q) const;                 // 0 without gravity

  // Free-floating: base twist from momentum conservation (zero momentum).
  BaseVelocity base_velocity(const Vector& q, const Vector& qd) const;
  // Base-frame positions (fixed base: world) of the link-frame origins (link_count x 3).
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> link_origins(const Vector& q) const;
  Eigen::Vector3d end_effector(const Vector& q) const;
  // Kinematic trees: the link each joint is mounted on (-1: the base), link_count entries; a
  // serial chain (table without link_parents) gives k - 1.
  const std::vector<int>& link_parents() const { return link_parents_; }
  // The description's named end effectors (empty without), the link each is on, and their
  // positions (E x 3, rows in end_effector_names order, frames as end_effector), stacked linear
  // Jacobians (3 E x dof, base at rest) and, free-floating, stacked generalized Jacobians J*
  // (3 E x dof; central differences as generalized_jacobian's where the table lacks the kernel).
  const std::vector<std::string>& end_effector_names() const { return end_effector_names_; }
  const std::vector<int>& end_effector_links() const { return end_effector_links_; }
  int end_effector_count() const { return static_cast<int>(end_effector_names_.size()); }
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> end_effectors(const Vector& q) const;
  Matrix end_effectors_jacobian(const Vector& q) const;
  Matrix end_effectors_generalized_jacobian(const Vector& q) const;
  // Free-floating: base CM relative to the system CM, base frame.
  Eigen::Vector3d base_cm_from_system_cm(const Vector& q) const;

  // Free-floating with a full_mass_matrix kernel: the base rows of H_full (v0, w0, qd), i.e. the
  // system's linear momentum and its angular momentum about the base CM, in base axes.
  bool has_momentum() const { return free_floating() && table_->full_mass_matrix && table_->base_twist_dim > 0; }
  struct Momentum {
    Eigen::Vector3d linear = Eigen::Vector3d::Zero();
    Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // planar: [2] (about z)
    double scale = 0;  // largest single contribution |H_ang,k x_k| (a body-momentum scale)
  };
  Momentum momentum(const Vector& q, const Vector& qd) const;

  // ---- Flexible joints (paper 2) and attitude-controlled bases (eq. 27).
  bool attitude_controlled() const { return table_->base == BaseKind::attitude_controlled; }
  // Motors on every joint: coordinates [base..., q (motor_count), theta_m (motor_count)].
  bool flexible() const { return table_->motor_count > 0 && table_->spring_force && table_->damping_force && table_->motor_input; }
  int motor_count() const { return flexible() ? table_->motor_count : 0; }
  int first_link_coordinate() const { return dof() - 2 * motor_count(); }   // index of q1
  int first_motor_coordinate() const { return dof() - motor_count(); }      // index of theta_m1
  Vector spring_force(const Vector& q) const;    // dV_el/dTheta (eq. 16a); zero when rigid
  Vector damping_force(const Vector& qd) const;  // dD/dTheta_dot (eq. 16b); zero when rigid
  Matrix motor_input() const;                    // N (dof x motor_count), eq. (19c)
  // Generalized forces besides inertia and bias: g + spring + damping (the forward dynamics
  // solves H qdd = tau - bias - joint_forces).
  Vector joint_forces(const Vector& q, const Vector& qd) const;
  // Free-floating: J* (3 x dof), base-frame components of the inertial end-effector velocity
  // relative to the (fixed) system CM per coordinate rate, at zero momentum. The kernel when the
  // table has one, else central differences of R0 (p_ee + base_cm_from_system_cm) with the base
  // rotation from base_velocity (exact in theta0, O(h^2) in q).
  Matrix generalized_jacobian(const Vector& q) const;

 private:
  // The generalized Jacobians' fallback where the table lacks the kernel: base-frame components
  // of d/dt [R0 (p_e + r)] = w0 x (p_e + r) + d(p_e + r)/dq qd for the rows p_e of points(q)
  // (E x 3 with r added), column by column (qd = unit vector k): w0 from the momentum map,
  // d(p_e + r)/dq_k by a central difference. 3 E x dof.
  template <class Points>
  Matrix differenced_generalized_jacobian(const Vector& q, const Points& points) const;
  // tau = H qdd + h: the inverse_dynamics kernel when the table has one.
  Vector inverse_dynamics_value(const Vector& q, const Vector& qd, const Vector& qdd) const;
  // The derivatives' fallback: column k = (f(x + h_k e_k) - f(x - h_k e_k)) / (2 h_k), the step
  // h_k = eps^(1/3) (1 + |x_k|) balancing truncation against round-off per entry.
  template <class Function>
  static Matrix central_differences(const Vector& x, const Function& f);
  // The parameter values as the kernels read them.
  const double* parameter_data() const { return parameter_values_.empty() ? nullptr : parameter_values_.data(); }

  const KernelTable* table_;
  std::string name_;
  std::vector<std::string> names_;
  std::vector<std::string> parameter_names_;
  std::vector<double> parameter_values_;
  std::vector<int> link_parents_;
  std::vector<std::string> end_effector_names_;
  std::vector<int> end_effector_links_;
};

}  // namespace recoverdyn::runtime
