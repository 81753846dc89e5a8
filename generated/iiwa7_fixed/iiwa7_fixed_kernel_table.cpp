// iiwa7_fixed: the runtime's KernelTable, every kernel of runtime/model/kernel_catalogue.def this
// robot has, with the design parameters passed as an array. Generated from robots/iiwa7_fixed.yaml;
// do not edit.
#include "iiwa7_fixed.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::iiwa7_fixed {

const runtime::KernelTable& kernel_table();

namespace {

// No design parameters.
Parameters parameters_from(const double* /*p*/) { return Parameters{}; }

void table_mass_matrix(const double* q, double* H, const double* p) { mass_matrix(q, H, parameters_from(p)); }
void table_bias(const double* q, const double* qd, double* b, const double* p) { bias(q, qd, b, parameters_from(p)); }
void table_coriolis_matrix(const double* q, const double* qd, double* C, const double* p) { coriolis_matrix(q, qd, C, parameters_from(p)); }
void table_gravity(const double* q, double* g, const double* p) { gravity(q, g, parameters_from(p)); }
void table_gravity_derivative(const double* q, double* dg_dq, const double* p) { gravity_derivative(q, dg_dq, parameters_from(p)); }
double table_potential_energy(const double* q, const double* p) { return potential_energy(q, parameters_from(p)); }
void table_inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau, const double* p) { inverse_dynamics(q, qd, qdd, tau, parameters_from(p)); }
void table_dynamics(const double* q, const double* qd, double* H, double* h, const double* p) { dynamics(q, qd, H, h, parameters_from(p)); }
void table_nonlinear_effects(const double* q, const double* qd, double* h, const double* p) { nonlinear_effects(q, qd, h, parameters_from(p)); }
runtime::KernelStatus table_forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd, const double* p) { return forward_dynamics(q, qd, tau, qdd, parameters_from(p)) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
void table_inverse_dynamics_derivatives(const double* q, const double* qd, const double* qdd, double* dtau_dq, double* dtau_dqd, const double* p) { inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd, parameters_from(p)); }
runtime::KernelStatus table_forward_dynamics_derivatives(const double* q, const double* qd, const double* tau, double* dqdd_dq, double* dqdd_dqd, double* dqdd_dtau, const double* p) { return forward_dynamics_derivatives(q, qd, tau, dqdd_dq, dqdd_dqd, dqdd_dtau, parameters_from(p)) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
double table_kinetic_energy(const double* q, const double* qd, const double* p) { return kinetic_energy(q, qd, parameters_from(p)); }
void table_end_effector(const double* q, double* x, const double* p) { end_effector(q, x, parameters_from(p)); }
void table_end_effector_jacobian(const double* q, double* J, const double* p) { end_effector_jacobian(q, J, parameters_from(p)); }
void table_link_origins(const double* q, double* origins, const double* p) { link_origins(q, origins, parameters_from(p)); }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q3_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q3_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q3_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q3_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q4_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q4_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q4_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q4_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q5_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q5_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q5_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q5_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q6_sacrificed_q7(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q6_sacrificed_q7(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q6_sacrificed_q7(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q6_sacrificed_q7(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q3(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q3(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q3(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q3(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q4(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q4(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q4(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q4(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q5(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q5(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q5(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q5(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q7_sacrificed_q6(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q7_sacrificed_q6(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q7_sacrificed_q6(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q7_sacrificed_q6(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }

}  // namespace

const runtime::KernelTable& kernel_table() {
  static const runtime::KernelTable table = [] {
    runtime::KernelTable t;
    t.name = robot_name;
    t.dof = dof;
    t.coordinate_names = coordinate_names;
    t.planar = false;
    t.base = runtime::BaseKind::fixed;
    t.link_count = link_count;
    t.mass_matrix = &table_mass_matrix;
    t.bias = &table_bias;
    t.coriolis_matrix = &table_coriolis_matrix;
    t.gravity = &table_gravity;
    t.gravity_derivative = &table_gravity_derivative;
    t.potential_energy = &table_potential_energy;
    t.inverse_dynamics = &table_inverse_dynamics;
    t.dynamics = &table_dynamics;
    t.nonlinear_effects = &table_nonlinear_effects;
    t.forward_dynamics = &table_forward_dynamics;
    t.inverse_dynamics_derivatives = &table_inverse_dynamics_derivatives;
    t.forward_dynamics_derivatives = &table_forward_dynamics_derivatives;
    t.kinetic_energy = &table_kinetic_energy;
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.link_origins = &table_link_origins;
    static runtime::RecoveryKernels recovery[42];
    recovery[0].failed = 0;
    recovery[0].sacrificed = 1;
    recovery[0].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q2;
    recovery[0].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q2;
    recovery[1].failed = 0;
    recovery[1].sacrificed = 2;
    recovery[1].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q3;
    recovery[1].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q3;
    recovery[2].failed = 0;
    recovery[2].sacrificed = 3;
    recovery[2].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q4;
    recovery[2].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q4;
    recovery[3].failed = 0;
    recovery[3].sacrificed = 4;
    recovery[3].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q5;
    recovery[3].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q5;
    recovery[4].failed = 0;
    recovery[4].sacrificed = 5;
    recovery[4].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q6;
    recovery[4].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q6;
    recovery[5].failed = 0;
    recovery[5].sacrificed = 6;
    recovery[5].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q7;
    recovery[5].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q7;
    recovery[6].failed = 1;
    recovery[6].sacrificed = 0;
    recovery[6].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q1;
    recovery[6].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q1;
    recovery[7].failed = 1;
    recovery[7].sacrificed = 2;
    recovery[7].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q3;
    recovery[7].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q3;
    recovery[8].failed = 1;
    recovery[8].sacrificed = 3;
    recovery[8].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q4;
    recovery[8].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q4;
    recovery[9].failed = 1;
    recovery[9].sacrificed = 4;
    recovery[9].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q5;
    recovery[9].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q5;
    recovery[10].failed = 1;
    recovery[10].sacrificed = 5;
    recovery[10].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q6;
    recovery[10].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q6;
    recovery[11].failed = 1;
    recovery[11].sacrificed = 6;
    recovery[11].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q7;
    recovery[11].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q7;
    recovery[12].failed = 2;
    recovery[12].sacrificed = 0;
    recovery[12].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q1;
    recovery[12].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q1;
    recovery[13].failed = 2;
    recovery[13].sacrificed = 1;
    recovery[13].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q2;
    recovery[13].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q2;
    recovery[14].failed = 2;
    recovery[14].sacrificed = 3;
    recovery[14].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q4;
    recovery[14].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q4;
    recovery[15].failed = 2;
    recovery[15].sacrificed = 4;
    recovery[15].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q5;
    recovery[15].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q5;
    recovery[16].failed = 2;
    recovery[16].sacrificed = 5;
    recovery[16].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q6;
    recovery[16].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q6;
    recovery[17].failed = 2;
    recovery[17].sacrificed = 6;
    recovery[17].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q7;
    recovery[17].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q7;
    recovery[18].failed = 3;
    recovery[18].sacrificed = 0;
    recovery[18].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q1;
    recovery[18].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q1;
    recovery[19].failed = 3;
    recovery[19].sacrificed = 1;
    recovery[19].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q2;
    recovery[19].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q2;
    recovery[20].failed = 3;
    recovery[20].sacrificed = 2;
    recovery[20].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q3;
    recovery[20].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q3;
    recovery[21].failed = 3;
    recovery[21].sacrificed = 4;
    recovery[21].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q5;
    recovery[21].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q5;
    recovery[22].failed = 3;
    recovery[22].sacrificed = 5;
    recovery[22].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q6;
    recovery[22].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q6;
    recovery[23].failed = 3;
    recovery[23].sacrificed = 6;
    recovery[23].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q7;
    recovery[23].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q7;
    recovery[24].failed = 4;
    recovery[24].sacrificed = 0;
    recovery[24].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q1;
    recovery[24].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q1;
    recovery[25].failed = 4;
    recovery[25].sacrificed = 1;
    recovery[25].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q2;
    recovery[25].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q2;
    recovery[26].failed = 4;
    recovery[26].sacrificed = 2;
    recovery[26].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q3;
    recovery[26].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q3;
    recovery[27].failed = 4;
    recovery[27].sacrificed = 3;
    recovery[27].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q4;
    recovery[27].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q4;
    recovery[28].failed = 4;
    recovery[28].sacrificed = 5;
    recovery[28].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q6;
    recovery[28].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q6;
    recovery[29].failed = 4;
    recovery[29].sacrificed = 6;
    recovery[29].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q7;
    recovery[29].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q7;
    recovery[30].failed = 5;
    recovery[30].sacrificed = 0;
    recovery[30].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q1;
    recovery[30].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q1;
    recovery[31].failed = 5;
    recovery[31].sacrificed = 1;
    recovery[31].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q2;
    recovery[31].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q2;
    recovery[32].failed = 5;
    recovery[32].sacrificed = 2;
    recovery[32].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q3;
    recovery[32].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q3;
    recovery[33].failed = 5;
    recovery[33].sacrificed = 3;
    recovery[33].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q4;
    recovery[33].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q4;
    recovery[34].failed = 5;
    recovery[34].sacrificed = 4;
    recovery[34].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q5;
    recovery[34].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q5;
    recovery[35].failed = 5;
    recovery[35].sacrificed = 6;
    recovery[35].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q7;
    recovery[35].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q7;
    recovery[36].failed = 6;
    recovery[36].sacrificed = 0;
    recovery[36].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q1;
    recovery[36].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q1;
    recovery[37].failed = 6;
    recovery[37].sacrificed = 1;
    recovery[37].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q2;
    recovery[37].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q2;
    recovery[38].failed = 6;
    recovery[38].sacrificed = 2;
    recovery[38].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q3;
    recovery[38].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q3;
    recovery[39].failed = 6;
    recovery[39].sacrificed = 3;
    recovery[39].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q4;
    recovery[39].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q4;
    recovery[40].failed = 6;
    recovery[40].sacrificed = 4;
    recovery[40].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q5;
    recovery[40].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q5;
    recovery[41].failed = 6;
    recovery[41].sacrificed = 5;
    recovery[41].reduced_dynamics = &table_reduced_dynamics_failed_q7_sacrificed_q6;
    recovery[41].failure_recovery_torque = &table_failure_recovery_torque_failed_q7_sacrificed_q6;
    t.recovery_count = 42;
    t.recovery = recovery;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::iiwa7_fixed
