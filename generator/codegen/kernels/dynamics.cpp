// Dynamics of a fixed base (or a floating base in quasi-velocities), H qdd + C qd (+ g) = tau
// (paper 1 eq. 1), through the robot's formulation; and, for every base, inverse dynamics and
// forward dynamics by an emitted L D L^T of H.
#include "generator/codegen/kernels/families.hpp"
#include "generator/codegen/numeric_blocks.hpp"

namespace recoverdyn::codegen {

void build_fixed_base_dynamics(Formulation& formulation) {
  formulation.mass_matrix_and_bias();
  formulation.coriolis();
  // Shared by forward/inverse dynamics and the failure-recovery kernels.
  formulation.inertia_and_bias();
  formulation.kinetic_energy();
  formulation.momentum();
}

void build_inverse_and_forward_dynamics(KernelContext& c, Formulation& formulation) {
  const OperationCount dynamics = c.find("inertia_and_bias").count;
  OperationCount extra;
  const std::string extra_text = c.add_extra_forces("h", extra);
  const std::string force_doc = c.has_extra_forces() ? " (+ g + spring + damping forces)" : "";
  const bool own = c.result.free_floating ? formulation.free_floating_inverse_dynamics() : formulation.inverse_dynamics();
  if (!own) {
    KernelSpec k = c.spec("inverse_dynamics", "Generalized forces tau = H(q) qdd + C(q, qd) qd" + force_doc + ".");
    k.body = "  double H[dof * dof];\n  double h[dof];\n  inertia_and_bias(q, qd, H, h, p);\n" + extra_text +
             "  for (int i = 0; i < dof; ++i) {\n    double t = h[i];\n"
             "    for (int j = 0; j < dof; ++j) t += H[i * dof + j] * qdd[j];\n    tau[i] = t;\n  }\n";
    k.count = dynamics + extra + matrix_vector_count(c.n, c.n);
    c.result.kernels.push_back(k);
  }
  KernelSpec k = c.spec("forward_dynamics",
                        "Accelerations qdd = H^-1 (tau - C qd" + std::string(c.has_extra_forces() ? " - forces" : "") +
                            ") by an emitted L D L^T of H (no heap). Status::singular (qdd = 0) when H is not "
                            "positive definite numerically.");
  k.body = "  double H[dof * dof];\n  double h[dof];\n  inertia_and_bias(q, qd, H, h, p);\n" + extra_text +
           "  for (int i = 0; i < dof; ++i) qdd[i] = tau[i] - h[i];\n"
           "  if (!ldlt_factor<dof>(H)) {\n    for (int i = 0; i < dof; ++i) qdd[i] = 0.0;\n"
           "    return Status::singular;\n  }\n  ldlt_solve<dof>(H, qdd);\n  return Status::ok;\n";
  k.count = dynamics + extra + ldlt_factor_count(c.n) + ldlt_solve_count(c.n);
  k.count.additions += c.n;
  c.result.kernels.push_back(k);
}

}  // namespace recoverdyn::codegen
