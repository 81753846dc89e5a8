#include "generator/codegen/kernels/kernel_bodies.hpp"

#include "generator/codegen/numeric_blocks.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

KernelSpec coriolis_from_derivatives(const KernelContext& c, const std::string& derivative_helper,
                                     const std::string& doc) {
  KernelSpec k = c.spec("coriolis_matrix", doc);
  if (c.result.free_floating) document_argument(k, "C", "C*(q, qd)");
  k.body = "  double H[dof * dof];\n  double dH[dof * dof * dof];\n  double gamma[dof * dof * dof];\n"
           "  " + derivative_helper + "(q, H, dH, p);\n  christoffel_from_derivatives(dH, gamma);\n"
           "  for (int ij = 0; ij < dof * dof; ++ij) {\n"
           "    double t = 0.0;\n"
           "    for (int k = 0; k < dof; ++k) t += gamma[ij * dof + k] * qd[k];\n"
           "    C[ij] = t;\n"
           "  }\n";
  k.count = c.find(derivative_helper).count + christoffel_from_derivatives_count(c.n) +
            coriolis_from_christoffel_count(c.n);
  return k;
}

KernelSpec christoffel_from_derivatives(const KernelContext& c, const std::string& derivative_helper,
                                        const std::string& doc) {
  KernelSpec k = c.spec("christoffel", doc);
  k.body = "  double H[dof * dof];\n  double dH[dof * dof * dof];\n  " + derivative_helper + "(q, H, dH, p);\n"
           "  christoffel_from_derivatives(dH, gamma);\n";
  k.count = c.find(derivative_helper).count + christoffel_from_derivatives_count(c.n);
  return k;
}

KernelSpec inertia_and_bias_helper(const KernelContext& c) {
  KernelSpec k;
  k.name = "inertia_and_bias";
  k.is_public = false;
  k.doc = "H(q) and b = C(q, qd) qd from one program (shared subexpressions).";
  k.args = {helper_in("q", c.n), helper_in("qd", c.n), helper_out("H", c.n, c.n), helper_out("b", c.n),
            parameters_argument()};
  return k;
}

KernelSpec energy_kernel(const KernelContext& c, const ex& T, const Bindings& bindings) {
  std::vector<ProgramOutput> outs{{T, {"energy"}, 0}};
  KernelSpec k = c.tape_kernel(c.spec("kinetic_energy", "Kinetic energy T = 1/2 qd^T H(q) qd."), true, outs,
                               "  return energy;\n", bindings);
  // `energy` is a local: declare it in front of the assignments.
  k.body = "  double energy = 0.0;\n" + k.body;
  return k;
}

KernelSpec momentum_kernel(const KernelContext& c, const matrix& H, const Bindings& bindings) {
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < c.n; ++i) {
    ex pi = 0;
    for (int j = 0; j < c.n; ++j) pi += H(i, j) * c.d.coordinates[j].qd;
    outs.push_back({pi, {fmt::format("momentum_vector[{}]", i)}, 0});
  }
  return c.tape_kernel(c.spec("momentum", "Generalized momentum dT/dqd = H(q) qd."), true, outs, "", bindings);
}

KernelSpec full_mass_matrix_spec(const KernelContext& c) {
  const bool planar = c.d.kinematics.geometry == Geometry::planar;
  return c.spec("full_mass_matrix", std::string("Floating-base inertia before the base is eliminated: base twist first (") +
                                        (planar ? "vx, vy, w" : "v(3), w(3)") +
                                        "; base-CM velocity and base angular velocity in the base frame), then the "
                                        "joints.");
}

}  // namespace recoverdyn::codegen
