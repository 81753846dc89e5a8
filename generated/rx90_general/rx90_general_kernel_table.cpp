// rx90_general: the runtime's KernelTable, every kernel of runtime/model/kernel_catalogue.def this
// robot has, with the design parameters passed as an array. Generated from
// robots/rx90_general.yaml; do not edit.
#include "rx90_general.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::rx90_general {

const runtime::KernelTable& kernel_table();

namespace {

// Design parameters in the order of Parameters' fields; the runtime passes their values as an array
// (nullptr: the description's defaults).
constexpr int parameter_count = 87;
const char* const parameter_names[parameter_count] = {"G3", "XX1", "XY1", "XZ1", "YY1", "YZ1", "ZZ1", "MX1", "MY1", "MZ1", "M1", "IA1", "FV1", "FS1", "XX2", "XY2", "XZ2", "YY2", "YZ2", "ZZ2", "MX2", "MY2", "MZ2", "M2", "IA2", "FV2", "FS2", "D3", "XX3", "XY3", "XZ3", "YY3", "YZ3", "ZZ3", "MX3", "MY3", "MZ3", "M3", "IA3", "FV3", "FS3", "RL4", "XX4", "XY4", "XZ4", "YY4", "YZ4", "ZZ4", "MX4", "MY4", "MZ4", "M4", "IA4", "FV4", "FS4", "XX5", "XY5", "XZ5", "YY5", "YZ5", "ZZ5", "MX5", "MY5", "MZ5", "M5", "IA5", "FV5", "FS5", "XX6", "XY6", "XZ6", "YY6", "YZ6", "ZZ6", "MX6", "MY6", "MZ6", "M6", "IA6", "FV6", "FS6", "FX6", "FY6", "FZ6", "CX6", "CY6", "CZ6"};
const double parameter_defaults[parameter_count] = {Parameters{}.G3, Parameters{}.XX1, Parameters{}.XY1, Parameters{}.XZ1, Parameters{}.YY1, Parameters{}.YZ1, Parameters{}.ZZ1, Parameters{}.MX1, Parameters{}.MY1, Parameters{}.MZ1, Parameters{}.M1, Parameters{}.IA1, Parameters{}.FV1, Parameters{}.FS1, Parameters{}.XX2, Parameters{}.XY2, Parameters{}.XZ2, Parameters{}.YY2, Parameters{}.YZ2, Parameters{}.ZZ2, Parameters{}.MX2, Parameters{}.MY2, Parameters{}.MZ2, Parameters{}.M2, Parameters{}.IA2, Parameters{}.FV2, Parameters{}.FS2, Parameters{}.D3, Parameters{}.XX3, Parameters{}.XY3, Parameters{}.XZ3, Parameters{}.YY3, Parameters{}.YZ3, Parameters{}.ZZ3, Parameters{}.MX3, Parameters{}.MY3, Parameters{}.MZ3, Parameters{}.M3, Parameters{}.IA3, Parameters{}.FV3, Parameters{}.FS3, Parameters{}.RL4, Parameters{}.XX4, Parameters{}.XY4, Parameters{}.XZ4, Parameters{}.YY4, Parameters{}.YZ4, Parameters{}.ZZ4, Parameters{}.MX4, Parameters{}.MY4, Parameters{}.MZ4, Parameters{}.M4, Parameters{}.IA4, Parameters{}.FV4, Parameters{}.FS4, Parameters{}.XX5, Parameters{}.XY5, Parameters{}.XZ5, Parameters{}.YY5, Parameters{}.YZ5, Parameters{}.ZZ5, Parameters{}.MX5, Parameters{}.MY5, Parameters{}.MZ5, Parameters{}.M5, Parameters{}.IA5, Parameters{}.FV5, Parameters{}.FS5, Parameters{}.XX6, Parameters{}.XY6, Parameters{}.XZ6, Parameters{}.YY6, Parameters{}.YZ6, Parameters{}.ZZ6, Parameters{}.MX6, Parameters{}.MY6, Parameters{}.MZ6, Parameters{}.M6, Parameters{}.IA6, Parameters{}.FV6, Parameters{}.FS6, Parameters{}.FX6, Parameters{}.FY6, Parameters{}.FZ6, Parameters{}.CX6, Parameters{}.CY6, Parameters{}.CZ6};

Parameters parameters_from(const double* p) {
  Parameters v;
  if (p) {
    v.G3 = p[0];
    v.XX1 = p[1];
    v.XY1 = p[2];
    v.XZ1 = p[3];
    v.YY1 = p[4];
    v.YZ1 = p[5];
    v.ZZ1 = p[6];
    v.MX1 = p[7];
    v.MY1 = p[8];
    v.MZ1 = p[9];
    v.M1 = p[10];
    v.IA1 = p[11];
    v.FV1 = p[12];
    v.FS1 = p[13];
    v.XX2 = p[14];
    v.XY2 = p[15];
    v.XZ2 = p[16];
    v.YY2 = p[17];
    v.YZ2 = p[18];
    v.ZZ2 = p[19];
    v.MX2 = p[20];
    v.MY2 = p[21];
    v.MZ2 = p[22];
    v.M2 = p[23];
    v.IA2 = p[24];
    v.FV2 = p[25];
    v.FS2 = p[26];
    v.D3 = p[27];
    v.XX3 = p[28];
    v.XY3 = p[29];
    v.XZ3 = p[30];
    v.YY3 = p[31];
    v.YZ3 = p[32];
    v.ZZ3 = p[33];
    v.MX3 = p[34];
    v.MY3 = p[35];
    v.MZ3 = p[36];
    v.M3 = p[37];
    v.IA3 = p[38];
    v.FV3 = p[39];
    v.FS3 = p[40];
    v.RL4 = p[41];
    v.XX4 = p[42];
    v.XY4 = p[43];
    v.XZ4 = p[44];
    v.YY4 = p[45];
    v.YZ4 = p[46];
    v.ZZ4 = p[47];
    v.MX4 = p[48];
    v.MY4 = p[49];
    v.MZ4 = p[50];
    v.M4 = p[51];
    v.IA4 = p[52];
    v.FV4 = p[53];
    v.FS4 = p[54];
    v.XX5 = p[55];
    v.XY5 = p[56];
    v.XZ5 = p[57];
    v.YY5 = p[58];
    v.YZ5 = p[59];
    v.ZZ5 = p[60];
    v.MX5 = p[61];
    v.MY5 = p[62];
    v.MZ5 = p[63];
    v.M5 = p[64];
    v.IA5 = p[65];
    v.FV5 = p[66];
    v.FS5 = p[67];
    v.XX6 = p[68];
    v.XY6 = p[69];
    v.XZ6 = p[70];
    v.YY6 = p[71];
    v.YZ6 = p[72];
    v.ZZ6 = p[73];
    v.MX6 = p[74];
    v.MY6 = p[75];
    v.MZ6 = p[76];
    v.M6 = p[77];
    v.IA6 = p[78];
    v.FV6 = p[79];
    v.FS6 = p[80];
    v.FX6 = p[81];
    v.FY6 = p[82];
    v.FZ6 = p[83];
    v.CX6 = p[84];
    v.CY6 = p[85];
    v.CZ6 = p[86];
  }
  return v;
}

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
    t.parameter_count = parameter_count;
    t.parameter_names = parameter_names;
    t.parameter_defaults = parameter_defaults;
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
    static runtime::RecoveryKernels recovery[30];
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
    recovery[5].failed = 1;
    recovery[5].sacrificed = 0;
    recovery[5].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q1;
    recovery[5].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q1;
    recovery[6].failed = 1;
    recovery[6].sacrificed = 2;
    recovery[6].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q3;
    recovery[6].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q3;
    recovery[7].failed = 1;
    recovery[7].sacrificed = 3;
    recovery[7].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q4;
    recovery[7].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q4;
    recovery[8].failed = 1;
    recovery[8].sacrificed = 4;
    recovery[8].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q5;
    recovery[8].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q5;
    recovery[9].failed = 1;
    recovery[9].sacrificed = 5;
    recovery[9].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q6;
    recovery[9].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q6;
    recovery[10].failed = 2;
    recovery[10].sacrificed = 0;
    recovery[10].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q1;
    recovery[10].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q1;
    recovery[11].failed = 2;
    recovery[11].sacrificed = 1;
    recovery[11].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q2;
    recovery[11].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q2;
    recovery[12].failed = 2;
    recovery[12].sacrificed = 3;
    recovery[12].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q4;
    recovery[12].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q4;
    recovery[13].failed = 2;
    recovery[13].sacrificed = 4;
    recovery[13].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q5;
    recovery[13].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q5;
    recovery[14].failed = 2;
    recovery[14].sacrificed = 5;
    recovery[14].reduced_dynamics = &table_reduced_dynamics_failed_q3_sacrificed_q6;
    recovery[14].failure_recovery_torque = &table_failure_recovery_torque_failed_q3_sacrificed_q6;
    recovery[15].failed = 3;
    recovery[15].sacrificed = 0;
    recovery[15].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q1;
    recovery[15].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q1;
    recovery[16].failed = 3;
    recovery[16].sacrificed = 1;
    recovery[16].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q2;
    recovery[16].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q2;
    recovery[17].failed = 3;
    recovery[17].sacrificed = 2;
    recovery[17].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q3;
    recovery[17].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q3;
    recovery[18].failed = 3;
    recovery[18].sacrificed = 4;
    recovery[18].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q5;
    recovery[18].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q5;
    recovery[19].failed = 3;
    recovery[19].sacrificed = 5;
    recovery[19].reduced_dynamics = &table_reduced_dynamics_failed_q4_sacrificed_q6;
    recovery[19].failure_recovery_torque = &table_failure_recovery_torque_failed_q4_sacrificed_q6;
    recovery[20].failed = 4;
    recovery[20].sacrificed = 0;
    recovery[20].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q1;
    recovery[20].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q1;
    recovery[21].failed = 4;
    recovery[21].sacrificed = 1;
    recovery[21].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q2;
    recovery[21].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q2;
    recovery[22].failed = 4;
    recovery[22].sacrificed = 2;
    recovery[22].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q3;
    recovery[22].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q3;
    recovery[23].failed = 4;
    recovery[23].sacrificed = 3;
    recovery[23].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q4;
    recovery[23].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q4;
    recovery[24].failed = 4;
    recovery[24].sacrificed = 5;
    recovery[24].reduced_dynamics = &table_reduced_dynamics_failed_q5_sacrificed_q6;
    recovery[24].failure_recovery_torque = &table_failure_recovery_torque_failed_q5_sacrificed_q6;
    recovery[25].failed = 5;
    recovery[25].sacrificed = 0;
    recovery[25].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q1;
    recovery[25].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q1;
    recovery[26].failed = 5;
    recovery[26].sacrificed = 1;
    recovery[26].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q2;
    recovery[26].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q2;
    recovery[27].failed = 5;
    recovery[27].sacrificed = 2;
    recovery[27].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q3;
    recovery[27].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q3;
    recovery[28].failed = 5;
    recovery[28].sacrificed = 3;
    recovery[28].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q4;
    recovery[28].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q4;
    recovery[29].failed = 5;
    recovery[29].sacrificed = 4;
    recovery[29].reduced_dynamics = &table_reduced_dynamics_failed_q6_sacrificed_q5;
    recovery[29].failure_recovery_torque = &table_failure_recovery_torque_failed_q6_sacrificed_q5;
    t.recovery_count = 30;
    t.recovery = recovery;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::rx90_general
