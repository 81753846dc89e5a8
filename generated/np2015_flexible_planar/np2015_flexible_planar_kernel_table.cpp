// np2015_flexible_planar: the runtime's KernelTable (default Parameters). Generated from
// robots/np2015_flexible_planar.yaml; do not edit.
#include "np2015_flexible_planar.hpp"
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::generated::np2015_flexible_planar {

const runtime::KernelTable& kernel_table();

namespace {

void table_mass_matrix(const double* q, double* H) { mass_matrix(q, H); }
void table_bias(const double* q, const double* qd, double* b) { bias(q, qd, b); }
void table_coriolis_matrix(const double* q, const double* qd, double* C) { coriolis_matrix(q, qd, C); }
void table_inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) { inverse_dynamics(q, qd, qdd, tau); }
runtime::KernelStatus table_forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) { return forward_dynamics(q, qd, tau, qdd) == Status::ok ? runtime::KernelStatus::ok : runtime::KernelStatus::singular; }
double table_kinetic_energy(const double* q, const double* qd) { return kinetic_energy(q, qd); }
double table_potential_energy(const double* q) { return potential_energy(q); }
void table_base_velocity(const double* q, const double* qd, double* omega0, double* v0) { base_velocity(q, qd, omega0, v0); }
void table_link_origins(const double* q, double* origins) { link_origins(q, origins); }
void table_end_effector(const double* q, double* x) { end_effector(q, x); }
void table_end_effector_jacobian(const double* q, double* J) { end_effector_jacobian(q, J); }
void table_base_cm_from_system_cm(const double* q, double* r) { base_cm_from_system_cm(q, r); }
void table_full_mass_matrix(const double* q, double* H) { full_mass_matrix(q, H); }
void table_spring_force(const double* q, double* f) { spring_force(q, f); }
void table_damping_force(const double* qd, double* f) { damping_force(qd, f); }
void table_motor_input(double* N) { motor_input(N); }
void table_generalized_jacobian(const double* q, double* J) { generalized_jacobian(q, J); }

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
    t.mass_matrix = &table_mass_matrix;
    t.bias = &table_bias;
    t.coriolis_matrix = &table_coriolis_matrix;
    t.inverse_dynamics = &table_inverse_dynamics;
    t.forward_dynamics = &table_forward_dynamics;
    t.kinetic_energy = &table_kinetic_energy;
    t.potential_energy = &table_potential_energy;
    t.base_velocity = &table_base_velocity;
    t.link_origins = &table_link_origins;
    t.end_effector = &table_end_effector;
    t.end_effector_jacobian = &table_end_effector_jacobian;
    t.base_cm_from_system_cm = &table_base_cm_from_system_cm;
    t.full_mass_matrix = &table_full_mass_matrix;
    t.spring_force = &table_spring_force;
    t.damping_force = &table_damping_force;
    t.motor_input = &table_motor_input;
    t.generalized_jacobian = &table_generalized_jacobian;
    return t;
  }();
  return table;
}

}  // namespace recoverdyn::generated::np2015_flexible_planar
