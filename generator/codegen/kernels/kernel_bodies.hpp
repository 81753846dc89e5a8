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
// full_mass_matrix's signature and documentation.
KernelSpec full_mass_matrix_spec(const KernelContext& c);

}  // namespace recoverdyn::codegen
