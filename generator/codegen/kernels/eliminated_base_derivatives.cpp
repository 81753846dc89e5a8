// inverse_dynamics_derivatives of a free-floating base (paper 1 eqs. A2-A4, zero momentum; with
// the flexible joints of paper 2), eliminated numerically instead of differentiating the
// closed-form elimination (whose derivative program grows with every direction). The full
// system's forces f(q, nu, qd, qdd) = Hf (0, qdd) + c(nu) at the base twist nu = (nu_b, qd),
// nu_b = -X qd, X = H_bb^-1 H_bq, and the base acceleration a_b = -H_bb^-1 f_b that keeps the
// base row r_b of r = f + Hf (a_b, 0) zero give tau = r_q - X^T r_b; along any state variable x
// (qdd fixed):
//   dtau/dx = r'_q - X^T r'_b,   r' = df/dx|nu + df/dnu_b dnu_b/dx + dHf/dx (a_b, 0),
//   dnu_b/dq_k = -H_bb^-1 (dH_bq/dq_k qd + dH_bb/dq_k nu_b),   dnu_b/dqd_k = -X e_k.
// Hf and dHf/dq_k (phase 0) and f with its partials (phase 1, after nu_b) are one program.
#include "generator/codegen/kernels/kernel_bodies.hpp"
#include "generator/codegen/numeric_blocks.hpp"
#include "generator/dynamics/binding_derivatives.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

// f's partials along q_k and qd_k (fixed nu) and along nu_b, as phase-1 outputs.
void force_partials(const KernelContext& c, const EliminatedBase& e, std::vector<ProgramOutput>& outs, Bindings& all) {
  const int full = static_cast<int>(e.forces.size());
  const StateDerivatives d = differentiate_along_state(e.force_bindings, e.forces, c.d.coordinates);
  all.insert(all.end(), d.bindings.begin(), d.bindings.end());
  for (int k = 0; k < c.n; ++k)
    for (int m = 0; m < full; ++m) {
      outs.push_back({d.by_coordinate[k][m], {fmt::format("df_dq[{}]", k * full + m)}, 1});
      outs.push_back({d.by_rate[k][m], {fmt::format("df_dqd[{}]", k * full + m)}, 1});
    }
  for (std::size_t b = 0; b < e.twist.size(); ++b) {
    Coordinate along = rate_as_coordinate(c.d.coordinates[0]);
    along.q = ex_to<symbol>(e.twist[b]);
    DifferentiatedBindings db = differentiate_bindings(e.force_bindings, e.forces, along, fmt::format("dnu{}", b));
    all.insert(all.end(), db.bindings.begin(), db.bindings.end());
    for (int m = 0; m < full; ++m)
      outs.push_back({db.outputs[m], {fmt::format("df_dnu[{}]", static_cast<int>(b) * full + m)}, 1});
  }
}

// The joint springs and dampers (paper 2 eqs. 16a, 16b) act on the joint rows directly: they
// initialize dtau/dq and dtau/dqd.
void joint_force_partials(const KernelContext& c, std::vector<ProgramOutput>& outs) {
  for (int i = 0; i < c.n; ++i)
    for (int k = 0; k < c.n; ++k) {
      ex spring = 0, damper = 0;
      if (c.d.spring_force) spring = derivative_along((*c.d.spring_force)(i, 0), c.d.coordinates[k]);
      if (c.d.damping_force) damper = (*c.d.damping_force)(i, 0).diff(ex_to<symbol>(c.d.coordinates[k].qd));
      outs.push_back({spring, {fmt::format("dtau_dq[{}]", i * c.n + k)}, 1});
      outs.push_back({damper, {fmt::format("dtau_dqd[{}]", i * c.n + k)}, 1});
    }
}

const char* kElimination =
    "  if (!eliminate_base(Hf, X, H) || !base_inverse(Hf, inverse)) {\n"
    "    for (int i = 0; i < dof * dof; ++i) dtau_dq[i] = dtau_dqd[i] = 0.0;\n    return;\n  }\n"
    "  for (int b = 0; b < base_dim; ++b) {\n    double v = 0.0;\n"
    "    for (int j = 0; j < dof; ++j) v -= X[b * dof + j] * qd[j];\n    nu[b] = v;\n  }\n";

// a_b, then per coordinate and rate r' and its reduction r'_q - X^T r'_b.
const char* kReduction =
    "  base_solve(inverse, f, y);\n"
    "  for (int b = 0; b < base_dim; ++b) a[b] = -y[b];\n"
    "  for (int k = 0; k < dof; ++k) {\n"
    "    const double* D = dHf + k * full_dim * full_dim;\n"
    "    // y = H_bb^-1 (dH_bq qd + dH_bb nu_b) = -dnu_b/dq_k.\n"
    "    for (int b = 0; b < base_dim; ++b) {\n      double v = 0.0;\n"
    "      for (int j = 0; j < dof; ++j) v += D[b * full_dim + base_dim + j] * qd[j];\n"
    "      for (int s = 0; s < base_dim; ++s) v += D[b * full_dim + s] * nu[s];\n      w[b] = v;\n    }\n"
    "    base_solve(inverse, w, y);\n"
    "    for (int m = 0; m < full_dim; ++m) {\n      double v = df_dq[k * full_dim + m];\n"
    "      for (int b = 0; b < base_dim; ++b) v += D[m * full_dim + b] * a[b] - df_dnu[b * full_dim + m] * y[b];\n"
    "      r[m] = v;\n    }\n"
    "    for (int i = 0; i < dof; ++i) {\n      double t = r[base_dim + i];\n"
    "      for (int b = 0; b < base_dim; ++b) t -= X[b * dof + i] * r[b];\n"
    "      dtau_dq[i * dof + k] += t;\n    }\n"
    "    for (int m = 0; m < full_dim; ++m) {\n      double v = df_dqd[k * full_dim + m];\n"
    "      for (int b = 0; b < base_dim; ++b) v -= df_dnu[b * full_dim + m] * X[b * dof + k];\n      r[m] = v;\n    }\n"
    "    for (int i = 0; i < dof; ++i) {\n      double t = r[base_dim + i];\n"
    "      for (int b = 0; b < base_dim; ++b) t -= X[b * dof + i] * r[b];\n"
    "      dtau_dqd[i * dof + k] += t;\n    }\n  }\n";

}  // namespace

KernelSpec eliminated_base_derivatives_kernel(const KernelContext& c, const EliminatedBase& e, const std::string& how) {
  const int n = c.n, full = static_cast<int>(e.forces.size()), nb = full - n;
  std::vector<ProgramOutput> outs = e.inertia_outputs;
  Bindings all = e.inertia_bindings;
  all.insert(all.end(), e.force_bindings.begin(), e.force_bindings.end());
  KernelContext::vector_outputs(outs, e.forces, "f", 1);
  force_partials(c, e, outs, all);
  joint_force_partials(c, outs);
  std::vector<ProgramInput> extra = e.twist_inputs;
  extra.insert(extra.end(), e.accelerations.begin(), e.accelerations.end());
  StraightLineProgram program(c.inputs(true, extra), outs, "t", all);
  KernelSpec k = c.spec("inverse_dynamics_derivatives",
                        "Exact partials dtau/dq and dtau/dqd of inverse_dynamics (entry i * dof + k: dtau_i/dx_k; "
                        "dtau/dqdd = H*) of the free-floating system (zero momentum): the full system's forces f = "
                        "Hf (0, qdd) + c(nu) and Hf differentiated " + how + ", the base eliminated numerically "
                        "(dtau/dx = r'_q - X^T r'_b, r = f + Hf (a_b, 0), a_b = -H_bb^-1 f_b).");
  k.count = program.count();
  const std::string pre = c.trig_preamble({&program}, k.count);
  k.body = "  double Hf[full_dim * full_dim];\n  double dHf[dof * full_dim * full_dim];\n  double X[base_dim * dof];\n"
           "  double H[dof * dof];\n  double nu[base_dim];\n  double f[full_dim];\n  double df_dq[dof * full_dim];\n"
           "  double df_dqd[dof * full_dim];\n  double df_dnu[base_dim * full_dim];\n  double a[base_dim];\n"
           "  double r[full_dim];\n  double w[base_dim];\n  double y[base_dim];\n  BaseInverse inverse;\n" +
           pre + program.emit(0) + kElimination + program.emit(1) + kReduction;
  k.count += eliminate_base_count(nb, n) + base_inverse_count(nb) + matrix_vector_count(nb, n) + base_solve_count(nb);
  for (int v = 0; v < n; ++v)
    k.count += matrix_vector_count(nb, n + nb) + base_solve_count(nb) + matrix_vector_count(full, 2 * nb) +
               matrix_vector_count(n, nb) + matrix_vector_count(full, nb) + matrix_vector_count(n, nb);
  return k;
}

}  // namespace recoverdyn::codegen
