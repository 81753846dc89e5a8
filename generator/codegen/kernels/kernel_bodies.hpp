// Kernels both formulations build the same way from their own expressions: the Coriolis matrix
// and the Christoffel symbols from an inertia-derivative helper, the shared H-and-bias helper,
// kinetic energy and momentum from T and H, and the free-floating full inertia's signature.
#pragma once

#include "generator/codegen/kernels/kernel_context.hpp"

namespace recoverdyn::codegen {

// coriolis_matrix: C_ij = sum_k c_ijk qd_k (paper 1 eq. 8), the Christoffel symbols from the
// inertia derivatives that `derivative_helper` (H and dH/dq_k) provides.
KernelSpec coriolis_from_derivatives(const KernelContext& c, const std::string& derivative_helper, const std::string& doc);
// christoffel: c_ijk from the same helper.
KernelSpec christoffel_from_derivatives(const KernelContext& c, const std::string& derivative_helper,
                                        const std::string& doc);
// The private helper inertia_and_bias(q, qd, H, b, p) (signature and documentation).
KernelSpec inertia_and_bias_helper(const KernelContext& c);
// kinetic_energy: T (with the bindings its expression uses).
KernelSpec energy_kernel(const KernelContext& c, const GiNaC::ex& T, const Bindings& bindings);
// momentum: H qd.
KernelSpec momentum_kernel(const KernelContext& c, const GiNaC::matrix& H, const Bindings& bindings);
// inverse_dynamics_derivatives from the inverse dynamics `tau` (over `bindings`, accelerations as
// the extra inputs) differentiated along every coordinate and rate (dynamics_derivatives.cpp);
// `how` completes its documentation.
KernelSpec inverse_dynamics_derivatives_kernel(const KernelContext& c, const std::vector<GiNaC::ex>& tau,
                                               const Bindings& bindings, const std::vector<ProgramInput>& accelerations,
                                               const std::string& how);
// The same for a free-floating base, eliminated numerically (eliminated_base_derivatives.cpp)
// from what the formulation provides: Hf and dHf/dq_k as outputs "Hf", "dHf" (full_inertia_
// derivatives), and the full system's forces f = Hf (0, qdd) + c(nu) (base rows first) at the
// base twist placeholders, over their bindings; `how` completes the documentation.
struct EliminatedBase {
  std::vector<ProgramOutput> inertia_outputs;
  Bindings inertia_bindings;
  std::vector<GiNaC::ex> forces;
  Bindings force_bindings;
  std::vector<GiNaC::ex> twist;
  std::vector<ProgramInput> twist_inputs, accelerations;
};
KernelSpec eliminated_base_derivatives_kernel(const KernelContext& c, const EliminatedBase& e, const std::string& how);
// full_mass_matrix's signature and documentation.
KernelSpec full_mass_matrix_spec(const KernelContext& c);

}  // namespace recoverdyn::codegen
