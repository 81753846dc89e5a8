// A free-floating base eliminated by momentum conservation (zero momentum, paper 1 eqs. A2-A4):
// the full inertia (base twist first), H* and C* qd through the formulation, and from the
// emitted full inertia the Coriolis matrix and Christoffel symbols of H*, kinetic energy,
// momentum, the base twist, the generalized Jacobian (also stacked for the named end effectors)
// and the base CM.
#include "generator/codegen/kernels/families.hpp"
#include "generator/codegen/kernels/kernel_bodies.hpp"
#include "generator/codegen/numeric_blocks.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

// H* and dH*/dq_k: dHf/dq_k symbolically (formulation), dH*/dq_k numerically (numeric blocks).
void reduced_inertia_derivatives(KernelContext& c, Formulation& formulation, const BaseTwist& twist) {
  std::vector<ProgramOutput> outs;
  Bindings bindings;
  formulation.full_inertia_derivatives(twist, outs, bindings);
  StraightLineProgram program(c.inputs(false), outs, "t", bindings);
  const int n = c.n, nb = c.result.base_dim;
  KernelSpec k;
  k.name = "reduced_inertia_derivatives";
  k.is_public = false;
  k.doc = "H* and dH*/dq_k for every k (at dH[k * dof * dof]).";
  k.args = {helper_in("q", n), helper_out("H", n, n), helper_out("dH", n * n, n), parameters_argument()};
  k.count = program.count();
  const std::string pre = c.trig_preamble({&program}, k.count);
  k.body = "  double Hf[full_dim * full_dim];\n  double dHf[dof * full_dim * full_dim];\n  double X[base_dim * dof];\n" +
           pre + program.emit(0) +
           "  eliminate_base(Hf, X, H);\n"
           "  for (int k = 0; k < dof; ++k)\n"
           "    reduced_inertia_derivative(dHf + k * full_dim * full_dim, X, dH + k * dof * dof);\n";
  k.count += eliminate_base_count(nb, n);
  for (int i = 0; i < n; ++i) k.count += reduced_inertia_derivative_count(nb, n);
  c.result.helpers.push_back(k);
}

void energy_and_momentum(KernelContext& c) {
  const OperationCount mass_count = c.find("mass_matrix").count;
  KernelSpec energy = c.spec("kinetic_energy", "Kinetic energy T = 1/2 qd^T H*(q) qd (zero momentum).");
  energy.body = "  double H[dof * dof];\n  mass_matrix(q, H, p);\n  double energy = 0.0;\n"
                "  for (int i = 0; i < dof; ++i)\n    for (int j = 0; j < dof; ++j) energy += qd[i] * H[i * dof + j] * qd[j];\n"
                "  return 0.5 * energy;\n";
  energy.count = mass_count + matrix_vector_count(c.n, 2 * c.n);
  c.result.kernels.push_back(energy);
  KernelSpec momentum = c.spec("momentum", "Generalized momentum dT/dqd = H*(q) qd.");
  document_argument(momentum, "momentum_vector", "H* qd");
  momentum.body = "  double H[dof * dof];\n  mass_matrix(q, H, p);\n"
                  "  for (int i = 0; i < dof; ++i) {\n    double t = 0.0;\n"
                  "    for (int j = 0; j < dof; ++j) t += H[i * dof + j] * qd[j];\n    momentum_vector[i] = t;\n  }\n";
  momentum.count = mass_count + matrix_vector_count(c.n, c.n);
  c.result.kernels.push_back(momentum);
}

void base_velocity(KernelContext& c) {
  const int nb = c.result.base_dim, lin = c.d.full_blocks.linear_dim;
  KernelSpec k = c.spec("base_velocity", "Base twist from momentum conservation (zero momentum): nu_b = -H_bb^-1 H_bq "
                                         "qd; omega0 is the base angular velocity, v0 the base-CM velocity, both in the "
                                         "base frame.");
  k.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  double H[dof * dof];\n"
           "  full_mass_matrix(q, Hf, p);\n  eliminate_base(Hf, X, H);\n"
           "  for (int r = 0; r < base_dim; ++r) {\n    double v = 0.0;\n"
           "    for (int j = 0; j < dof; ++j) v -= X[r * dof + j] * qd[j];\n" +
           fmt::format("    if (r < {0}) v0[r] = v; else omega0[r - {0}] = v;\n", lin) + "  }\n";
  k.count = c.find("full_mass_matrix").count + eliminate_base_count(nb, c.n) + matrix_vector_count(nb, c.n);
  c.result.kernels.push_back(k);
}

// v_ee = v0 + w0 x r_ee + J qd = J qd + B nu_b, B = [1, -[r_ee]x] (planar: rows of z w0 x r).
matrix base_twist_map(const KernelContext& c, const matrix& r) {
  const int nb = c.result.base_dim;
  matrix B(3, nb);
  if (c.d.kinematics.geometry == Geometry::planar) {
    B(0, 0) = 1;
    B(1, 1) = 1;
    B(0, 2) = -r(1, 0);
    B(1, 2) = r(0, 0);
  } else {
    for (int i = 0; i < 3; ++i) B(i, i) = 1;
    B(0, 4) = r(2, 0);
    B(0, 5) = -r(1, 0);
    B(1, 3) = -r(2, 0);
    B(1, 5) = r(0, 0);
    B(2, 3) = r(1, 0);
    B(2, 4) = -r(0, 0);
  }
  return B;
}

void generalized_jacobian(KernelContext& c) {
  const int n = c.n, nb = c.result.base_dim;
  const matrix& J = c.d.kinematics.end_effector_jacobian;
  const matrix B = base_twist_map(c, c.d.end_effector);
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) outs.push_back({J(i, j), {fmt::format("J[{}]", i * n + j)}, 0});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < nb; ++j) outs.push_back({B(i, j), {fmt::format("B[{}]", i * nb + j)}, 0});
  StraightLineProgram program(c.inputs(false), outs);
  KernelSpec k = c.spec("generalized_jacobian",
                        "Generalized Jacobian of the free-floating system: end-effector velocity (base-frame "
                        "components, inertial) per joint rate at zero momentum, J* = J + [1, -[r_ee]x] (-H_bb^-1 H_bq).");
  k.count = program.count();
  const std::string pre = c.trig_preamble({&program}, k.count);
  k.body = "  double B[3 * base_dim];\n  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n"
           "  double H[dof * dof];\n" +
           pre + program.emit(0) +
           "  full_mass_matrix(q, Hf, p);\n  eliminate_base(Hf, X, H);\n"
           "  for (int i = 0; i < 3; ++i)\n    for (int j = 0; j < dof; ++j) {\n      double t = J[i * dof + j];\n"
           "      for (int r = 0; r < base_dim; ++r) t -= B[i * base_dim + r] * X[r * dof + j];\n"
           "      J[i * dof + j] = t;\n    }\n";
  k.count += c.find("full_mass_matrix").count + eliminate_base_count(nb, n) + matrix_vector_count(3 * n, nb);
  c.result.kernels.push_back(k);
}

// The same for every named end effector, stacked (row block e: J*_e = J_e + B_e X).
void end_effectors_generalized_jacobian(KernelContext& c) {
  const int n = c.n, nb = c.result.base_dim;
  const auto& points = c.d.kinematics.end_effectors;
  const int rows = 3 * static_cast<int>(points.size());
  std::vector<ProgramOutput> outs;
  for (std::size_t e = 0; e < points.size(); ++e)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < n; ++j)
        outs.push_back({jacobian_entry(c, points[e].jacobian, i, j), {fmt::format("J[{}]", (3 * static_cast<int>(e) + i) * n + j)}, 0});
  for (std::size_t e = 0; e < points.size(); ++e) {
    const matrix B = base_twist_map(c, points[e].position);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < nb; ++j)
        outs.push_back({B(i, j), {fmt::format("B[{}]", (3 * static_cast<int>(e) + i) * nb + j)}, 0});
  }
  StraightLineProgram program(c.inputs(false), outs);
  KernelSpec k = c.spec("end_effectors_generalized_jacobian",
                        "Generalized Jacobians of the named end effectors (" + end_effector_list(c.d.kinematics) +
                            "), stacked (3 E x dof, rows 3e..3e+2): J*_e = J_e + [1, -[r_e]x] (-H_bb^-1 H_bq), "
                            "inertial velocities in base-frame components at zero momentum.");
  k.count = program.count();
  const std::string pre = c.trig_preamble({&program}, k.count);
  k.body = fmt::format("  double B[{} * base_dim];\n", rows) +
           "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  double H[dof * dof];\n" + pre +
           program.emit(0) + "  full_mass_matrix(q, Hf, p);\n  eliminate_base(Hf, X, H);\n" +
           fmt::format("  for (int i = 0; i < {}; ++i)\n", rows) +
           "    for (int j = 0; j < dof; ++j) {\n      double t = J[i * dof + j];\n"
           "      for (int r = 0; r < base_dim; ++r) t -= B[i * base_dim + r] * X[r * dof + j];\n"
           "      J[i * dof + j] = t;\n    }\n";
  k.count += c.find("full_mass_matrix").count + eliminate_base_count(nb, n) + matrix_vector_count(rows * n, nb);
  c.result.kernels.push_back(k);
}

}  // namespace

void build_free_floating_dynamics(KernelContext& c, Formulation& formulation) {
  const MassMatrixBlocks& blocks = c.d.full_blocks;
  c.result.base_dim = blocks.linear_dim + blocks.angular_dim;
  BaseTwist twist;
  twist.symbols = c.base_twist_symbols(c.result.base_dim, &twist.inputs);
  formulation.full_mass_matrix(twist);
  formulation.reduced_dynamics(twist);
  reduced_inertia_derivatives(c, formulation, twist);
  c.result.kernels.push_back(coriolis_from_derivatives(
      c, "reduced_inertia_derivatives",
      "Coriolis matrix of the free-floating system, C*_ij = sum_k c*_ijk qd_k with the Christoffel symbols of H* "
      "(paper 1 eq. 8), so that dH*/dt - 2C* is skew-symmetric and C* qd = b*."));
  if (c.result.christoffel)
    c.result.kernels.push_back(christoffel_from_derivatives(
        c, "reduced_inertia_derivatives",
        "Christoffel symbols of H*: c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. 8), at "
        "gamma[(i * dof + j) * dof + k]."));
  energy_and_momentum(c);
  base_velocity(c);
  generalized_jacobian(c);
  if (!c.d.kinematics.end_effectors.empty()) end_effectors_generalized_jacobian(c);
  c.result.kernels.push_back(base_cm_kernel(c));
}

}  // namespace recoverdyn::codegen
