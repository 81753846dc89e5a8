// np2015_flexible_planar: the runtime's KernelTable, every kernel of
// runtime/model/kernel_catalogue.def this robot has, with the design parameters passed as an array.
// Generated from robots/np2015_flexible_planar.yaml; do not edit.
#include "np2015_flexible_planar.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::np2015_flexible_planar {

const runtime::KernelTable& kernel_table();

namespace {

// Design parameters in the order of Parameters' fields; the runtime passes their values as an array
// (nullptr: the description's defaults).
constexpr int parameter_count = 21;
const char* const parameter_names[parameter_count] = {"m0", "I0", "r0", "l1", "r1", "m1", "I1", "n1", "k1", "b1", "mm1", "Im1", "l2", "r2", "m2", "I2", "n2", "k2", "b2", "mm2", "Im2"};
const double parameter_defaults[parameter_count] = {Parameters{}.m0, Parameters{}.I0, Parameters{}.r0, Parameters{}.l1, Parameters{}.r1, Parameters{}.m1, Parameters{}.I1, Parameters{}.n1, Parameters{}.k1, Parameters{}.b1, Parameters{}.mm1, Parameters{}.Im1, Parameters{}.l2, Parameters{}.r2, Parameters{}.m2, Parameters{}.I2, Parameters{}.n2, Parameters{}.k2, Parameters{}.b2, Parameters{}.mm2, Parameters{}.Im2};

Parameters parameters_from(const double* p) {
  Parameters v;
  if (p) {
    v.m0 = p[0];
    v.I0 = p[1];
    v.r0 = p[2];
    v.l1 = p[3];
    v.r1 = p[4];
    v.m1 = p[5];
    v.I1 = p[6];
    v.n1 = p[7];
    v.k1 = p[8];
    v.b1 = p[9];
    v.mm1 = p[10];
    v.Im1 = p[11];
    v.l2 = p[12];
    v.r2 = p[13];
    v.m2 = p[14];
    v.I2 = p[15];
    v.n2 = p[16];
    v.k2 = p[17];
    v.b2 = p[18];
    v.mm2 = p[19];
    v.Im2 = p[20];
  }
  return v;
}

void table_mass_matrix(const double* q, double* H, const double* p) { mass_matrix(q, H, parameters_from(p)); }
void table_bias(const double* q, const double* qd, double* b, const double* p) { bias(q, qd, b, parameters_from(p)); }
void table_coriolis_matrix(const double* q, const double* qd, double* C, const double* p) { coriolis_matrix(q, qd, C, parameters_from(p)); }
double table_potential_energy(const double* q, const double* p) { return potential_energy(q, parameters_from(p)); }
void table_spring_force(const double* q, double* f, const double* p) { spring_force(q, f, parameters_from(p)); }
void table_damping_force(const double* qd, double* f, const double* p) { damping_force(qd, f, parameters_from(p)); }
void table_motor_input(double* N, const double* p) { motor_input(N, parameters_from(p)); }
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
void table_end_effector(const double* q, double* x, const double* p) { end_effector(q, x, parameters_from(p)); }
void table_end_effector_jacobian(const double* q, double* J, const double* p) { end_effector_jacobian(q, J, parameters_from(p)); }
void table_link_origins(const double* q, double* origins, const double* p) { link_origins(q, origins, parameters_from(p)); }
void table_base_cm_from_system_cm(const double* q, double* r, const double* p) { base_cm_from_system_cm(q, r, parameters_from(p)); }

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
    t.base_twist_dim = base_twist_dim;
    t.motor_count = 2;
    t.parameter_count = parameter_count;
    t.parameter_names = parameter_names;
    t.parameter_defaults = parameter_defaults;
    t.mass_matrix = &table_mass_matrix;
    t.bias = &table_bias;
    t.coriolis_matrix = &table_coriolis_matrix;
    t.potential_energy = &table_potential_energy;
    t.spring_force = &table_spring_force;
    t.damping_force = &table_damping_force;
    t.motor_input = &table_motor_input;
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
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.link_origins = &table_link_origins;
    t.base_cm_from_system_cm = &table_base_cm_from_system_cm;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::np2015_flexible_planar
