// ur5_free_floating: the runtime's KernelTable, every kernel of runtime/model/kernel_catalogue.def
// this robot has, with the design parameters passed as an array. Generated from
// robots/ur5_free_floating.yaml; do not edit.
#include "ur5_free_floating.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::ur5_free_floating {

const runtime::KernelTable& kernel_table();

namespace {

// Design parameters in the order of Parameters' fields; the runtime passes their values as an array
// (nullptr: the description's defaults).
constexpr int parameter_count = 1;
const char* const parameter_names[parameter_count] = {"d3"};
const double parameter_defaults[parameter_count] = {Parameters{}.d3};

Parameters parameters_from(const double* p) {
  Parameters v;
  if (p) {
    v.d3 = p[0];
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
    t.planar = false;
    t.base = runtime::BaseKind::free_floating;
    t.link_count = link_count;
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
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.link_origins = &table_link_origins;
    t.base_cm_from_system_cm = &table_base_cm_from_system_cm;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::ur5_free_floating
