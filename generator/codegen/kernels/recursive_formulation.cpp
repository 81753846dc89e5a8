// The recursive formulation: O(n) spatial recursions in link-local frames (SpatialRecursions,
// generator/dynamics/spatial_recursions.hpp) for rigid serial chains on a fixed or free-floating
// base. H by the composite rigid body algorithm, C qd and inverse dynamics by recursive
// Newton-Euler, dH/dq by forward-mode differentiation through the recursion's bindings, and the
// free-floating base eliminated in closed form through the system CM (paper 1 eqs. A2-A4).
#include "generator/codegen/kernels/drives.hpp"
#include "generator/codegen/kernels/formulation.hpp"
#include "generator/codegen/kernels/kernel_bodies.hpp"
#include "generator/codegen/numeric_blocks.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

const char* kReduction =
    " Closed-form base elimination through the system CM: nu_b = -H_bb^-1 H_bq qd (zero momentum), one "
    "Newton-Euler pass at nu_b, the base acceleration a_b = -H_bb^-1 w_0 that cancels the base wrench w_0, "
    "tau = tau_q + H_bq^T a_b.";

class RecursiveFormulation : public Formulation {
 public:
  explicit RecursiveFormulation(KernelContext& c) : c_(c) {}

  void mass_matrix_and_bias() override {
    c_.result.kernels.push_back(mass_matrix_kernel());
    c_.result.kernels.push_back(bias_kernel());
  }

  void coriolis() override {
    std::vector<ProgramOutput> outs;
    Bindings bindings;
    inertia_with_derivatives({}, "H", "dH", outs, bindings);
    StraightLineProgram program(c_.inputs(false), outs, "t", bindings);
    KernelSpec helper;
    helper.name = "inertia_derivatives";
    helper.is_public = false;
    helper.doc = "H and dH/dq_k for every k (at dH[k * dof * dof]), forward-mode through the composite rigid body "
                 "algorithm.";
    const int n = c_.n;
    helper.args = {helper_in("q", n), helper_out("H", n, n), helper_out("dH", n * n, n), parameters_argument()};
    helper.count = program.count();
    helper.body = c_.trig_preamble({&program}, helper.count) + program.emit(0);
    c_.result.helpers.push_back(helper);
    c_.result.support_sources.push_back(christoffel_source());
    c_.result.kernels.push_back(coriolis_from_derivatives(
        c_, "inertia_derivatives",
        "Coriolis matrix C_ij = sum_k c_ijk qd_k from the Christoffel symbols (paper 1 eq. 8), so that dH/dt - 2C "
        "is skew-symmetric."));
    if (c_.result.christoffel)
      c_.result.kernels.push_back(christoffel_from_derivatives(
          c_, "inertia_derivatives",
          "Christoffel symbols of the first kind c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. "
          "8, h_imk), at gamma[(i * dof + j) * dof + k]."));
  }

  // Not needed: the fused `dynamics` kernel is its own program here (with gravity inside the
  // recursion), and every caller of H and C qd at one state calls it.
  void inertia_and_bias() override {}

  void kinetic_energy() override {
    SpatialRecursions energy(c_.d.kinematics);
    energy.use_spatial_form();
    energy.newton_euler(c_.rate_symbols(), c_.zeros());
    c_.result.kernels.push_back(energy_kernel(c_, energy.kinetic_energy(), energy.bindings()));
  }

  void momentum() override {
    SpatialRecursions crba(c_.d.kinematics);
    c_.result.kernels.push_back(momentum_kernel(c_, crba.inertia(), crba.bindings()));
  }

  bool inverse_dynamics() override {
    SpatialRecursions rnea(c_.d.kinematics);
    std::vector<ProgramInput> accelerations;
    std::vector<ex> qdd;
    c_.acceleration_symbols(accelerations, qdd);
    const std::vector<ex> base_acceleration = gravity_base_acceleration();
    std::vector<ex> tau = with_joint_forces(rnea.newton_euler(c_.rate_symbols(), qdd, base_acceleration));
    std::vector<ProgramOutput> outs;
    KernelContext::vector_outputs(outs, tau, "tau");
    c_.result.kernels.push_back(c_.tape_kernel(
        c_.spec("inverse_dynamics", "Generalized forces tau = H(q) qdd + C(q, qd) qd" + force_doc() +
                                        ", recursive Newton-Euler" +
                                        (c_.has_gravity ? " (gravity as the base acceleration -g)." : ".")),
        true, outs, "", rnea.bindings(), accelerations));
    drive_inverse_dynamics(c_, base_acceleration, accelerations, qdd);
    return true;
  }

  // Fixed base: H by the composite rigid body algorithm and h by one Newton-Euler pass at
  // qdd = 0 with gravity as the base acceleration, in one program over shared link transforms.
  bool dynamics() override {
    if (c_.result.free_floating) return false;
    SpatialRecursions both(c_.d.kinematics);
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, both.inertia(), "H");
    KernelContext::vector_outputs(
        outs, with_joint_forces(both.newton_euler(c_.rate_symbols(), c_.zeros(), gravity_base_acceleration())), "h");
    c_.result.kernels.push_back(c_.tape_kernel(
        c_.spec("dynamics", "H(q) and h = C(q, qd) qd" + force_doc() +
                                " at one state, one program (tau = H qdd + h): composite rigid body algorithm and "
                                "recursive Newton-Euler at qdd = 0 over the same link transforms."),
        true, outs, "", both.bindings()));
    return true;
  }

  bool nonlinear_effects() override {
    if (c_.result.free_floating) return false;
    SpatialRecursions rnea(c_.d.kinematics);
    std::vector<ProgramOutput> outs;
    KernelContext::vector_outputs(
        outs, with_joint_forces(rnea.newton_euler(c_.rate_symbols(), c_.zeros(), gravity_base_acceleration())), "h");
    c_.result.kernels.push_back(c_.tape_kernel(
        c_.spec("nonlinear_effects", "h = C(q, qd) qd" + force_doc() +
                                         ", the inverse dynamics at qdd = 0: recursive Newton-Euler" +
                                         (c_.has_gravity ? " (gravity as the base acceleration -g)." : ".")),
        true, outs, "", rnea.bindings()));
    return true;
  }

  void full_mass_matrix(const BaseTwist& twist) override {
    SpatialRecursions crba(c_.d.kinematics, twist.symbols);
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, crba.inertia(), "Hf");
    c_.result.kernels.push_back(
        c_.tape_kernel(full_mass_matrix_spec(c_), false, outs, "", crba.bindings()));
  }

  void reduced_dynamics(const BaseTwist& twist) override {
    c_.result.kernels.push_back(reduced_mass_matrix_kernel(twist.symbols));
    const int n = c_.n;
    const std::string reduction = kReduction;
    KernelSpec both;
    both.name = "inertia_and_bias";
    both.doc = "H* and b* = C* qd from one program (shared subexpressions)." + reduction;
    both.args = {helper_in("q", n), helper_in("qd", n), helper_out("H", n, n), helper_out("b", n), parameters_argument()};
    c_.result.helpers.push_back(reduced_kernel(both, twist.symbols, "H", "b", false));
    c_.result.helpers.back().is_public = false;
    if (!c_.has_extra_forces()) {
      KernelSpec inverse;
      inverse.name = "free_floating_inverse_dynamics";
      inverse.doc = "tau = H* qdd + C* qd." + reduction;
      inverse.args = {helper_in("q", n), helper_in("qd", n), helper_in("qdd", n), helper_out("tau", n),
                      parameters_argument()};
      c_.result.helpers.push_back(reduced_kernel(inverse, twist.symbols, "", "tau", true));
      c_.result.helpers.back().is_public = false;
    }
    c_.result.kernels.push_back(reduced_bias_kernel(twist.symbols));
  }

  void full_inertia_derivatives(const BaseTwist& twist, std::vector<ProgramOutput>& outs, Bindings& bindings) override {
    inertia_with_derivatives(twist.symbols, "Hf", "dHf", outs, bindings);
  }

  bool free_floating_inverse_dynamics() override {
    if (c_.has_extra_forces()) return false;
    KernelSpec k = c_.spec("inverse_dynamics",
                           "Generalized forces tau = H*(q) qdd + C*(q, qd) qd of the free-floating system (zero momentum).");
    k.body = "  free_floating_inverse_dynamics(q, qd, qdd, tau, p);\n";
    k.count = c_.find("free_floating_inverse_dynamics").count;
    c_.result.kernels.push_back(k);
    return true;
  }

  // Fixed base: the Newton-Euler bindings of inverse_dynamics; free-floating: the full system's
  // Newton-Euler and composite-rigid-body bindings, the base eliminated numerically.
  bool inverse_dynamics_derivatives() override {
    std::vector<ProgramInput> accelerations;
    std::vector<ex> qdd;
    c_.acceleration_symbols(accelerations, qdd);
    if (!c_.result.free_floating) {
      SpatialRecursions rnea(c_.d.kinematics);
      const std::vector<ex> tau = with_joint_forces(rnea.newton_euler(c_.rate_symbols(), qdd, gravity_base_acceleration()));
      c_.result.kernels.push_back(inverse_dynamics_derivatives_kernel(
          c_, tau, rnea.bindings(), accelerations, "through the recursive Newton-Euler bindings"));
      return true;
    }
    if (c_.has_extra_forces()) return false;
    EliminatedBase e;
    BaseTwist twist;
    twist.symbols = c_.base_twist_symbols(c_.result.base_dim, &twist.inputs);
    full_inertia_derivatives(twist, e.inertia_outputs, e.inertia_bindings);
    SpatialRecursions rnea(c_.d.kinematics, twist.symbols);
    e.forces = rnea.newton_euler(c_.rate_symbols(), qdd);
    e.force_bindings = rnea.bindings();
    e.twist = twist.symbols;
    e.twist_inputs = twist.inputs;
    e.accelerations = accelerations;
    c_.result.kernels.push_back(eliminated_base_derivatives_kernel(
        c_, e, "forward through the composite-rigid-body and Newton-Euler bindings"));
    return true;
  }

  // --kernels dynamics: mass_matrix and bias only.
  void dynamics_only() {
    c_.result.notes.push_back("Generated with --kernels dynamics: mass_matrix and bias only.");
    if (!c_.result.free_floating) {
      mass_matrix_and_bias();
      return;
    }
    c_.result.base_dim = c_.d.kinematics.geometry == Geometry::planar ? 3 : 6;
    c_.result.support_sources.push_back(base_definite_source());
    const std::vector<ex> base_twist = c_.base_twist_symbols(c_.result.base_dim);
    c_.result.kernels.push_back(reduced_mass_matrix_kernel(base_twist));
    c_.result.kernels.push_back(reduced_bias_kernel(base_twist));
  }

 private:
  // Gravity enters the recursion as the base acceleration -g (fixed base: base frame = world).
  std::vector<ex> gravity_base_acceleration() const {
    std::vector<ex> a;
    if (c_.has_gravity)
      for (int r = 0; r < 3; ++r) a.push_back(-(*c_.d.robot->gravity)[r].expr);
    return a;
  }

  // The joint springs and dampers of paper 2 (eqs. 16a, 16b) added to the recursion's forces.
  std::vector<ex> with_joint_forces(std::vector<ex> tau) const {
    if (c_.d.spring_force)
      for (int i = 0; i < c_.n; ++i) tau[i] += (*c_.d.spring_force)(i, 0) + (*c_.d.damping_force)(i, 0);
    return tau;
  }

  std::string force_doc() const { return c_.has_extra_forces() ? " (+ g + spring + damping forces)" : ""; }

  KernelSpec mass_matrix_kernel() {
    SpatialRecursions crba(c_.d.kinematics);
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, crba.inertia(), "H");
    return c_.tape_kernel(
        c_.spec("mass_matrix",
                "Inertia matrix H(q) of H qdd + C qd (+ g) = tau (paper 1 eq. 1). Composite rigid body algorithm."),
        false, outs, "", crba.bindings());
  }

  KernelSpec bias_kernel() {
    SpatialRecursions rnea(c_.d.kinematics);
    std::vector<ProgramOutput> outs;
    KernelContext::vector_outputs(outs, rnea.newton_euler(c_.rate_symbols(), c_.zeros()), "b");
    return c_.tape_kernel(c_.spec("bias", "Velocity-product vector b = C(q, qd) qd (paper 1 eq. 1). Recursive "
                                          "Newton-Euler with zero accelerations."),
                          true, outs, "", rnea.bindings());
  }

  // H (or the full floating-base H) and its derivatives along every coordinate, by forward-mode
  // differentiation through the composite-rigid-body bindings: dH[k] at offset k * dim * dim.
  void inertia_with_derivatives(const std::vector<ex>& base_twist, const std::string& H, const std::string& dH,
                                std::vector<ProgramOutput>& outs, Bindings& bindings) const {
    SpatialRecursions crba(c_.d.kinematics, base_twist);
    matrix M = crba.inertia();
    bindings = crba.bindings();
    const unsigned dim = M.rows();
    KernelContext::symmetric_outputs(outs, M, H);
    std::vector<ex> upper;
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j) upper.push_back(M(i, j));
    const Bindings original = bindings;
    for (int k = 0; k < c_.n; ++k) {
      DifferentiatedBindings dk = differentiate_bindings(original, upper, c_.d.coordinates[k], fmt::format("d{}", k));
      bindings.insert(bindings.end(), dk.bindings.begin(), dk.bindings.end());
      matrix D(dim, dim);
      std::size_t at = 0;
      for (unsigned i = 0; i < dim; ++i)
        for (unsigned j = i; j < dim; ++j) D(i, j) = D(j, i) = dk.outputs[at++];
      KernelContext::symmetric_outputs(outs, D, dH, 0, k * static_cast<int>(dim * dim));
    }
  }

  // Free-floating kernel body from SpatialRecursions::reduced_dynamics (closed-form base
  // elimination through the system CM, one straight-line program): H* into `inertia_array`
  // and/or H* qdd + C* qd (qdd = 0 unless `with_accelerations`) into `force_array`, then the
  // definiteness check of H_bb, which zeroes them when it fails.
  KernelSpec reduced_kernel(KernelSpec k, const std::vector<ex>& base_twist, const std::string& inertia_array,
                            const std::string& force_array, bool with_accelerations) {
    SpatialRecursions recursions(c_.d.kinematics, base_twist);
    std::vector<ProgramInput> accelerations;
    std::vector<ex> qdd;
    if (with_accelerations) c_.acceleration_symbols(accelerations, qdd);
    const bool forces = !force_array.empty();
    SpatialRecursions::ReducedDynamics reduced =
        recursions.reduced_dynamics(!inertia_array.empty(), forces ? c_.rate_symbols() : std::vector<ex>{}, qdd);
    std::vector<ProgramOutput> outs;
    if (!inertia_array.empty()) KernelContext::symmetric_outputs(outs, reduced.inertia, inertia_array);
    if (forces) KernelContext::vector_outputs(outs, reduced.forces, force_array);
    KernelContext::vector_outputs(outs, reduced.definiteness, "definiteness");
    StraightLineProgram program(c_.inputs(forces, accelerations), outs, "t", recursions.bindings());
    k.count = program.count() + base_definite_count(c_.result.base_dim);
    k.body = fmt::format("  double definiteness[{}];\n", reduced.definiteness.size()) +
             c_.trig_preamble({&program}, k.count) + program.emit(0) + "  if (!base_definite(definiteness)) {\n";
    if (!inertia_array.empty())
      k.body += fmt::format("    for (int i = 0; i < dof * dof; ++i) {}[i] = 0.0;\n", inertia_array);
    if (forces) k.body += fmt::format("    for (int i = 0; i < dof; ++i) {}[i] = 0.0;\n", force_array);
    k.body += "  }\n";
    return k;
  }

  KernelSpec reduced_mass_matrix_kernel(const std::vector<ex>& base_twist) {
    return reduced_kernel(
        c_.spec("mass_matrix",
                "Joint-space inertia of the free-floating system H* = H_qq - H_bq^T H_bb^-1 H_bq (zero momentum, paper "
                "1 eqs. A2-A4): composite rigid body algorithm, H_bb = the root composite, eliminated in closed form "
                "through the system CM (H*_ij = h_ij - f_i . f_j / M - n~_i^T I_cm^-1 n~_j)."),
        base_twist, "H", "", false);
  }

  KernelSpec reduced_bias_kernel(const std::vector<ex>& base_twist) {
    KernelSpec k = c_.spec("bias", "Velocity-product vector b* = C*(q, qd) qd of the free-floating system (zero "
                                   "momentum)." + std::string(kReduction));
    document_argument(k, "b", "C*(q, qd) qd");
    return reduced_kernel(k, base_twist, "", "b", false);
  }

  KernelContext& c_;
};

}  // namespace

std::unique_ptr<Formulation> recursive_formulation(KernelContext& context) {
  return std::make_unique<RecursiveFormulation>(context);
}

void recursive_dynamics_only(KernelContext& context) { RecursiveFormulation(context).dynamics_only(); }

}  // namespace recoverdyn::codegen
