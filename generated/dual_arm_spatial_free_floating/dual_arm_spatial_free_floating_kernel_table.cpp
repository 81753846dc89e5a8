// dual_arm_spatial_free_floating: the runtime's KernelTable, every kernel of
// runtime/model/kernel_catalogue.def this robot has, with the design parameters passed as an array.
// Generated from robots/dual_arm_spatial_free_floating.yaml; do not edit.
#include "dual_arm_spatial_free_floating.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::dual_arm_spatial_free_floating {

const runtime::KernelTable& kernel_table();

namespace {

// No design parameters.
Parameters parameters_from(const double* /*p*/) { return Parameters{}; }

// Kinematic tree: the link each joint is mounted on (-1: the base).
constexpr int link_parents[link_count] = {-1, 0, 1, 2, 3, 4, -1, 6, 7, 8, 9, 10};

// Named end effectors (the rows of end_effectors) and the link each is on.
constexpr int end_effector_count = 2;
const char* const end_effector_names[end_effector_count] = {"arm_a", "arm_b"};
constexpr int end_effector_links[end_effector_count] = {5, 11};

void table_mass_matrix(const double* q, double* H, const double* p) { mass_matrix(q, H, parameters_from(p)); }
void table_bias(const double* q, const double* qd, double* b, const double* p) { bias(q, qd, b, parameters_from(p)); }
void table_coriolis_matrix(const double* q, const double* qd, double* C, const double* p) { coriolis_matrix(q, qd, C, parameters_from(p)); }
void table_inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau, const double* p) { inverse_dynamics(q, qd, qdd, tau, parameters_from(p)); }
void table_dynamics(const double* q, const double* qd, double* H, double* h, const double* p) { dynamics(q, qd, H, h, parameters_from(p)); }
void table_nonlinear_effects(const double* q, const double* qd, double* h, const double* p) { nonlinear_effects(q, qd, h, parameters_from(p)); }
runtime::KernelStatus table_forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd, const double* p) { return forward_dynamics(q, qd, tau, qdd, parameters_from(p)) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
double table_kinetic_energy(const double* q, const double* qd, const double* p) { return kinetic_energy(q, qd, parameters_from(p)); }
void table_full_mass_matrix(const double* q, double* Hf, const double* p) { full_mass_matrix(q, Hf, parameters_from(p)); }
void table_base_velocity(const double* q, const double* qd, double* omega0, double* v0, const double* p) { base_velocity(q, qd, omega0, v0, parameters_from(p)); }
void table_generalized_jacobian(const double* q, double* J, const double* p) { generalized_jacobian(q, J, parameters_from(p)); }
void table_end_effectors_generalized_jacobian(const double* q, double* J, const double* p) { end_effectors_generalized_jacobian(q, J, parameters_from(p)); }
void table_end_effector(const double* q, double* x, const double* p) { end_effector(q, x, parameters_from(p)); }
void table_end_effector_jacobian(const double* q, double* J, const double* p) { end_effector_jacobian(q, J, parameters_from(p)); }
void table_link_origins(const double* q, double* origins, const double* p) { link_origins(q, origins, parameters_from(p)); }
void table_end_effectors(const double* q, double* x, const double* p) { end_effectors(q, x, parameters_from(p)); }
void table_end_effectors_jacobian(const double* q, double* J, const double* p) { end_effectors_jacobian(q, J, parameters_from(p)); }
void table_base_cm_from_system_cm(const double* q, double* r, const double* p) { base_cm_from_system_cm(q, r, parameters_from(p)); }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa4_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa4_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa4_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa4_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa5_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa5_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa5_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa5_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa6_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa6_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa6_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa6_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb4_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb4_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb4_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb4_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb5_sacrificed_qb6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb5_sacrificed_qb6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb5_sacrificed_qb6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb5_sacrificed_qb6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qa6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qa6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qa6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qa6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qb4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qb4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qb4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qb4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb6_sacrificed_qb5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb6_sacrificed_qb5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb6_sacrificed_qb5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb6_sacrificed_qb5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }

}  // namespace

const runtime::KernelTable& kernel_table() {
  static const runtime::KernelTable table = [] {
    runtime::KernelTable t;
    t.name = robot_name;
    t.dof = dof;
    t.coordinate_names = coordinate_names;
    t.planar = false;
    t.base = runtime::BaseKind::free_floating;
    t.link_count = link_count;
    t.link_parents = link_parents;
    t.end_effector_count = end_effector_count;
    t.end_effector_names = end_effector_names;
    t.end_effector_links = end_effector_links;
    t.base_twist_dim = base_twist_dim;
    t.mass_matrix = &table_mass_matrix;
    t.bias = &table_bias;
    t.coriolis_matrix = &table_coriolis_matrix;
    t.inverse_dynamics = &table_inverse_dynamics;
    t.dynamics = &table_dynamics;
    t.nonlinear_effects = &table_nonlinear_effects;
    t.forward_dynamics = &table_forward_dynamics;
    t.kinetic_energy = &table_kinetic_energy;
    t.full_mass_matrix = &table_full_mass_matrix;
    t.base_velocity = &table_base_velocity;
    t.generalized_jacobian = &table_generalized_jacobian;
    t.end_effectors_generalized_jacobian = &table_end_effectors_generalized_jacobian;
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.link_origins = &table_link_origins;
    t.end_effectors = &table_end_effectors;
    t.end_effectors_jacobian = &table_end_effectors_jacobian;
    t.base_cm_from_system_cm = &table_base_cm_from_system_cm;
    static runtime::RecoveryKernels recovery[132];
    recovery[0].failed = 0;
    recovery[0].sacrificed = 1;
    recovery[0].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qa2;
    recovery[0].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qa2;
    recovery[1].failed = 0;
    recovery[1].sacrificed = 2;
    recovery[1].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qa3;
    recovery[1].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qa3;
    recovery[2].failed = 0;
    recovery[2].sacrificed = 3;
    recovery[2].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qa4;
    recovery[2].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qa4;
    recovery[3].failed = 0;
    recovery[3].sacrificed = 4;
    recovery[3].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qa5;
    recovery[3].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qa5;
    recovery[4].failed = 0;
    recovery[4].sacrificed = 5;
    recovery[4].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qa6;
    recovery[4].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qa6;
    recovery[5].failed = 0;
    recovery[5].sacrificed = 6;
    recovery[5].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb1;
    recovery[5].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb1;
    recovery[6].failed = 0;
    recovery[6].sacrificed = 7;
    recovery[6].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb2;
    recovery[6].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb2;
    recovery[7].failed = 0;
    recovery[7].sacrificed = 8;
    recovery[7].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb3;
    recovery[7].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb3;
    recovery[8].failed = 0;
    recovery[8].sacrificed = 9;
    recovery[8].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb4;
    recovery[8].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb4;
    recovery[9].failed = 0;
    recovery[9].sacrificed = 10;
    recovery[9].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb5;
    recovery[9].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb5;
    recovery[10].failed = 0;
    recovery[10].sacrificed = 11;
    recovery[10].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb6;
    recovery[10].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb6;
    recovery[11].failed = 1;
    recovery[11].sacrificed = 0;
    recovery[11].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa1;
    recovery[11].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa1;
    recovery[12].failed = 1;
    recovery[12].sacrificed = 2;
    recovery[12].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa3;
    recovery[12].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa3;
    recovery[13].failed = 1;
    recovery[13].sacrificed = 3;
    recovery[13].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa4;
    recovery[13].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa4;
    recovery[14].failed = 1;
    recovery[14].sacrificed = 4;
    recovery[14].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa5;
    recovery[14].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa5;
    recovery[15].failed = 1;
    recovery[15].sacrificed = 5;
    recovery[15].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa6;
    recovery[15].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa6;
    recovery[16].failed = 1;
    recovery[16].sacrificed = 6;
    recovery[16].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb1;
    recovery[16].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb1;
    recovery[17].failed = 1;
    recovery[17].sacrificed = 7;
    recovery[17].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb2;
    recovery[17].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb2;
    recovery[18].failed = 1;
    recovery[18].sacrificed = 8;
    recovery[18].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb3;
    recovery[18].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb3;
    recovery[19].failed = 1;
    recovery[19].sacrificed = 9;
    recovery[19].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb4;
    recovery[19].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb4;
    recovery[20].failed = 1;
    recovery[20].sacrificed = 10;
    recovery[20].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb5;
    recovery[20].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb5;
    recovery[21].failed = 1;
    recovery[21].sacrificed = 11;
    recovery[21].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb6;
    recovery[21].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb6;
    recovery[22].failed = 2;
    recovery[22].sacrificed = 0;
    recovery[22].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa1;
    recovery[22].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa1;
    recovery[23].failed = 2;
    recovery[23].sacrificed = 1;
    recovery[23].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa2;
    recovery[23].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa2;
    recovery[24].failed = 2;
    recovery[24].sacrificed = 3;
    recovery[24].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa4;
    recovery[24].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa4;
    recovery[25].failed = 2;
    recovery[25].sacrificed = 4;
    recovery[25].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa5;
    recovery[25].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa5;
    recovery[26].failed = 2;
    recovery[26].sacrificed = 5;
    recovery[26].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa6;
    recovery[26].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa6;
    recovery[27].failed = 2;
    recovery[27].sacrificed = 6;
    recovery[27].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb1;
    recovery[27].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb1;
    recovery[28].failed = 2;
    recovery[28].sacrificed = 7;
    recovery[28].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb2;
    recovery[28].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb2;
    recovery[29].failed = 2;
    recovery[29].sacrificed = 8;
    recovery[29].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb3;
    recovery[29].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb3;
    recovery[30].failed = 2;
    recovery[30].sacrificed = 9;
    recovery[30].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb4;
    recovery[30].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb4;
    recovery[31].failed = 2;
    recovery[31].sacrificed = 10;
    recovery[31].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb5;
    recovery[31].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb5;
    recovery[32].failed = 2;
    recovery[32].sacrificed = 11;
    recovery[32].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb6;
    recovery[32].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb6;
    recovery[33].failed = 3;
    recovery[33].sacrificed = 0;
    recovery[33].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qa1;
    recovery[33].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qa1;
    recovery[34].failed = 3;
    recovery[34].sacrificed = 1;
    recovery[34].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qa2;
    recovery[34].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qa2;
    recovery[35].failed = 3;
    recovery[35].sacrificed = 2;
    recovery[35].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qa3;
    recovery[35].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qa3;
    recovery[36].failed = 3;
    recovery[36].sacrificed = 4;
    recovery[36].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qa5;
    recovery[36].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qa5;
    recovery[37].failed = 3;
    recovery[37].sacrificed = 5;
    recovery[37].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qa6;
    recovery[37].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qa6;
    recovery[38].failed = 3;
    recovery[38].sacrificed = 6;
    recovery[38].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb1;
    recovery[38].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb1;
    recovery[39].failed = 3;
    recovery[39].sacrificed = 7;
    recovery[39].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb2;
    recovery[39].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb2;
    recovery[40].failed = 3;
    recovery[40].sacrificed = 8;
    recovery[40].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb3;
    recovery[40].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb3;
    recovery[41].failed = 3;
    recovery[41].sacrificed = 9;
    recovery[41].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb4;
    recovery[41].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb4;
    recovery[42].failed = 3;
    recovery[42].sacrificed = 10;
    recovery[42].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb5;
    recovery[42].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb5;
    recovery[43].failed = 3;
    recovery[43].sacrificed = 11;
    recovery[43].reduced_dynamics = &table_reduced_dynamics_failed_qa4_sacrificed_qb6;
    recovery[43].failure_recovery_torque = &table_failure_recovery_torque_failed_qa4_sacrificed_qb6;
    recovery[44].failed = 4;
    recovery[44].sacrificed = 0;
    recovery[44].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qa1;
    recovery[44].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qa1;
    recovery[45].failed = 4;
    recovery[45].sacrificed = 1;
    recovery[45].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qa2;
    recovery[45].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qa2;
    recovery[46].failed = 4;
    recovery[46].sacrificed = 2;
    recovery[46].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qa3;
    recovery[46].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qa3;
    recovery[47].failed = 4;
    recovery[47].sacrificed = 3;
    recovery[47].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qa4;
    recovery[47].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qa4;
    recovery[48].failed = 4;
    recovery[48].sacrificed = 5;
    recovery[48].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qa6;
    recovery[48].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qa6;
    recovery[49].failed = 4;
    recovery[49].sacrificed = 6;
    recovery[49].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb1;
    recovery[49].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb1;
    recovery[50].failed = 4;
    recovery[50].sacrificed = 7;
    recovery[50].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb2;
    recovery[50].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb2;
    recovery[51].failed = 4;
    recovery[51].sacrificed = 8;
    recovery[51].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb3;
    recovery[51].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb3;
    recovery[52].failed = 4;
    recovery[52].sacrificed = 9;
    recovery[52].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb4;
    recovery[52].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb4;
    recovery[53].failed = 4;
    recovery[53].sacrificed = 10;
    recovery[53].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb5;
    recovery[53].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb5;
    recovery[54].failed = 4;
    recovery[54].sacrificed = 11;
    recovery[54].reduced_dynamics = &table_reduced_dynamics_failed_qa5_sacrificed_qb6;
    recovery[54].failure_recovery_torque = &table_failure_recovery_torque_failed_qa5_sacrificed_qb6;
    recovery[55].failed = 5;
    recovery[55].sacrificed = 0;
    recovery[55].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qa1;
    recovery[55].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qa1;
    recovery[56].failed = 5;
    recovery[56].sacrificed = 1;
    recovery[56].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qa2;
    recovery[56].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qa2;
    recovery[57].failed = 5;
    recovery[57].sacrificed = 2;
    recovery[57].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qa3;
    recovery[57].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qa3;
    recovery[58].failed = 5;
    recovery[58].sacrificed = 3;
    recovery[58].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qa4;
    recovery[58].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qa4;
    recovery[59].failed = 5;
    recovery[59].sacrificed = 4;
    recovery[59].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qa5;
    recovery[59].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qa5;
    recovery[60].failed = 5;
    recovery[60].sacrificed = 6;
    recovery[60].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb1;
    recovery[60].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb1;
    recovery[61].failed = 5;
    recovery[61].sacrificed = 7;
    recovery[61].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb2;
    recovery[61].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb2;
    recovery[62].failed = 5;
    recovery[62].sacrificed = 8;
    recovery[62].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb3;
    recovery[62].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb3;
    recovery[63].failed = 5;
    recovery[63].sacrificed = 9;
    recovery[63].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb4;
    recovery[63].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb4;
    recovery[64].failed = 5;
    recovery[64].sacrificed = 10;
    recovery[64].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb5;
    recovery[64].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb5;
    recovery[65].failed = 5;
    recovery[65].sacrificed = 11;
    recovery[65].reduced_dynamics = &table_reduced_dynamics_failed_qa6_sacrificed_qb6;
    recovery[65].failure_recovery_torque = &table_failure_recovery_torque_failed_qa6_sacrificed_qb6;
    recovery[66].failed = 6;
    recovery[66].sacrificed = 0;
    recovery[66].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa1;
    recovery[66].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa1;
    recovery[67].failed = 6;
    recovery[67].sacrificed = 1;
    recovery[67].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa2;
    recovery[67].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa2;
    recovery[68].failed = 6;
    recovery[68].sacrificed = 2;
    recovery[68].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa3;
    recovery[68].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa3;
    recovery[69].failed = 6;
    recovery[69].sacrificed = 3;
    recovery[69].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa4;
    recovery[69].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa4;
    recovery[70].failed = 6;
    recovery[70].sacrificed = 4;
    recovery[70].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa5;
    recovery[70].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa5;
    recovery[71].failed = 6;
    recovery[71].sacrificed = 5;
    recovery[71].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa6;
    recovery[71].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa6;
    recovery[72].failed = 6;
    recovery[72].sacrificed = 7;
    recovery[72].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb2;
    recovery[72].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb2;
    recovery[73].failed = 6;
    recovery[73].sacrificed = 8;
    recovery[73].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb3;
    recovery[73].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb3;
    recovery[74].failed = 6;
    recovery[74].sacrificed = 9;
    recovery[74].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb4;
    recovery[74].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb4;
    recovery[75].failed = 6;
    recovery[75].sacrificed = 10;
    recovery[75].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb5;
    recovery[75].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb5;
    recovery[76].failed = 6;
    recovery[76].sacrificed = 11;
    recovery[76].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb6;
    recovery[76].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb6;
    recovery[77].failed = 7;
    recovery[77].sacrificed = 0;
    recovery[77].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa1;
    recovery[77].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa1;
    recovery[78].failed = 7;
    recovery[78].sacrificed = 1;
    recovery[78].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa2;
    recovery[78].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa2;
    recovery[79].failed = 7;
    recovery[79].sacrificed = 2;
    recovery[79].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa3;
    recovery[79].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa3;
    recovery[80].failed = 7;
    recovery[80].sacrificed = 3;
    recovery[80].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa4;
    recovery[80].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa4;
    recovery[81].failed = 7;
    recovery[81].sacrificed = 4;
    recovery[81].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa5;
    recovery[81].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa5;
    recovery[82].failed = 7;
    recovery[82].sacrificed = 5;
    recovery[82].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa6;
    recovery[82].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa6;
    recovery[83].failed = 7;
    recovery[83].sacrificed = 6;
    recovery[83].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb1;
    recovery[83].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb1;
    recovery[84].failed = 7;
    recovery[84].sacrificed = 8;
    recovery[84].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb3;
    recovery[84].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb3;
    recovery[85].failed = 7;
    recovery[85].sacrificed = 9;
    recovery[85].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb4;
    recovery[85].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb4;
    recovery[86].failed = 7;
    recovery[86].sacrificed = 10;
    recovery[86].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb5;
    recovery[86].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb5;
    recovery[87].failed = 7;
    recovery[87].sacrificed = 11;
    recovery[87].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb6;
    recovery[87].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb6;
    recovery[88].failed = 8;
    recovery[88].sacrificed = 0;
    recovery[88].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa1;
    recovery[88].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa1;
    recovery[89].failed = 8;
    recovery[89].sacrificed = 1;
    recovery[89].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa2;
    recovery[89].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa2;
    recovery[90].failed = 8;
    recovery[90].sacrificed = 2;
    recovery[90].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa3;
    recovery[90].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa3;
    recovery[91].failed = 8;
    recovery[91].sacrificed = 3;
    recovery[91].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa4;
    recovery[91].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa4;
    recovery[92].failed = 8;
    recovery[92].sacrificed = 4;
    recovery[92].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa5;
    recovery[92].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa5;
    recovery[93].failed = 8;
    recovery[93].sacrificed = 5;
    recovery[93].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa6;
    recovery[93].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa6;
    recovery[94].failed = 8;
    recovery[94].sacrificed = 6;
    recovery[94].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb1;
    recovery[94].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb1;
    recovery[95].failed = 8;
    recovery[95].sacrificed = 7;
    recovery[95].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb2;
    recovery[95].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb2;
    recovery[96].failed = 8;
    recovery[96].sacrificed = 9;
    recovery[96].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb4;
    recovery[96].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb4;
    recovery[97].failed = 8;
    recovery[97].sacrificed = 10;
    recovery[97].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb5;
    recovery[97].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb5;
    recovery[98].failed = 8;
    recovery[98].sacrificed = 11;
    recovery[98].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb6;
    recovery[98].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb6;
    recovery[99].failed = 9;
    recovery[99].sacrificed = 0;
    recovery[99].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa1;
    recovery[99].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa1;
    recovery[100].failed = 9;
    recovery[100].sacrificed = 1;
    recovery[100].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa2;
    recovery[100].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa2;
    recovery[101].failed = 9;
    recovery[101].sacrificed = 2;
    recovery[101].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa3;
    recovery[101].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa3;
    recovery[102].failed = 9;
    recovery[102].sacrificed = 3;
    recovery[102].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa4;
    recovery[102].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa4;
    recovery[103].failed = 9;
    recovery[103].sacrificed = 4;
    recovery[103].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa5;
    recovery[103].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa5;
    recovery[104].failed = 9;
    recovery[104].sacrificed = 5;
    recovery[104].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qa6;
    recovery[104].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qa6;
    recovery[105].failed = 9;
    recovery[105].sacrificed = 6;
    recovery[105].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qb1;
    recovery[105].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qb1;
    recovery[106].failed = 9;
    recovery[106].sacrificed = 7;
    recovery[106].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qb2;
    recovery[106].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qb2;
    recovery[107].failed = 9;
    recovery[107].sacrificed = 8;
    recovery[107].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qb3;
    recovery[107].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qb3;
    recovery[108].failed = 9;
    recovery[108].sacrificed = 10;
    recovery[108].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qb5;
    recovery[108].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qb5;
    recovery[109].failed = 9;
    recovery[109].sacrificed = 11;
    recovery[109].reduced_dynamics = &table_reduced_dynamics_failed_qb4_sacrificed_qb6;
    recovery[109].failure_recovery_torque = &table_failure_recovery_torque_failed_qb4_sacrificed_qb6;
    recovery[110].failed = 10;
    recovery[110].sacrificed = 0;
    recovery[110].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa1;
    recovery[110].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa1;
    recovery[111].failed = 10;
    recovery[111].sacrificed = 1;
    recovery[111].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa2;
    recovery[111].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa2;
    recovery[112].failed = 10;
    recovery[112].sacrificed = 2;
    recovery[112].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa3;
    recovery[112].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa3;
    recovery[113].failed = 10;
    recovery[113].sacrificed = 3;
    recovery[113].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa4;
    recovery[113].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa4;
    recovery[114].failed = 10;
    recovery[114].sacrificed = 4;
    recovery[114].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa5;
    recovery[114].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa5;
    recovery[115].failed = 10;
    recovery[115].sacrificed = 5;
    recovery[115].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qa6;
    recovery[115].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qa6;
    recovery[116].failed = 10;
    recovery[116].sacrificed = 6;
    recovery[116].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qb1;
    recovery[116].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qb1;
    recovery[117].failed = 10;
    recovery[117].sacrificed = 7;
    recovery[117].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qb2;
    recovery[117].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qb2;
    recovery[118].failed = 10;
    recovery[118].sacrificed = 8;
    recovery[118].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qb3;
    recovery[118].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qb3;
    recovery[119].failed = 10;
    recovery[119].sacrificed = 9;
    recovery[119].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qb4;
    recovery[119].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qb4;
    recovery[120].failed = 10;
    recovery[120].sacrificed = 11;
    recovery[120].reduced_dynamics = &table_reduced_dynamics_failed_qb5_sacrificed_qb6;
    recovery[120].failure_recovery_torque = &table_failure_recovery_torque_failed_qb5_sacrificed_qb6;
    recovery[121].failed = 11;
    recovery[121].sacrificed = 0;
    recovery[121].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa1;
    recovery[121].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa1;
    recovery[122].failed = 11;
    recovery[122].sacrificed = 1;
    recovery[122].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa2;
    recovery[122].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa2;
    recovery[123].failed = 11;
    recovery[123].sacrificed = 2;
    recovery[123].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa3;
    recovery[123].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa3;
    recovery[124].failed = 11;
    recovery[124].sacrificed = 3;
    recovery[124].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa4;
    recovery[124].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa4;
    recovery[125].failed = 11;
    recovery[125].sacrificed = 4;
    recovery[125].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa5;
    recovery[125].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa5;
    recovery[126].failed = 11;
    recovery[126].sacrificed = 5;
    recovery[126].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qa6;
    recovery[126].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qa6;
    recovery[127].failed = 11;
    recovery[127].sacrificed = 6;
    recovery[127].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qb1;
    recovery[127].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qb1;
    recovery[128].failed = 11;
    recovery[128].sacrificed = 7;
    recovery[128].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qb2;
    recovery[128].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qb2;
    recovery[129].failed = 11;
    recovery[129].sacrificed = 8;
    recovery[129].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qb3;
    recovery[129].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qb3;
    recovery[130].failed = 11;
    recovery[130].sacrificed = 9;
    recovery[130].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qb4;
    recovery[130].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qb4;
    recovery[131].failed = 11;
    recovery[131].sacrificed = 10;
    recovery[131].reduced_dynamics = &table_reduced_dynamics_failed_qb6_sacrificed_qb5;
    recovery[131].failure_recovery_torque = &table_failure_recovery_torque_failed_qb6_sacrificed_qb5;
    t.recovery_count = 132;
    t.recovery = recovery;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::dual_arm_spatial_free_floating
