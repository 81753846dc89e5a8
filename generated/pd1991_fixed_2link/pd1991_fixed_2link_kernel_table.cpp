// pd1991_fixed_2link: the runtime's KernelTable, every kernel of runtime/model/kernel_catalogue.def
// this robot has, with the design parameters passed as an array. Generated from
// robots/pd1991_fixed_2link.yaml; do not edit.
#include "pd1991_fixed_2link.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::pd1991_fixed_2link {

const runtime::KernelTable& kernel_table();

namespace {

// Design parameters in the order of Parameters' fields; the runtime passes their values as an array
// (nullptr: the description's defaults).
constexpr int parameter_count = 8;
const char* const parameter_names[parameter_count] = {"l1", "r1", "m1", "I1", "l2", "r2", "m2", "I2"};
const double parameter_defaults[parameter_count] = {Parameters{}.l1, Parameters{}.r1, Parameters{}.m1, Parameters{}.I1, Parameters{}.l2, Parameters{}.r2, Parameters{}.m2, Parameters{}.I2};

Parameters parameters_from(const double* p) {
  Parameters v;
  if (p) {
    v.l1 = p[0];
    v.r1 = p[1];
    v.m1 = p[2];
    v.I1 = p[3];
    v.l2 = p[4];
    v.r2 = p[5];
    v.m2 = p[6];
    v.I2 = p[7];
  }
  return v;
}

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
void table_end_effector(const double* q, double* x, const double* p) { end_effector(q, x, parameters_from(p)); }
void table_end_effector_jacobian(const double* q, double* J, const double* p) { end_effector_jacobian(q, J, parameters_from(p)); }
void table_link_origins(const double* q, double* origins, const double* p) { link_origins(q, origins, parameters_from(p)); }
runtime::KernelStatus table_reduced_dynamics_failed_q1_sacrificed_q2(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q1_sacrificed_q2(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q1_sacrificed_q2(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q1_sacrificed_q2(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_reduced_dynamics_failed_q2_sacrificed_q1(const double* q, const double* qd, double* H_reduced, double* C_reduced, const double* p, double singular_threshold) { return reduced_dynamics_failed_q2_sacrificed_q1(q, qd, H_reduced, C_reduced, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
runtime::KernelStatus table_failure_recovery_torque_failed_q2_sacrificed_q1(const double* q, const double* qd, const double* z_des, const double* kp, const double* kd, double* tau, const double* p, double singular_threshold) { return failure_recovery_torque_failed_q2_sacrificed_q1(q, qd, z_des, kp, kd, tau, parameters_from(p), singular_threshold) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }

}  // namespace

const runtime::KernelTable& kernel_table() {
  static const runtime::KernelTable table = [] {
    runtime::KernelTable t;
    t.name = robot_name;
    t.dof = dof;
    t.coordinate_names = coordinate_names;
    t.planar = true;
    t.base = runtime::BaseKind::fixed;
    t.link_count = link_count;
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
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.link_origins = &table_link_origins;
    static runtime::RecoveryKernels recovery[2];
    recovery[0].failed = 0;
    recovery[0].sacrificed = 1;
    recovery[0].reduced_dynamics = &table_reduced_dynamics_failed_q1_sacrificed_q2;
    recovery[0].failure_recovery_torque = &table_failure_recovery_torque_failed_q1_sacrificed_q2;
    recovery[1].failed = 1;
    recovery[1].sacrificed = 0;
    recovery[1].reduced_dynamics = &table_reduced_dynamics_failed_q2_sacrificed_q1;
    recovery[1].failure_recovery_torque = &table_failure_recovery_torque_failed_q2_sacrificed_q1;
    t.recovery_count = 2;
    t.recovery = recovery;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::pd1991_fixed_2link
