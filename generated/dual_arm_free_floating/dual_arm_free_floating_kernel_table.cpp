// dual_arm_free_floating: the runtime's KernelTable, every kernel of
// runtime/model/kernel_catalogue.def this robot has, with the design parameters passed as an array.
// Generated from robots/dual_arm_free_floating.yaml; do not edit.
#include "dual_arm_free_floating.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::dual_arm_free_floating {

const runtime::KernelTable& kernel_table();

namespace {

// Design parameters in the order of Parameters' fields; the runtime passes their values as an array
// (nullptr: the description's defaults).
constexpr int parameter_count = 4;
const char* const parameter_names[parameter_count] = {"m0", "I0", "rA", "rB"};
const double parameter_defaults[parameter_count] = {Parameters{}.m0, Parameters{}.I0, Parameters{}.rA, Parameters{}.rB};

Parameters parameters_from(const double* p) {
  Parameters v;
  if (p) {
    v.m0 = p[0];
    v.I0 = p[1];
    v.rA = p[2];
    v.rB = p[3];
  }
  return v;
}

// Kinematic tree: the link each joint is mounted on (-1: the base).
constexpr int link_parents[link_count] = {-1, 0, 1, -1, 3, 4};

// Named end effectors (the rows of end_effectors) and the link each is on.
constexpr int end_effector_count = 2;
const char* const end_effector_names[end_effector_count] = {"arm_a", "arm_b"};
constexpr int end_effector_links[end_effector_count] = {2, 5};

void table_mass_matrix(const double* q, double* H, const double* p) { mass_matrix(q, H, parameters_from(p)); }
void table_bias(const double* q, const double* qd, double* b, const double* p) { bias(q, qd, b, parameters_from(p)); }
void table_coriolis_matrix(const double* q, const double* qd, double* C, const double* p) { coriolis_matrix(q, qd, C, parameters_from(p)); }
void table_inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau, const double* p) { inverse_dynamics(q, qd, qdd, tau, parameters_from(p)); }
void table_dynamics(const double* q, const double* qd, double* H, double* h, const double* p) { dynamics(q, qd, H, h, parameters_from(p)); }
void table_nonlinear_effects(const double* q, const double* qd, double* h, const double* p) { nonlinear_effects(q, qd, h, parameters_from(p)); }
runtime::KernelStatus table_forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd, const double* p) { return forward_dynamics(q, qd, tau, qdd, parameters_from(p)) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
void table_inverse_dynamics_derivatives(const double* q, const double* qd, const double* qdd, double* dtau_dq, double* dtau_dqd, const double* p) { inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd, parameters_from(p)); }
runtime::KernelStatus table_forward_dynamics_derivatives(const double* q, const double* qd, const double* tau, double* dqdd_dq, double* dqdd_dqd, double* dqdd_dtau, const double* p) { return forward_dynamics_derivatives(q, qd, tau, dqdd_dq, dqdd_dqd, dqdd_dtau, parameters_from(p)) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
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
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa1_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa1_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa1_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa1_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa2_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa2_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa2_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa2_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qa3_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qa3_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qa3_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qa3_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb1_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb1_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb1_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb1_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb2_sacrificed_qb3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb2_sacrificed_qb3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb2_sacrificed_qb3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb2_sacrificed_qb3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qa3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qa3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qa3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qa3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_qb3_sacrificed_qb2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_qb3_sacrificed_qb2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_qb3_sacrificed_qb2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_qb3_sacrificed_qb2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }

}  // namespace

const runtime::KernelTable& kernel_table() {
  static const runtime::KernelTable table = [] {
    runtime::KernelTable t;
    t.name = robot_name;
    t.dof = dof;
    t.coordinate_names = coordinate_names;
    t.planar = true;
    t.base = runtime::BaseKind::free_floating;
    t.link_count = link_count;
    t.link_parents = link_parents;
    t.end_effector_count = end_effector_count;
    t.end_effector_names = end_effector_names;
    t.end_effector_links = end_effector_links;
    t.base_twist_dim = base_twist_dim;
    t.parameter_count = parameter_count;
    t.parameter_names = parameter_names;
    t.parameter_defaults = parameter_defaults;
    t.mass_matrix = &table_mass_matrix;
    t.bias = &table_bias;
    t.coriolis_matrix = &table_coriolis_matrix;
    t.inverse_dynamics = &table_inverse_dynamics;
    t.dynamics = &table_dynamics;
    t.nonlinear_effects = &table_nonlinear_effects;
    t.forward_dynamics = &table_forward_dynamics;
    t.inverse_dynamics_derivatives = &table_inverse_dynamics_derivatives;
    t.forward_dynamics_derivatives = &table_forward_dynamics_derivatives;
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
    static runtime::RecoveryKernels recovery[30];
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
    recovery[2].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb1;
    recovery[2].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb1;
    recovery[3].failed = 0;
    recovery[3].sacrificed = 4;
    recovery[3].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb2;
    recovery[3].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb2;
    recovery[4].failed = 0;
    recovery[4].sacrificed = 5;
    recovery[4].reduced_dynamics = &table_reduced_dynamics_failed_qa1_sacrificed_qb3;
    recovery[4].failure_recovery_torque = &table_failure_recovery_torque_failed_qa1_sacrificed_qb3;
    recovery[5].failed = 1;
    recovery[5].sacrificed = 0;
    recovery[5].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa1;
    recovery[5].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa1;
    recovery[6].failed = 1;
    recovery[6].sacrificed = 2;
    recovery[6].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qa3;
    recovery[6].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qa3;
    recovery[7].failed = 1;
    recovery[7].sacrificed = 3;
    recovery[7].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb1;
    recovery[7].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb1;
    recovery[8].failed = 1;
    recovery[8].sacrificed = 4;
    recovery[8].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb2;
    recovery[8].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb2;
    recovery[9].failed = 1;
    recovery[9].sacrificed = 5;
    recovery[9].reduced_dynamics = &table_reduced_dynamics_failed_qa2_sacrificed_qb3;
    recovery[9].failure_recovery_torque = &table_failure_recovery_torque_failed_qa2_sacrificed_qb3;
    recovery[10].failed = 2;
    recovery[10].sacrificed = 0;
    recovery[10].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa1;
    recovery[10].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa1;
    recovery[11].failed = 2;
    recovery[11].sacrificed = 1;
    recovery[11].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qa2;
    recovery[11].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qa2;
    recovery[12].failed = 2;
    recovery[12].sacrificed = 3;
    recovery[12].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb1;
    recovery[12].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb1;
    recovery[13].failed = 2;
    recovery[13].sacrificed = 4;
    recovery[13].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb2;
    recovery[13].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb2;
    recovery[14].failed = 2;
    recovery[14].sacrificed = 5;
    recovery[14].reduced_dynamics = &table_reduced_dynamics_failed_qa3_sacrificed_qb3;
    recovery[14].failure_recovery_torque = &table_failure_recovery_torque_failed_qa3_sacrificed_qb3;
    recovery[15].failed = 3;
    recovery[15].sacrificed = 0;
    recovery[15].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa1;
    recovery[15].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa1;
    recovery[16].failed = 3;
    recovery[16].sacrificed = 1;
    recovery[16].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa2;
    recovery[16].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa2;
    recovery[17].failed = 3;
    recovery[17].sacrificed = 2;
    recovery[17].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qa3;
    recovery[17].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qa3;
    recovery[18].failed = 3;
    recovery[18].sacrificed = 4;
    recovery[18].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb2;
    recovery[18].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb2;
    recovery[19].failed = 3;
    recovery[19].sacrificed = 5;
    recovery[19].reduced_dynamics = &table_reduced_dynamics_failed_qb1_sacrificed_qb3;
    recovery[19].failure_recovery_torque = &table_failure_recovery_torque_failed_qb1_sacrificed_qb3;
    recovery[20].failed = 4;
    recovery[20].sacrificed = 0;
    recovery[20].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa1;
    recovery[20].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa1;
    recovery[21].failed = 4;
    recovery[21].sacrificed = 1;
    recovery[21].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa2;
    recovery[21].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa2;
    recovery[22].failed = 4;
    recovery[22].sacrificed = 2;
    recovery[22].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qa3;
    recovery[22].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qa3;
    recovery[23].failed = 4;
    recovery[23].sacrificed = 3;
    recovery[23].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb1;
    recovery[23].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb1;
    recovery[24].failed = 4;
    recovery[24].sacrificed = 5;
    recovery[24].reduced_dynamics = &table_reduced_dynamics_failed_qb2_sacrificed_qb3;
    recovery[24].failure_recovery_torque = &table_failure_recovery_torque_failed_qb2_sacrificed_qb3;
    recovery[25].failed = 5;
    recovery[25].sacrificed = 0;
    recovery[25].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa1;
    recovery[25].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa1;
    recovery[26].failed = 5;
    recovery[26].sacrificed = 1;
    recovery[26].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa2;
    recovery[26].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa2;
    recovery[27].failed = 5;
    recovery[27].sacrificed = 2;
    recovery[27].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qa3;
    recovery[27].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qa3;
    recovery[28].failed = 5;
    recovery[28].sacrificed = 3;
    recovery[28].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb1;
    recovery[28].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb1;
    recovery[29].failed = 5;
    recovery[29].sacrificed = 4;
    recovery[29].reduced_dynamics = &table_reduced_dynamics_failed_qb3_sacrificed_qb2;
    recovery[29].failure_recovery_torque = &table_failure_recovery_torque_failed_qb3_sacrificed_qb2;
    t.recovery_count = 30;
    t.recovery = recovery;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::dual_arm_free_floating
