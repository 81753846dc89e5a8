// Exact first derivatives of the equations of motion H qdd + C qd (+ g + spring + damping) = tau
// (paper 1 eq. 1, paper 2 eqs. 19b-27), emitted next to the values:
//   inverse_dynamics_derivatives  dtau/dq and dtau/dqd by forward differentiation of the
//                                 formulation's own inverse dynamics (the recursion's bindings,
//                                 or the Lagrangian expressions), one straight-line program, so
//                                 the derivatives share its subexpressions;
//   forward_dynamics_derivatives  differentiating H qdd + h = tau at fixed tau:
//                                 dqdd/dx = -H^-1 dtau/dx (x = q, qd) at qdd = FD(q, qd, tau),
//                                 dqdd/dtau = H^-1, with forward_dynamics' own factor of H.
#include "generator/codegen/kernels/families.hpp"
#include "generator/codegen/kernels/kernel_bodies.hpp"
#include "generator/codegen/numeric_blocks.hpp"
#include "generator/dynamics/binding_derivatives.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

KernelSpec inverse_dynamics_derivatives_kernel(const KernelContext& c, const std::vector<ex>& tau,
                                               const Bindings& bindings, const std::vector<ProgramInput>& accelerations,
                                               const std::string& how) {
  const StateDerivatives d = differentiate_along_state(bindings, tau, c.d.coordinates);
  Bindings all = bindings;
  all.insert(all.end(), d.bindings.begin(), d.bindings.end());
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < c.n; ++i)
    for (int k = 0; k < c.n; ++k) {
      outs.push_back({d.by_coordinate[k][i], {fmt::format("dtau_dq[{}]", i * c.n + k)}, 0});
      outs.push_back({d.by_rate[k][i], {fmt::format("dtau_dqd[{}]", i * c.n + k)}, 0});
    }
  KernelSpec k = c.spec("inverse_dynamics_derivatives",
                        "Exact partials dtau/dq and dtau/dqd of inverse_dynamics (entry i * dof + k: dtau_i/dx_k; "
                        "dtau/dqdd = H) by forward differentiation " + how + ".");
  StraightLineProgram program(c.inputs(true, accelerations), outs, "t", all);
  k.count = program.count();
  k.body = c.trig_preamble({&program}, k.count) + program.emit(0);
  return k;
}

void build_dynamics_derivatives(KernelContext& c, Formulation& formulation) {
  using Derivatives = GenerateOptions::Derivatives;
  if (c.options.derivatives == Derivatives::never || (c.options.derivatives == Derivatives::automatic && c.n > 8)) {
    c.result.notes.push_back("No inverse/forward_dynamics_derivatives kernels above 8 coordinates (their unrolled "
                             "program grows like dof x the inverse dynamics); the runtime differences the value "
                             "kernels.");
    return;
  }
  if (!formulation.inverse_dynamics_derivatives()) {
    c.result.notes.push_back("No inverse/forward_dynamics_derivatives kernels for this model; the runtime "
                             "differences the value kernels.");
    return;
  }
  KernelSpec k = c.spec("forward_dynamics_derivatives",
                        "Exact partials of forward_dynamics: dqdd/dq = -H^-1 dtau/dq and dqdd/dqd = -H^-1 dtau/dqd at "
                        "qdd = forward_dynamics(q, qd, tau), dqdd/dtau = H^-1, with forward_dynamics' factor of H. "
                        "Status::singular (all zero) where it is singular.");
  const std::vector<int> lambda = inertia_tree(c.d);
  std::string parents;
  for (int p : lambda) parents += (parents.empty() ? "" : ", ") + std::to_string(p);
  const std::string factor = lambda.empty() ? "ldlt_factor<dof>(H)" : "tree_ltdl_factor<dof>(H, lambda)";
  auto solve = [&](const std::string& x) {
    return lambda.empty() ? "ldlt_solve<dof>(H, " + x + ")" : "tree_ltdl_solve<dof>(H, lambda, " + x + ")";
  };
  k.body = "  double H[dof * dof];\n  double h[dof];\n  double qdd[dof];\n  double x[dof];\n  dynamics(q, qd, H, h, p);\n" +
           (lambda.empty() ? "" : "  static constexpr int lambda[dof] = {" + parents + "};\n") +
           "  if (!" + factor + ") {\n"
           "    for (int i = 0; i < dof * dof; ++i) dqdd_dq[i] = dqdd_dqd[i] = dqdd_dtau[i] = 0.0;\n"
           "    return Status::singular;\n  }\n"
           "  for (int i = 0; i < dof; ++i) qdd[i] = tau[i] - h[i];\n  " + solve("qdd") + ";\n"
           "  inverse_dynamics_derivatives(q, qd, qdd, dqdd_dq, dqdd_dqd, p);\n"
           "  // Column by column: x = -H^-1 (dtau/dx_k), and column k of H^-1.\n"
           "  for (int k = 0; k < dof; ++k) {\n"
           "    for (int i = 0; i < dof; ++i) x[i] = -dqdd_dq[i * dof + k];\n    " + solve("x") + ";\n"
           "    for (int i = 0; i < dof; ++i) dqdd_dq[i * dof + k] = x[i];\n"
           "    for (int i = 0; i < dof; ++i) x[i] = -dqdd_dqd[i * dof + k];\n    " + solve("x") + ";\n"
           "    for (int i = 0; i < dof; ++i) dqdd_dqd[i * dof + k] = x[i];\n"
           "    for (int i = 0; i < dof; ++i) x[i] = i == k ? 1.0 : 0.0;\n    " + solve("x") + ";\n"
           "    for (int i = 0; i < dof; ++i) dqdd_dtau[i * dof + k] = x[i];\n"
           "  }\n  return Status::ok;\n";
  const OperationCount one_solve = lambda.empty() ? ldlt_solve_count(c.n) : tree_ltdl_solve_count(lambda);
  k.count = c.find("dynamics").count + c.find("inverse_dynamics_derivatives").count +
            (lambda.empty() ? ldlt_factor_count(c.n) : tree_ltdl_factor_count(lambda));
  for (int s = 0; s < 3 * c.n + 1; ++s) k.count = k.count + one_solve;
  k.count.additions += c.n;
  c.result.kernels.push_back(k);
}

}  // namespace recoverdyn::codegen
