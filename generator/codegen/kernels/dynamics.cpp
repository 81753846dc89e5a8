// Dynamics of a fixed base (or a floating base in quasi-velocities), H qdd + C qd (+ g) = tau
// (paper 1 eq. 1), through the robot's formulation; and, for every base, inverse dynamics and
// forward dynamics by an emitted L D L^T of H, all from the fused `dynamics` kernel (H and
// h = C qd + forces at one state).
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

namespace {

// The fused kernels (one state, one trigonometric pass where the formulation has a single
// program for them; else the one-program H and C qd plus the force kernels).
void build_fused_dynamics(KernelContext& c, Formulation& formulation) {
  OperationCount extra;
  const std::string extra_text = c.add_extra_forces("h", extra);
  const std::string force_doc = c.has_extra_forces() ? " (+ g + spring + damping forces)" : "";
  if (!formulation.dynamics()) {
    KernelSpec k = c.spec("dynamics", "H(q) and h = C(q, qd) qd" + force_doc + " at one state (tau = H qdd + h).");
    k.body = "  inertia_and_bias(q, qd, H, h, p);\n" + extra_text;
    k.count = c.find("inertia_and_bias").count + extra;
    c.result.kernels.push_back(k);
  }
  if (!formulation.nonlinear_effects()) {
    KernelSpec k = c.spec("nonlinear_effects", "h = C(q, qd) qd" + force_doc + " (the inverse dynamics at qdd = 0).");
    k.body = "  bias(q, qd, h, p);\n" + extra_text;
    k.count = c.find("bias").count + extra;
    c.result.kernels.push_back(k);
  }
}

}  // namespace

void build_inverse_and_forward_dynamics(KernelContext& c, Formulation& formulation) {
  build_fused_dynamics(c, formulation);
  const OperationCount dynamics = c.find("dynamics").count;
  const std::string dynamics_call = "  double H[dof * dof];\n  double h[dof];\n  dynamics(q, qd, H, h, p);\n";
  const std::string force_doc = c.has_extra_forces() ? " (+ g + spring + damping forces)" : "";
  const bool own = c.result.free_floating ? formulation.free_floating_inverse_dynamics() : formulation.inverse_dynamics();
  if (!own) {
    KernelSpec k = c.spec("inverse_dynamics", "Generalized forces tau = H(q) qdd + C(q, qd) qd" + force_doc + ".");
    k.body = dynamics_call +
             "  for (int i = 0; i < dof; ++i) {\n    double t = h[i];\n"
             "    for (int j = 0; j < dof; ++j) t += H[i * dof + j] * qdd[j];\n    tau[i] = t;\n  }\n";
    k.count = dynamics + matrix_vector_count(c.n, c.n);
    c.result.kernels.push_back(k);
  }
  KernelSpec k = c.spec("forward_dynamics",
                        "Accelerations qdd = H^-1 (tau - C qd" + std::string(c.has_extra_forces() ? " - forces" : "") +
                            ") by an emitted L D L^T of H (no heap). Status::singular (qdd = 0) when H is not "
                            "positive definite numerically.");
  // A tree's H has exact zeros between branches: Featherstone's L^T D L over the rows' parent
  // array factors it without fill-in, skipping them (a serial chain keeps the dense L D L^T).
  const std::vector<int> lambda = inertia_tree(c.d);
  std::string parents;
  for (int p : lambda) parents += (parents.empty() ? "" : ", ") + std::to_string(p);
  const std::string factor = lambda.empty() ? "ldlt_factor<dof>(H)" : "tree_ltdl_factor<dof>(H, lambda)";
  const std::string solve = lambda.empty() ? "ldlt_solve<dof>(H, qdd)" : "tree_ltdl_solve<dof>(H, lambda, qdd)";
  k.body = dynamics_call + (lambda.empty() ? "" : "  static constexpr int lambda[dof] = {" + parents + "};\n") +
           "  for (int i = 0; i < dof; ++i) qdd[i] = tau[i] - h[i];\n"
           "  if (!" + factor + ") {\n    for (int i = 0; i < dof; ++i) qdd[i] = 0.0;\n"
           "    return Status::singular;\n  }\n  " + solve + ";\n  return Status::ok;\n";
  k.count = dynamics + (lambda.empty() ? ldlt_factor_count(c.n) + ldlt_solve_count(c.n)
                                       : tree_ltdl_factor_count(lambda) + tree_ltdl_solve_count(lambda));
  k.count.additions += c.n;
  c.result.kernels.push_back(k);
  build_dynamics_derivatives(c, formulation);
}

}  // namespace recoverdyn::codegen
