// The kernel families, each built into the context by its own file of kernels/; build_kernels
// (kernel_builders.cpp) calls them in the order the header lists the kernels.
#pragma once

#include "generator/codegen/kernels/formulation.hpp"

namespace recoverdyn::codegen {

// forces.cpp: gravity, potential energy, joint springs and dampers, motor input (paper 2).
void build_forces(KernelContext& c);
// dynamics.cpp: mass_matrix, bias, coriolis_matrix, christoffel, kinetic_energy, momentum of a
// fixed (or quasi-velocity floating) base; then, for every base, inverse and forward dynamics.
void build_fixed_base_dynamics(Formulation& formulation);
void build_inverse_and_forward_dynamics(KernelContext& c, Formulation& formulation);
// dynamics_derivatives.cpp: inverse_dynamics_derivatives (through the formulation) and
// forward_dynamics_derivatives from it and the factor of H, for every base.
void build_dynamics_derivatives(KernelContext& c, Formulation& formulation);
// free_floating.cpp: the same quantities for a free-floating base (zero momentum) and its
// full inertia, base velocity, generalized Jacobian, base CM.
void build_free_floating_dynamics(KernelContext& c, Formulation& formulation);
// kinematics.cpp: end_effector, end_effector_jacobian, link_origins; base_cm_from_system_cm.
// With named end effectors also end_effectors and end_effectors_jacobian.
void build_kinematic_kernels(KernelContext& c);
KernelSpec base_cm_kernel(const KernelContext& c);
// Entry (row, coordinate) of a 3 x (joints + motors) Jacobian of the kinematic model at the
// robot's coordinates (zero for base coordinates), and the named end effectors' names.
GiNaC::ex jacobian_entry(const KernelContext& c, const GiNaC::matrix& J, int row, int coordinate);
std::string end_effector_list(const KinematicModel& kin);
// failure_recovery.cpp: paper 1 eqs. (9)-(12) and (23) for every coupled pair.
void build_failure_recovery(KernelContext& c);
// recursive_formulation.cpp: --kernels dynamics (mass_matrix and bias by the recursions only).
void recursive_dynamics_only(KernelContext& c);

}  // namespace recoverdyn::codegen
