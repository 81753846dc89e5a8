#include "generator/codegen/kernel_builders.hpp"

#include "generator/codegen/cpp_writer.hpp"
#include "generator/codegen/numeric_blocks.hpp"
#include "generator/codegen/spatial_recursions.hpp"
#include "generator/codegen/straight_line_program.hpp"
#include "generator/symbolic/coordinates.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <fmt/format.h>

#include <memory>
#include <random>
#include <stdexcept>

namespace recoverdyn::codegen {

using namespace GiNaC;
using Kind = KernelArgument::Kind;

namespace {

// Body of a coriolis_matrix kernel: C_ij = sum_k c_ijk qd_k (paper 1 eq. 8), the Christoffel
// symbols from the inertia derivatives that `derivative_helper` (H and dH/dq_k) provides.
std::string coriolis_from_derivatives_body(const std::string& derivative_helper) {
  return "  double H[dof * dof];\n  double dH[dof * dof * dof];\n  double gamma[dof * dof * dof];\n"
         "  " + derivative_helper + "(q, H, dH, p);\n  christoffel_from_derivatives(dH, gamma);\n"
         "  for (int ij = 0; ij < dof * dof; ++ij) {\n"
         "    double t = 0.0;\n"
         "    for (int k = 0; k < dof; ++k) t += gamma[ij * dof + k] * qd[k];\n"
         "    C[ij] = t;\n"
         "  }\n";
}

KernelArgument in(const std::string& name, int rows, int cols, const std::string& doc) {
  return {Kind::input_array, name, rows, cols, doc};
}
KernelArgument out(const std::string& name, int rows, int cols, const std::string& doc) {
  return {Kind::output_array, name, rows, cols, doc};
}
KernelArgument scalar(const std::string& name, const std::string& doc) { return {Kind::scalar, name, 0, 0, doc}; }
KernelArgument parameters() { return {Kind::parameters, "p", 0, 0, ""}; }
KernelArgument threshold() {
  return {Kind::threshold, "singular_threshold", 0, 0,
          "|h_ij| below it times sqrt(|h_ii h_jj|): Status::singular, zeros"};
}

// Lagrangian bias from the generalized momentum p = H qd: b = Hdot qd - dT/dq with
// (Hdot qd)_i = sum_k dp_i/dq_k qd_k and dT/dq_i = 1/2 sum_m qd_m dp_m/dq_i. Equal to
// C(q, qd) qd of paper 1 eq. (1), but shares the derivatives of p instead of summing n^3
// Christoffel symbols. `rates` are the velocity symbols of the columns of H (quasi-velocities
// allowed); only `coordinates` are differentiated along (rows of the dT/dq term: `first_row`...).
struct MomentumDerivatives {
  std::vector<ex> momentum;                   // p = H nu
  std::vector<std::vector<ex>> by_coordinate;  // [i][k] = dp_i/dq_k
};

MomentumDerivatives momentum_derivatives(const matrix& H, const std::vector<ex>& rates,
                                         const std::vector<Coordinate>& coordinates) {
  const unsigned dim = H.rows();
  MomentumDerivatives m;
  for (unsigned i = 0; i < dim; ++i) {
    ex p = 0;
    for (unsigned j = 0; j < dim; ++j) p += H(i, j) * rates[j];
    m.momentum.push_back(p);
  }
  m.by_coordinate.assign(dim, std::vector<ex>(coordinates.size()));
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    CoordinateDifferentiator d(coordinates[k]);
    for (unsigned i = 0; i < dim; ++i) m.by_coordinate[i][k] = d(m.momentum[i]);
  }
  return m;
}

class Builder {
 public:
  Builder(const SymbolicDynamics& d, const GenerateOptions& o) : d_(d), o_(o), n_(static_cast<int>(d.dof())) {
    for (std::size_t k = 0; k < d.coordinates.size(); ++k) {
      const Coordinate& c = d.coordinates[k];
      if (c.trigonometric()) {
        trig_.push_back({c.c, "c_" + identifier(c.name), false});
        trig_.push_back({c.s, "s_" + identifier(c.name), false});
        trig_index_.push_back(static_cast<int>(k));
        trig_index_.push_back(static_cast<int>(k));
      }
      positions_.push_back({c.q, fmt::format("q[{}]", k), false});
      rates_.push_back({c.qd, fmt::format("qd[{}]", k), false});
    }
    for (const auto& name : d.robot->symbol_order)
      parameters_.push_back({d.robot->symbols.at(name), "p." + identifier(name), false});
  }

  RobotKernels build();

 private:
  using Program = std::unique_ptr<StraightLineProgram>;

  std::vector<ProgramInput> inputs(bool with_rates, const std::vector<ProgramInput>& extra = {}) const {
    std::vector<ProgramInput> all = trig_;
    all.insert(all.end(), positions_.begin(), positions_.end());
    if (with_rates) all.insert(all.end(), rates_.begin(), rates_.end());
    all.insert(all.end(), parameters_.begin(), parameters_.end());
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  }
  // One sin/cos per joint angle, only for the ones the programs read.
  std::string trig_preamble(const std::vector<const StraightLineProgram*>& programs, OperationCount& count) const {
    std::string text;
    for (std::size_t t = 0; t < trig_.size(); ++t) {
      bool used = false;
      for (const auto* p : programs) used = used || p->uses(trig_[t].expression);
      if (!used) continue;
      const char* fn = t % 2 == 0 ? "std::cos" : "std::sin";
      text += fmt::format("  const double {} = {}(q[{}]);\n", trig_[t].expression, fn, trig_index_[t]);
      count.function_calls += 1;
    }
    return text;
  }
  // Outputs of a symmetric matrix (upper triangle computed, both triangles written).
  static void symmetric_outputs(std::vector<ProgramOutput>& outs, const matrix& M, const std::string& array,
                                int phase = 0, int offset = 0) {
    const unsigned dim = M.rows();
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j) {
        ProgramOutput o{M(i, j), {fmt::format("{}[{}]", array, offset + static_cast<int>(i * dim + j))}, phase};
        if (i != j) o.targets.push_back(fmt::format("{}[{}]", array, offset + static_cast<int>(j * dim + i)));
        outs.push_back(o);
      }
  }
  static void vector_outputs(std::vector<ProgramOutput>& outs, const std::vector<ex>& v, const std::string& array,
                             int phase = 0) {
    for (std::size_t i = 0; i < v.size(); ++i) outs.push_back({v[i], {fmt::format("{}[{}]", array, i)}, phase});
  }
  static std::vector<ex> entries(const matrix& M) {
    std::vector<ex> v;
    for (unsigned i = 0; i < M.rows(); ++i)
      for (unsigned j = 0; j < M.cols(); ++j) v.push_back(M(i, j));
    return v;
  }

  // A kernel whose body is one straight-line program (phase 0 only).
  KernelSpec tape_kernel(const std::string& name, const std::string& doc, std::vector<KernelArgument> args,
                         bool with_rates, const std::vector<ProgramOutput>& outs, const std::string& return_type = "void",
                         const std::string& epilogue = "", const Bindings& bindings = {},
                         const std::vector<ProgramInput>& extra = {}) {
    StraightLineProgram program(inputs(with_rates, extra), outs, "t", bindings);
    KernelSpec k;
    k.name = name;
    k.doc = doc;
    k.args = std::move(args);
    k.return_type = return_type;
    k.count = program.count();
    k.body = trig_preamble({&program}, k.count) + program.emit(0) + epilogue;
    return k;
  }

  // Generalized forces besides inertia and bias: gravity, springs, dampers.
  std::vector<ex> extra_forces() const {
    std::vector<ex> f(n_, ex(0));
    for (int i = 0; i < n_; ++i) {
      if (has_gravity_) f[i] += (*d_.gravity)(i, 0);
      if (d_.spring_force) f[i] += (*d_.spring_force)(i, 0) + (*d_.damping_force)(i, 0);
    }
    return f;
  }
  bool has_extra_forces() const { return has_gravity_ || d_.spring_force.has_value(); }
  // Code that adds gravity/spring/damping forces into `h` (dof) via their kernels.
  std::string add_extra_forces(const std::string& h, OperationCount& count) const {
    if (!has_extra_forces()) return "";
    std::string text = "  double f[dof];\n";
    if (has_gravity_) {
      text += fmt::format("  gravity(q, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
      count += find("gravity").count;
      count.additions += n_;
    }
    if (d_.spring_force) {
      text += fmt::format("  spring_force(q, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
      text += fmt::format("  damping_force(qd, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
      count += find("spring_force").count + find("damping_force").count;
      count.additions += 2 * n_;
    }
    return text;
  }
  const KernelSpec& find(const std::string& name) const {
    for (const auto& k : result_.kernels)
      if (k.name == name) return k;
    for (const auto& k : result_.helpers)
      if (k.name == name) return k;
    throw std::logic_error("codegen: kernel " + name + " not built yet");
  }

  // H (or the full floating-base H) and its derivatives along every coordinate, by forward-mode
  // differentiation through the composite-rigid-body bindings: dH[k] at offset k * dim * dim.
  void inertia_with_derivatives(const std::vector<ex>& base_twist, const std::string& H, const std::string& dH,
                                std::vector<ProgramOutput>& outs, Bindings& bindings) const {
    SpatialRecursions crba(d_.kinematics, base_twist);
    matrix M = crba.inertia();
    bindings = crba.bindings();
    const unsigned dim = M.rows();
    symmetric_outputs(outs, M, H);
    std::vector<ex> upper;
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j) upper.push_back(M(i, j));
    const Bindings original = bindings;
    for (int k = 0; k < n_; ++k) {
      DifferentiatedBindings dk = differentiate_bindings(original, upper, d_.coordinates[k], fmt::format("d{}", k));
      bindings.insert(bindings.end(), dk.bindings.begin(), dk.bindings.end());
      matrix D(dim, dim);
      std::size_t at = 0;
      for (unsigned i = 0; i < dim; ++i)
        for (unsigned j = i; j < dim; ++j) D(i, j) = D(j, i) = dk.outputs[at++];
      symmetric_outputs(outs, D, dH, 0, k * static_cast<int>(dim * dim));
    }
  }

  // Free-floating kernel body from SpatialRecursions::reduced_dynamics (closed-form base
  // elimination through the system CM, one straight-line program): H* into `inertia_array`
  // and/or H* qdd + C* qd (qdd = 0 unless `with_accelerations`) into `force_array`, then the
  // definiteness check of H_bb, which zeroes them when it fails.
  KernelSpec reduced_kernel(const std::string& name, const std::string& doc, std::vector<KernelArgument> args,
                            const std::vector<ex>& base_twist, const std::string& inertia_array,
                            const std::string& force_array, bool with_accelerations);
  KernelSpec reduced_mass_matrix_kernel(const std::vector<ex>& base_twist);
  KernelSpec reduced_bias_kernel(const std::vector<ex>& base_twist);
  KernelSpec recursive_mass_matrix_kernel();
  KernelSpec recursive_bias_kernel();
  std::vector<ex> base_twist_symbols(int base_dim, std::vector<ProgramInput>* inputs = nullptr) const {
    std::vector<ex> nu;
    for (int r = 0; r < base_dim; ++r) {
      symbol s(fmt::format("nu_b{}", r));
      if (inputs) inputs->push_back({s, fmt::format("nu[{}]", r), true});
      nu.push_back(s);
    }
    return nu;
  }

 public:
  RobotKernels build_dynamics_only();

 private:
  std::vector<ex> generic_bias() const;
  void build_generic_dynamics();
  void build_drive_inverse_dynamics(const std::vector<ex>& base_acceleration,
                                    const std::vector<ProgramInput>& accelerations, const std::vector<ex>& qdd);
  void build_free_floating_dynamics();
  void build_common();
  void build_failure_recovery();
  KernelSpec base_cm_kernel();

  std::vector<ex> rate_symbols() const {
    std::vector<ex> r;
    for (const auto& c : d_.coordinates) r.push_back(c.qd);
    return r;
  }
  std::vector<ex> zeros() const { return std::vector<ex>(n_, ex(0)); }

  const SymbolicDynamics& d_;
  GenerateOptions o_;
  int n_;
  bool fast_ = false;  // O(n) spatial recursions (CRBA / RNEA) instead of the Lagrangian DAGs
  bool has_gravity_ = false;
  std::vector<ProgramInput> trig_, positions_, rates_, parameters_;
  std::vector<int> trig_index_;
  RobotKernels result_;
};

std::vector<ex> Builder::generic_bias() const {
  if (d_.quasi_velocity_base) return entries(d_.velocity.bias);  // Euler-Poincare terms included
  std::vector<ex> rates;
  for (const auto& c : d_.coordinates) rates.push_back(c.qd);
  MomentumDerivatives m = momentum_derivatives(d_.inertia, rates, d_.coordinates);
  std::vector<ex> b(n_);
  for (int i = 0; i < n_; ++i) {
    ex hdot_qd = 0, dT = 0;
    for (int k = 0; k < n_; ++k) hdot_qd += m.by_coordinate[i][k] * rates[k];
    for (int mm = 0; mm < n_; ++mm) dT += rates[mm] * m.by_coordinate[mm][i];
    b[i] = hdot_qd - dT / 2;
  }
  return b;
}

KernelSpec Builder::reduced_kernel(const std::string& name, const std::string& doc, std::vector<KernelArgument> args,
                                   const std::vector<ex>& base_twist, const std::string& inertia_array,
                                   const std::string& force_array, bool with_accelerations) {
  SpatialRecursions recursions(d_.kinematics, base_twist);
  std::vector<ProgramInput> accelerations;
  std::vector<ex> qdd;
  if (with_accelerations)
    for (int i = 0; i < n_; ++i) {
      symbol a(fmt::format("qdd{}", i));
      accelerations.push_back({a, fmt::format("qdd[{}]", i), false});
      qdd.push_back(a);
    }
  const bool forces = !force_array.empty();
  SpatialRecursions::ReducedDynamics reduced =
      recursions.reduced_dynamics(!inertia_array.empty(), forces ? rate_symbols() : std::vector<ex>{}, qdd);
  std::vector<ProgramOutput> outs;
  if (!inertia_array.empty()) symmetric_outputs(outs, reduced.inertia, inertia_array);
  if (forces) vector_outputs(outs, reduced.forces, force_array);
  vector_outputs(outs, reduced.definiteness, "definiteness");
  StraightLineProgram program(inputs(forces, accelerations), outs, "t", recursions.bindings());
  KernelSpec k;
  k.name = name;
  k.doc = doc;
  k.args = std::move(args);
  k.count = program.count() + base_definite_count(result_.base_dim);
  k.body = fmt::format("  double definiteness[{}];\n", reduced.definiteness.size()) +
           trig_preamble({&program}, k.count) + program.emit(0) + "  if (!base_definite(definiteness)) {\n";
  if (!inertia_array.empty()) k.body += fmt::format("    for (int i = 0; i < dof * dof; ++i) {}[i] = 0.0;\n", inertia_array);
  if (forces) k.body += fmt::format("    for (int i = 0; i < dof; ++i) {}[i] = 0.0;\n", force_array);
  k.body += "  }\n";
  return k;
}

const char* kH = "joint-space inertia H(q), symmetric";

KernelSpec Builder::recursive_mass_matrix_kernel() {
  SpatialRecursions crba(d_.kinematics);
  std::vector<ProgramOutput> outs;
  symmetric_outputs(outs, crba.inertia(), "H");
  return tape_kernel("mass_matrix",
                     "Inertia matrix H(q) of H qdd + C qd (+ g) = tau (paper 1 eq. 1). Composite rigid body algorithm.",
                     {in("q", n_, 1, "coordinates"), out("H", n_, n_, kH), parameters()}, false, outs, "void", "",
                     crba.bindings());
}

KernelSpec Builder::recursive_bias_kernel() {
  SpatialRecursions rnea(d_.kinematics);
  std::vector<ProgramOutput> outs;
  vector_outputs(outs, rnea.newton_euler(rate_symbols(), zeros()), "b");
  return tape_kernel(
      "bias", "Velocity-product vector b = C(q, qd) qd (paper 1 eq. 1). Recursive Newton-Euler with zero accelerations.",
      {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("b", n_, 1, "C(q, qd) qd"), parameters()}, true,
      outs, "void", "", rnea.bindings());
}

KernelSpec Builder::reduced_mass_matrix_kernel(const std::vector<ex>& base_twist) {
  return reduced_kernel(
      "mass_matrix",
      "Joint-space inertia of the free-floating system H* = H_qq - H_bq^T H_bb^-1 H_bq (zero momentum, paper 1 "
      "eqs. A2-A4): composite rigid body algorithm, H_bb = the root composite, eliminated in closed form through "
      "the system CM (H*_ij = h_ij - f_i . f_j / M - n~_i^T I_cm^-1 n~_j).",
      {in("q", n_, 1, "coordinates"), out("H", n_, n_, kH), parameters()}, base_twist, "H", "", false);
}

const char* kReduction =
    " Closed-form base elimination through the system CM: nu_b = -H_bb^-1 H_bq qd (zero momentum), one "
    "Newton-Euler pass at nu_b, the base acceleration a_b = -H_bb^-1 w_0 that cancels the base wrench w_0, "
    "tau = tau_q + H_bq^T a_b.";

KernelSpec Builder::reduced_bias_kernel(const std::vector<ex>& base_twist) {
  return reduced_kernel(
      "bias", "Velocity-product vector b* = C*(q, qd) qd of the free-floating system (zero momentum)." + std::string(kReduction),
      {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("b", n_, 1, "C*(q, qd) qd"), parameters()},
      base_twist, "", "b", false);
}

RobotKernels Builder::build_dynamics_only() {
  result_.free_floating = d_.robot->base.mode == BaseMode::free_floating;
  fast_ = true;
  result_.notes.push_back("Generated with --kernels dynamics: mass_matrix and bias only.");
  if (!result_.free_floating) {
    result_.kernels.push_back(recursive_mass_matrix_kernel());
    result_.kernels.push_back(recursive_bias_kernel());
    return result_;
  }
  result_.base_dim = d_.kinematics.geometry == Geometry::planar ? 3 : 6;
  result_.support_sources.push_back(base_definite_source());
  const std::vector<ex> base_twist = base_twist_symbols(result_.base_dim);
  result_.kernels.push_back(reduced_mass_matrix_kernel(base_twist));
  result_.kernels.push_back(reduced_bias_kernel(base_twist));
  return result_;
}

void Builder::build_generic_dynamics() {
  std::vector<ProgramOutput> outs;
  std::vector<ex> bias;
  if (fast_) {
    result_.kernels.push_back(recursive_mass_matrix_kernel());
    result_.kernels.push_back(recursive_bias_kernel());
  } else {
    symmetric_outputs(outs, d_.inertia, "H");
    result_.kernels.push_back(tape_kernel("mass_matrix", "Inertia matrix H(q) of H qdd + C qd (+ g) = tau (paper 1 eq. 1).",
                                          {in("q", n_, 1, "coordinates"), out("H", n_, n_, kH), parameters()}, false,
                                          outs));
    bias = generic_bias();
    outs.clear();
    vector_outputs(outs, bias, "b");
    result_.kernels.push_back(tape_kernel(
        "bias", "Velocity-product vector b = C(q, qd) qd (paper 1 eq. 1).",
        {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("b", n_, 1, "C(q, qd) qd"), parameters()}, true,
        outs));
  }

  if (fast_) {
    std::vector<ProgramOutput> douts;
    Bindings bindings;
    inertia_with_derivatives({}, "H", "dH", douts, bindings);
    StraightLineProgram program(inputs(false), douts, "t", bindings);
    KernelSpec helper;
    helper.name = "inertia_derivatives";
    helper.is_public = false;
    helper.doc = "H and dH/dq_k for every k (at dH[k * dof * dof]), forward-mode through the composite rigid body "
                 "algorithm.";
    helper.args = {in("q", n_, 1, ""), out("H", n_, n_, ""), out("dH", n_ * n_, n_, ""), parameters()};
    helper.count = program.count();
    helper.body = trig_preamble({&program}, helper.count) + program.emit(0);
    result_.helpers.push_back(helper);
    result_.support_sources.push_back(christoffel_source());
    KernelSpec k;
    k.name = "coriolis_matrix";
    k.doc = "Coriolis matrix C_ij = sum_k c_ijk qd_k from the Christoffel symbols (paper 1 eq. 8), so that dH/dt - 2C "
            "is skew-symmetric.";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("C", n_, n_, "C(q, qd)"), parameters()};
    k.body = coriolis_from_derivatives_body("inertia_derivatives");
    k.count = helper.count + christoffel_from_derivatives_count(n_) + coriolis_from_christoffel_count(n_);
    result_.kernels.push_back(k);
    if (result_.christoffel) {
      KernelSpec g;
      g.name = "christoffel";
      g.doc = "Christoffel symbols of the first kind c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. "
              "8, h_imk), at gamma[(i * dof + j) * dof + k].";
      g.args = {in("q", n_, 1, "coordinates"), out("gamma", n_ * n_, n_, "c_ijk"), parameters()};
      g.body = "  double H[dof * dof];\n  double dH[dof * dof * dof];\n  inertia_derivatives(q, H, dH, p);\n"
               "  christoffel_from_derivatives(dH, gamma);\n";
      g.count = helper.count + christoffel_from_derivatives_count(n_);
      result_.kernels.push_back(g);
    }
  } else {
    outs.clear();
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) outs.push_back({d_.velocity.coriolis(i, j), {fmt::format("C[{}]", i * n_ + j)}, 0});
    result_.kernels.push_back(tape_kernel(
        "coriolis_matrix",
        "Coriolis matrix C_ij = sum_k c_ijk qd_k from the Christoffel symbols (paper 1 eq. 8), so that "
        "dH/dt - 2C is skew-symmetric" +
            std::string(d_.quasi_velocity_base ? " (base rows include the Euler-Poincare terms)." : "."),
        {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("C", n_, n_, "C(q, qd)"), parameters()}, true,
        outs));

    if (result_.christoffel) {
      outs.clear();
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j)
          for (int k = j; k < n_; ++k) {
            ProgramOutput o{d_.velocity.christoffel[i][j][k], {fmt::format("gamma[{}]", (i * n_ + j) * n_ + k)}, 0};
            if (k != j) o.targets.push_back(fmt::format("gamma[{}]", (i * n_ + k) * n_ + j));
            outs.push_back(o);
          }
      result_.kernels.push_back(tape_kernel(
          "christoffel",
          "Christoffel symbols of the first kind c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. 8, "
          "h_imk), at gamma[(i * dof + j) * dof + k].",
          {in("q", n_, 1, "coordinates"), out("gamma", n_ * n_, n_, "c_ijk"), parameters()}, false, outs));
    }
  }

  // Shared by forward/inverse dynamics and the failure-recovery kernels.
  {
    SpatialRecursions both_recursions(d_.kinematics);
    outs.clear();
    symmetric_outputs(outs, fast_ ? both_recursions.inertia() : d_.inertia, "H");
    vector_outputs(outs, fast_ ? both_recursions.newton_euler(rate_symbols(), zeros()) : bias, "b");
    KernelSpec both = tape_kernel(
        "inertia_and_bias", "H(q) and b = C(q, qd) qd from one program (shared subexpressions).",
        {in("q", n_, 1, ""), in("qd", n_, 1, ""), out("H", n_, n_, ""), out("b", n_, 1, ""), parameters()}, true,
        outs, "void", "", fast_ ? both_recursions.bindings() : Bindings{});
    both.is_public = false;
    result_.helpers.push_back(both);
  }
  {
    SpatialRecursions energy(d_.kinematics);
    ex T = d_.kinetic_energy;
    if (fast_) {
      energy.use_spatial_form();
      energy.newton_euler(rate_symbols(), zeros());
      T = energy.kinetic_energy();
    }
    outs.clear();
    outs.push_back({T, {"energy"}, 0});
    result_.kernels.push_back(tape_kernel("kinetic_energy", "Kinetic energy T = 1/2 qd^T H(q) qd.",
                                          {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), parameters()},
                                          true, outs, "double", "  return energy;\n",
                                          fast_ ? energy.bindings() : Bindings{}));
  }
  // `energy` is a local: declare it in front of the assignments.
  auto& ke = result_.kernels.back();
  ke.body = "  double energy = 0.0;\n" + ke.body;

  SpatialRecursions crba(d_.kinematics);
  const matrix H = fast_ ? crba.inertia() : d_.inertia;
  outs.clear();
  for (int i = 0; i < n_; ++i) {
    ex pi = 0;
    for (int j = 0; j < n_; ++j) pi += H(i, j) * d_.coordinates[j].qd;
    outs.push_back({pi, {fmt::format("momentum_vector[{}]", i)}, 0});
  }
  result_.kernels.push_back(tape_kernel("momentum", "Generalized momentum dT/dqd = H(q) qd.",
                                        {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"),
                                         out("momentum_vector", n_, 1, "H qd"), parameters()},
                                        true, outs, "void", "", fast_ ? crba.bindings() : Bindings{}));
}

void Builder::build_free_floating_dynamics() {
  const MassMatrixBlocks& blocks = d_.full_blocks;
  const int nb = blocks.linear_dim + blocks.angular_dim;
  const int full = nb + n_;
  const bool planar = d_.kinematics.geometry == Geometry::planar;
  result_.base_dim = nb;
  const matrix& Hf = blocks.full;
  std::vector<ProgramInput> twist;
  std::vector<ex> nu;
  for (int r = 0; r < nb; ++r) {
    symbol s(fmt::format("nu_b{}", r));
    twist.push_back({s, fmt::format("nu[{}]", r), true});
    nu.push_back(s);
  }
  std::vector<ex> base_twist(nu.begin(), nu.end());

  std::vector<ProgramOutput> outs;
  SpatialRecursions crba(d_.kinematics, base_twist);
  symmetric_outputs(outs, fast_ ? crba.inertia() : Hf, "Hf");
  result_.kernels.push_back(tape_kernel(
      "full_mass_matrix",
      std::string("Floating-base inertia before the base is eliminated: base twist first (") +
          (planar ? "vx, vy, w" : "v(3), w(3)") +
          "; base-CM velocity and base angular velocity in the base frame), then the joints.",
      {in("q", n_, 1, "coordinates"), out("Hf", full, full, "full inertia, symmetric"), parameters()}, false, outs,
      "void", "", fast_ ? crba.bindings() : Bindings{}));
  const OperationCount full_count = result_.kernels.back().count;

  if (fast_) {
    result_.kernels.push_back(reduced_mass_matrix_kernel(base_twist));
  } else {
    KernelSpec k;
    k.name = "mass_matrix";
    k.doc = "Joint-space inertia of the free-floating system H* = H_qq - H_bq^T H_bb^-1 H_bq (zero momentum, "
            "paper 1 eqs. A2-A4), by the Schur complement of the emitted full inertia.";
    k.args = {in("q", n_, 1, "coordinates"), out("H", n_, n_, kH), parameters()};
    k.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  full_mass_matrix(q, Hf, p);\n"
             "  eliminate_base(Hf, X, H);\n";
    k.count = full_count + eliminate_base_count(nb, n_);
    result_.kernels.push_back(k);
  }

  if (fast_) {
    const std::string reduction = kReduction;
    result_.helpers.push_back(reduced_kernel(
        "inertia_and_bias", "H* and b* = C* qd from one program (shared subexpressions)." + reduction,
        {in("q", n_, 1, ""), in("qd", n_, 1, ""), out("H", n_, n_, ""), out("b", n_, 1, ""), parameters()}, base_twist,
        "H", "b", false));
    result_.helpers.back().is_public = false;
    if (!has_extra_forces()) {
      result_.helpers.push_back(reduced_kernel(
          "free_floating_inverse_dynamics", "tau = H* qdd + C* qd." + reduction,
          {in("q", n_, 1, ""), in("qd", n_, 1, ""), in("qdd", n_, 1, ""), out("tau", n_, 1, ""), parameters()},
          base_twist, "", "tau", true));
      result_.helpers.back().is_public = false;
    }
    result_.kernels.push_back(reduced_bias_kernel(base_twist));
  } else {
    // Lagrangian path (no spatial recursions): the full inertia and bias, eliminated numerically.
    std::vector<ex> c(full);
    {
      // Full bias in quasi-velocity form nu = (nu_b, qd): c = Hdot nu - dT/dq (joint rows) plus the
      // Euler-Poincare terms of the base rows (force w x p_v, torque w x p_w + v x p_v, p = Hf nu).
      for (int j = 0; j < n_; ++j) nu.push_back(d_.coordinates[j].qd);
      MomentumDerivatives m = momentum_derivatives(Hf, nu, d_.coordinates);
      for (int i = 0; i < full; ++i) {
        ex hdot_nu = 0;
        for (int k = 0; k < n_; ++k) hdot_nu += m.by_coordinate[i][k] * d_.coordinates[k].qd;
        c[i] = hdot_nu;
      }
      for (int k = 0; k < n_; ++k) {
        ex dT = 0;
        for (int i = 0; i < full; ++i) dT += nu[i] * m.by_coordinate[i][k];
        c[nb + k] -= dT / 2;
      }
      const std::vector<ex>& p = m.momentum;
      if (planar) {  // nu_b = (vx, vy, w)
        c[0] += -nu[2] * p[1];
        c[1] += nu[2] * p[0];
        c[2] += nu[0] * p[1] - nu[1] * p[0];
      } else {  // nu_b = (v, w)
        auto cross = [](const ex a[3], const ex b[3], int r) {
          return a[(r + 1) % 3] * b[(r + 2) % 3] - a[(r + 2) % 3] * b[(r + 1) % 3];
        };
        const ex v[3] = {nu[0], nu[1], nu[2]}, w[3] = {nu[3], nu[4], nu[5]};
        const ex pv[3] = {p[0], p[1], p[2]}, pw[3] = {p[3], p[4], p[5]};
        for (int r = 0; r < 3; ++r) {
          c[r] += cross(w, pv, r);
          c[3 + r] += cross(w, pw, r) + cross(v, pv, r);
        }
      }
    }
    outs.clear();
    symmetric_outputs(outs, Hf, "Hf", 0);
    vector_outputs(outs, c, "c", 1);
    {
      StraightLineProgram program(inputs(true, twist), outs, "t");
      KernelSpec k;
      k.name = "inertia_and_bias";
      k.is_public = false;
      k.doc = "H* and b* = c_q - X^T c_b: the full bias c (quasi-velocity form with the Euler-Poincare terms) "
              "at the momentum-conserving base twist nu_b = -X qd, X = H_bb^-1 H_bq, reduced like H.";
      k.args = {in("q", n_, 1, ""), in("qd", n_, 1, ""), out("H", n_, n_, ""), out("b", n_, 1, ""), parameters()};
      k.count = program.count();
      std::string pre = trig_preamble({&program}, k.count);
      k.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  double nu[base_dim];\n"
               "  double c[full_dim];\n" +
               pre + program.emit(0) +
               "  eliminate_base(Hf, X, H);\n"
               "  for (int r = 0; r < base_dim; ++r) {\n"
               "    double v = 0.0;\n"
               "    for (int j = 0; j < dof; ++j) v -= X[r * dof + j] * qd[j];\n"
               "    nu[r] = v;\n"
               "  }\n" +
               program.emit(1) +
               "  for (int j = 0; j < dof; ++j) {\n"
               "    double t = c[base_dim + j];\n"
               "    for (int r = 0; r < base_dim; ++r) t -= X[r * dof + j] * c[r];\n"
               "    b[j] = t;\n"
               "  }\n";
      k.count += eliminate_base_count(nb, n_) + matrix_vector_count(nb, n_) + matrix_vector_count(n_, nb);
      result_.helpers.push_back(k);
    }
    {
      KernelSpec k;
      k.name = "bias";
      k.doc = "Velocity-product vector b* = C*(q, qd) qd of the free-floating system (zero momentum).";
      k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("b", n_, 1, "C*(q, qd) qd"), parameters()};
      k.body = "  double H[dof * dof];\n  inertia_and_bias(q, qd, H, b, p);\n";
      k.count = find("inertia_and_bias").count;
      result_.kernels.push_back(k);
    }
  }

  // Inertia derivatives: dHf/dq_k symbolically, dH*/dq_k numerically (numeric_blocks).
  outs.clear();
  Bindings derivative_bindings;
  if (fast_) {
    inertia_with_derivatives(base_twist, "Hf", "dHf", outs, derivative_bindings);
  } else {
    symmetric_outputs(outs, Hf, "Hf");
    for (int k = 0; k < n_; ++k) {
      CoordinateDifferentiator diff(d_.coordinates[k]);
      matrix dH(full, full);
      for (int i = 0; i < full; ++i)
        for (int j = i; j < full; ++j) dH(i, j) = dH(j, i) = diff(Hf(i, j));
      symmetric_outputs(outs, dH, "dHf", 0, k * full * full);
    }
  }
  {
    StraightLineProgram program(inputs(false), outs, "t", derivative_bindings);
    KernelSpec k;
    k.name = "reduced_inertia_derivatives";
    k.is_public = false;
    k.doc = "H* and dH*/dq_k for every k (at dH[k * dof * dof]).";
    k.args = {in("q", n_, 1, ""), out("H", n_, n_, ""), out("dH", n_ * n_, n_, ""), parameters()};
    k.count = program.count();
    std::string pre = trig_preamble({&program}, k.count);
    k.body = "  double Hf[full_dim * full_dim];\n  double dHf[dof * full_dim * full_dim];\n  double X[base_dim * dof];\n" +
             pre + program.emit(0) +
             "  eliminate_base(Hf, X, H);\n"
             "  for (int k = 0; k < dof; ++k)\n"
             "    reduced_inertia_derivative(dHf + k * full_dim * full_dim, X, dH + k * dof * dof);\n";
    k.count += eliminate_base_count(nb, n_);
    for (int i = 0; i < n_; ++i) k.count += reduced_inertia_derivative_count(nb, n_);
    result_.helpers.push_back(k);
  }
  const OperationCount derivative_count = find("reduced_inertia_derivatives").count;
  {
    KernelSpec k;
    k.name = "coriolis_matrix";
    k.doc = "Coriolis matrix of the free-floating system, C*_ij = sum_k c*_ijk qd_k with the Christoffel symbols of "
            "H* (paper 1 eq. 8), so that dH*/dt - 2C* is skew-symmetric and C* qd = b*.";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("C", n_, n_, "C*(q, qd)"), parameters()};
    k.body = coriolis_from_derivatives_body("reduced_inertia_derivatives");
    k.count = derivative_count + christoffel_from_derivatives_count(n_) + coriolis_from_christoffel_count(n_);
    result_.kernels.push_back(k);
  }
  if (result_.christoffel) {
    KernelSpec k;
    k.name = "christoffel";
    k.doc = "Christoffel symbols of H*: c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. 8), at "
            "gamma[(i * dof + j) * dof + k].";
    k.args = {in("q", n_, 1, "coordinates"), out("gamma", n_ * n_, n_, "c_ijk"), parameters()};
    k.body = "  double H[dof * dof];\n  double dH[dof * dof * dof];\n  reduced_inertia_derivatives(q, H, dH, p);\n"
             "  christoffel_from_derivatives(dH, gamma);\n";
    k.count = derivative_count + christoffel_from_derivatives_count(n_);
    result_.kernels.push_back(k);
  }
  const OperationCount mass_count = find("mass_matrix").count;
  {
    KernelSpec k;
    k.name = "kinetic_energy";
    k.doc = "Kinetic energy T = 1/2 qd^T H*(q) qd (zero momentum).";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), parameters()};
    k.return_type = "double";
    k.body = "  double H[dof * dof];\n  mass_matrix(q, H, p);\n  double energy = 0.0;\n"
             "  for (int i = 0; i < dof; ++i)\n    for (int j = 0; j < dof; ++j) energy += qd[i] * H[i * dof + j] * qd[j];\n"
             "  return 0.5 * energy;\n";
    k.count = mass_count + matrix_vector_count(n_, 2 * n_);
    result_.kernels.push_back(k);
  }
  {
    KernelSpec k;
    k.name = "momentum";
    k.doc = "Generalized momentum dT/dqd = H*(q) qd.";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("momentum_vector", n_, 1, "H* qd"), parameters()};
    k.body = "  double H[dof * dof];\n  mass_matrix(q, H, p);\n"
             "  for (int i = 0; i < dof; ++i) {\n    double t = 0.0;\n"
             "    for (int j = 0; j < dof; ++j) t += H[i * dof + j] * qd[j];\n    momentum_vector[i] = t;\n  }\n";
    k.count = mass_count + matrix_vector_count(n_, n_);
    result_.kernels.push_back(k);
  }
  const int lin = blocks.linear_dim, ang = blocks.angular_dim;
  {
    KernelSpec k;
    k.name = "base_velocity";
    k.doc = "Base twist from momentum conservation (zero momentum): nu_b = -H_bb^-1 H_bq qd; omega0 is the base "
            "angular velocity, v0 the base-CM velocity, both in the base frame.";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("omega0", ang, 1, "base angular velocity"),
              out("v0", lin, 1, "base CM velocity"), parameters()};
    k.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  double H[dof * dof];\n"
             "  full_mass_matrix(q, Hf, p);\n  eliminate_base(Hf, X, H);\n"
             "  for (int r = 0; r < base_dim; ++r) {\n    double v = 0.0;\n"
             "    for (int j = 0; j < dof; ++j) v -= X[r * dof + j] * qd[j];\n" +
             fmt::format("    if (r < {0}) v0[r] = v; else omega0[r - {0}] = v;\n", lin) + "  }\n";
    k.count = full_count + eliminate_base_count(nb, n_) + matrix_vector_count(nb, n_);
    result_.kernels.push_back(k);
  }
  {
    // v_ee = v0 + w0 x r_ee + J qd = J qd + B nu_b, B = [1, -[r_ee]x] (planar: rows of z w0 x r).
    const matrix& J = d_.kinematics.end_effector_jacobian;
    const matrix& r = d_.end_effector;
    matrix B(3, nb);
    if (planar) {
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
    outs.clear();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < n_; ++j) outs.push_back({J(i, j), {fmt::format("J[{}]", i * n_ + j)}, 0});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < nb; ++j) outs.push_back({B(i, j), {fmt::format("B[{}]", i * nb + j)}, 0});
    StraightLineProgram program(inputs(false), outs);
    KernelSpec k;
    k.name = "generalized_jacobian";
    k.doc = "Generalized Jacobian of the free-floating system: end-effector velocity (base-frame components, "
            "inertial) per joint rate at zero momentum, J* = J + [1, -[r_ee]x] (-H_bb^-1 H_bq).";
    k.args = {in("q", n_, 1, "coordinates"), out("J", 3, n_, "J*"), parameters()};
    k.count = program.count();
    std::string pre = trig_preamble({&program}, k.count);
    k.body = "  double B[3 * base_dim];\n  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n"
             "  double H[dof * dof];\n" +
             pre + program.emit(0) +
             "  full_mass_matrix(q, Hf, p);\n  eliminate_base(Hf, X, H);\n"
             "  for (int i = 0; i < 3; ++i)\n    for (int j = 0; j < dof; ++j) {\n      double t = J[i * dof + j];\n"
             "      for (int r = 0; r < base_dim; ++r) t -= B[i * base_dim + r] * X[r * dof + j];\n"
             "      J[i * dof + j] = t;\n    }\n";
    k.count += full_count + eliminate_base_count(nb, n_) + matrix_vector_count(3 * n_, nb);
    result_.kernels.push_back(k);
  }
  result_.kernels.push_back(base_cm_kernel());
}

KernelSpec Builder::base_cm_kernel() {
  ex mass_moment[3] = {0, 0, 0};
  for (std::size_t b = 1; b < d_.kinematics.bodies.size(); ++b)
    for (int i = 0; i < 3; ++i) mass_moment[i] += d_.kinematics.bodies[b].mass * d_.kinematics.bodies[b].com(i, 0);
  for (const auto& rotor : d_.kinematics.rotors)
    for (int i = 0; i < 3; ++i) mass_moment[i] += rotor.mass * rotor.com(i, 0);
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < 3; ++i) outs.push_back({-mass_moment[i] / d_.kinematics.total_mass, {fmt::format("r[{}]", i)}, 0});
  return tape_kernel(
      "base_cm_from_system_cm",
      "Base CM relative to the system CM, base frame: -(sum_k m_k com_k) / M (the base CM is the base-frame origin).",
      {in("q", n_, 1, "coordinates"), out("r", 3, 1, "position"), parameters()}, false, outs);
}

void Builder::build_common() {
  // Gravity and the flexible-joint forces first: the dynamics kernels call them.
  if (has_gravity_) {
    std::vector<ProgramOutput> outs;
    vector_outputs(outs, entries(*d_.gravity), "g");
    result_.kernels.push_back(tape_kernel("gravity", "Gravity vector g(q) = dV/dq.",
                                          {in("q", n_, 1, "coordinates"), out("g", n_, 1, "g(q)"), parameters()},
                                          false, outs));
  }
  if (has_gravity_ || d_.spring_force) {
    std::vector<ProgramOutput> outs{{d_.potential_energy, {"energy"}, 0}};
    KernelSpec k = tape_kernel("potential_energy", "Potential energy V(q) (gravity and joint springs, paper 2 eq. 16a).",
                               {in("q", n_, 1, "coordinates"), parameters()}, false, outs, "double",
                               "  return energy;\n");
    k.body = "  double energy = 0.0;\n" + k.body;
    result_.kernels.push_back(k);
  }
  if (d_.spring_force) {
    std::vector<ProgramOutput> outs;
    vector_outputs(outs, entries(*d_.spring_force), "f");
    result_.kernels.push_back(tape_kernel(
        "spring_force", "Joint-spring forces dV_el/dq, V_el = 1/2 (theta_m - q)^T K (theta_m - q) (paper 2 eq. 16a).",
        {in("q", n_, 1, "coordinates"), out("f", n_, 1, "generalized force"), parameters()}, false, outs));
    outs.clear();
    vector_outputs(outs, entries(*d_.damping_force), "f");
    std::vector<ProgramInput> rate_inputs = rates_;
    rate_inputs.insert(rate_inputs.end(), parameters_.begin(), parameters_.end());
    StraightLineProgram program(rate_inputs, outs);
    KernelSpec k;
    k.name = "damping_force";
    k.doc = "Joint-damper forces dD/dqd, D = 1/2 (theta_m_dot - qd)^T B (theta_m_dot - qd) (paper 2 eq. 16b).";
    k.args = {in("qd", n_, 1, "rates"), out("f", n_, 1, "generalized force"), parameters()};
    k.count = program.count();
    k.body = program.emit(0);
    result_.kernels.push_back(k);
    std::string inputs_doc;
    const matrix& input = *d_.motor_input;
    outs.clear();
    for (unsigned i = 0; i < input.rows(); ++i)
      for (unsigned j = 0; j < input.cols(); ++j)
        outs.push_back({input(i, j), {fmt::format("N[{}]", i * input.cols() + j)}, 0});
    result_.kernels.push_back(tape_kernel(
        "motor_input", "Generalized force per motor torque (paper 2 eq. 19c): Q = N tau_motor.",
        {out("N", static_cast<int>(input.rows()), static_cast<int>(input.cols()), "input matrix"), parameters()},
        false, outs));
  }
}

void Builder::build_failure_recovery() {
  result_.failure_pairs = coupled_pairs(d_);
  if (result_.failure_pairs.empty()) return;
  result_.support_sources.push_back(failure_recovery_source());
  OperationCount dynamics = find("inertia_and_bias").count;
  std::string dynamics_call = "  double H[dof * dof];\n  double h[dof];\n  inertia_and_bias(q, qd, H, h, p);\n";
  OperationCount extra;
  std::string extra_text = add_extra_forces("h", extra);
  const int m = n_ - 1;
  for (const FailurePair& pair : result_.failure_pairs) {
    std::string suffix = fmt::format("failed_{}_sacrificed_{}", identifier(pair.failed_name), identifier(pair.sacrificed_name));
    std::string z_names;
    for (int k = 0; k < n_; ++k)
      if (k != pair.sacrificed) z_names += (z_names.empty() ? "" : ", ") + d_.coordinates[k].name;
    std::string rows;
    for (int k = 0; k < n_; ++k)
      if (k != pair.failed) rows += (rows.empty() ? "" : ", ") + d_.coordinates[k].name;
    {
      KernelSpec k;
      k.name = "reduced_dynamics_" + suffix;
      k.return_type = "Status";
      k.doc = fmt::format(
          "Reduced dynamics H~ zdd + C~ = tau~ (paper 1 eqs. 9-11) with joint {0} failed (tau = 0) and {1} "
          "sacrificed: z = ({2}), tau~ = torques of ({3}); H~_rm = h_rm - h_r{1} h_{0}m / h_{0}{1}, "
          "C~_r = h_r - h_r{1} h_{0} / h_{0}{1}, h = C qd + forces. Status::singular (zeros) when |h_{0}{1}| < "
          "singular_threshold sqrt(|h_{0}{0} h_{1}{1}|).",
          pair.failed_name, pair.sacrificed_name, z_names, rows);
      k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), out("H_reduced", m, m, "H~ (not symmetric)"),
                out("C_reduced", m, 1, "C~"), parameters(), threshold()};
      k.body = dynamics_call + extra_text +
               fmt::format("  return reduce_failed_joint({}, {}, H, h, singular_threshold, H_reduced, C_reduced);\n",
                           pair.failed, pair.sacrificed);
      k.count = dynamics + extra;
      k.count.divisions += m;
      k.count.multiplications += m * m + m + 2;  // + the relative singular test
      k.count.function_calls += 1;
      k.count.additions += m * m + m;
      result_.kernels.push_back(k);
    }
    {
      KernelSpec k;
      k.name = "failure_recovery_torque_" + suffix;
      k.return_type = "Status";
      k.doc = fmt::format(
          "Failure-recovery computed torque (paper 1 eq. 12) with joint {0} failed and {1} sacrificed: "
          "tau~ = C~ + H~ (Kp (z_des - z) - Kd zdot), z = ({2}); tau[{3}] = 0. Applied to the robot it gives "
          "zdd = Kp (z_des - z) - Kd zdot; q_{0} converges when the inertia does not depend on {0} (eq. 16). "
          "Status::singular and tau = 0 when |h_{0}{1}| < singular_threshold sqrt(|h_{0}{0} h_{1}{1}|).",
          pair.failed_name, pair.sacrificed_name, z_names, pair.failed);
      k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("z_des", m, 1, "set point of z"),
                in("kp", m, 1, "diagonal of Kp"), in("kd", m, 1, "diagonal of Kd"),
                out("tau", n_, 1, "joint torques"), parameters(), threshold()};
      k.body = dynamics_call + extra_text +
               fmt::format("  return failure_recovery_law({}, {}, q, qd, H, h, z_des, kp, kd, singular_threshold, tau);\n",
                           pair.failed, pair.sacrificed);
      k.count = dynamics + extra + failure_recovery_law_count(n_);
      result_.kernels.push_back(k);
    }
    {
      KernelSpec k;
      k.name = fmt::format("pd_failure_recovery_torque_failed_{}_acting_{}", identifier(pair.failed_name),
                           identifier(pair.sacrificed_name));
      k.doc = fmt::format(
          "Simple PD law of paper 1 eq. (23): joint {1} acts on the failed joint {0} through the coupling h_{0}{1}: "
          "tau_{1} = Kp ({0}_des - {0}) - Kd {0}_dot, every other torque 0.",
          pair.failed_name, pair.sacrificed_name);
      k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), scalar("q_failed_des", "set point"),
                scalar("kp", "proportional gain"), scalar("kd", "derivative gain"), out("tau", n_, 1, "joint torques")};
      k.body = fmt::format("  for (int i = 0; i < dof; ++i) tau[i] = 0.0;\n"
                           "  tau[{}] = kp * (q_failed_des - q[{}]) - kd * qd[{}];\n",
                           pair.sacrificed, pair.failed, pair.failed);
      k.count.multiplications = 2;
      k.count.additions = 2;
      result_.kernels.push_back(k);
    }
  }
}

// Khalil's inverse dynamics with the drive and load data of the description (SYMORO's parameter
// set): tau_j = RNEA_j (gravity included, the environment's wrench on each loaded link
// subtracted from that link's force balance) + IA_j qdd_j + FV_j qd_j + FS_j sign(qd_j).
// Emitted only for descriptions that carry such data; the rigid-body kernels (and so the
// KernelTable) keep tau = H qdd + C qd + g, the model of the exact analysis.
void Builder::build_drive_inverse_dynamics(const std::vector<ex>& base_acceleration,
                                           const std::vector<ProgramInput>& accelerations, const std::vector<ex>& qdd) {
  const auto& links = d_.robot->links;
  bool drives = false;
  for (const auto& link : links)
    drives = drives || link.rotor_inertia || link.viscous_friction || link.coulomb_friction || link.external_wrench;
  if (!drives) return;
  std::vector<std::vector<ex>> wrenches(links.size());
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].external_wrench)
      for (const Parameter& w : *links[k].external_wrench) wrenches[k].push_back(w.expr);
  SpatialRecursions rnea(d_.kinematics);
  std::vector<ex> tau = rnea.newton_euler(rate_symbols(), qdd, base_acceleration, wrenches);
  std::vector<ProgramInput> inputs_extra = accelerations;
  for (int i = 0; i < n_ && i < static_cast<int>(links.size()); ++i) {
    const auto& link = links[static_cast<std::size_t>(i)];
    if (link.rotor_inertia) tau[i] += link.rotor_inertia->expr * qdd[i];
    if (link.viscous_friction) tau[i] += link.viscous_friction->expr * d_.coordinates[i].qd;
    if (link.coulomb_friction) {
      // FS_j sign(qd_j) is an input of the straight-line program, selected (not multiplied) by the
      // kernel: FS_j, -FS_j or 0.
      const Parameter& fs = *link.coulomb_friction;
      const std::string value = fs.symbol ? "p." + identifier(*fs.symbol) : fmt::format("{:.17g}", ex_to<numeric>(fs.value.evalf()).to_double());
      symbol coulomb(fmt::format("coulomb{}", i));
      inputs_extra.push_back({coulomb, fmt::format("(qd[{0}] > 0.0 ? {1} : (qd[{0}] < 0.0 ? -{1} : 0.0))", i, value), false});
      tau[i] += coulomb;
    }
  }
  std::vector<ProgramOutput> outs;
  vector_outputs(outs, tau, "tau");
  result_.kernels.push_back(tape_kernel(
      "inverse_dynamics_with_drives",
      "Joint torques with the drive and load data (Khalil's customized Newton-Euler in link frames): "
      "tau = H qdd + C qd + g - J^T w_ext + IA qdd + FV qd + FS sign(qd), w_ext the environment's wrench on a "
      "link (link frame, force then moment).",
      {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("qdd", n_, 1, "accelerations"),
       out("tau", n_, 1, "joint torques"), parameters()},
      true, outs, "void", "", rnea.bindings(), inputs_extra));
}

RobotKernels Builder::build() {
  result_.free_floating = d_.free_floating.has_value();
  result_.flexible = d_.spring_force.has_value();
  if (d_.gravity)
    for (unsigned i = 0; i < d_.gravity->rows(); ++i) has_gravity_ = has_gravity_ || !(*d_.gravity)(i, 0).is_zero();
  result_.has_gravity = has_gravity_;
  fast_ = spatial_recursions_apply(d_.kinematics) && !d_.quasi_velocity_base &&
          (d_.robot->base.mode == BaseMode::fixed || d_.robot->base.mode == BaseMode::free_floating);
  result_.christoffel = o_.christoffel == GenerateOptions::Christoffel::always ||
                        (o_.christoffel == GenerateOptions::Christoffel::automatic && n_ <= 4);
  result_.support_sources.push_back(ldlt_source());
  if (result_.free_floating) {
    result_.support_sources.push_back(free_floating_source());
    result_.support_sources.push_back(christoffel_source());
  }
  build_common();
  if (result_.free_floating)
    build_free_floating_dynamics();
  else
    build_generic_dynamics();

  OperationCount dynamics = find("inertia_and_bias").count, extra;
  std::string extra_text = add_extra_forces("h", extra);
  std::string force_doc = has_extra_forces() ? " (+ g + spring + damping forces)" : "";
  if (fast_ && !result_.free_floating) {
    SpatialRecursions rnea(d_.kinematics);
    std::vector<ProgramInput> accelerations;
    std::vector<ex> qdd;
    for (int i = 0; i < n_; ++i) {
      symbol a(fmt::format("qdd{}", i));
      accelerations.push_back({a, fmt::format("qdd[{}]", i), false});
      qdd.push_back(a);
    }
    // Gravity enters the recursion as the base acceleration -g (fixed base: base frame = world).
    std::vector<ex> base_acceleration;
    if (has_gravity_)
      for (int r = 0; r < 3; ++r) base_acceleration.push_back(-(*d_.robot->gravity)[r].expr);
    std::vector<ex> tau = rnea.newton_euler(rate_symbols(), qdd, base_acceleration);
    if (d_.spring_force)
      for (int i = 0; i < n_; ++i) tau[i] += (*d_.spring_force)(i, 0) + (*d_.damping_force)(i, 0);
    std::vector<ProgramOutput> outs;
    vector_outputs(outs, tau, "tau");
    result_.kernels.push_back(tape_kernel(
        "inverse_dynamics", "Generalized forces tau = H(q) qdd + C(q, qd) qd" + force_doc + ", recursive Newton-Euler" +
                                (has_gravity_ ? " (gravity as the base acceleration -g)." : "."),
        {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("qdd", n_, 1, "accelerations"),
         out("tau", n_, 1, "generalized forces"), parameters()},
        true, outs, "void", "", rnea.bindings(), accelerations));
    build_drive_inverse_dynamics(base_acceleration, accelerations, qdd);
  } else if (fast_ && result_.free_floating && !has_extra_forces()) {
    KernelSpec k;
    k.name = "inverse_dynamics";
    k.doc = "Generalized forces tau = H*(q) qdd + C*(q, qd) qd of the free-floating system (zero momentum).";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("qdd", n_, 1, "accelerations"),
              out("tau", n_, 1, "generalized forces"), parameters()};
    k.body = "  free_floating_inverse_dynamics(q, qd, qdd, tau, p);\n";
    k.count = find("free_floating_inverse_dynamics").count;
    result_.kernels.push_back(k);
  } else {
    KernelSpec k;
    k.name = "inverse_dynamics";
    k.doc = "Generalized forces tau = H(q) qdd + C(q, qd) qd" + force_doc + ".";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("qdd", n_, 1, "accelerations"),
              out("tau", n_, 1, "generalized forces"), parameters()};
    k.body = "  double H[dof * dof];\n  double h[dof];\n  inertia_and_bias(q, qd, H, h, p);\n" + extra_text +
             "  for (int i = 0; i < dof; ++i) {\n    double t = h[i];\n"
             "    for (int j = 0; j < dof; ++j) t += H[i * dof + j] * qdd[j];\n    tau[i] = t;\n  }\n";
    k.count = dynamics + extra + matrix_vector_count(n_, n_);
    result_.kernels.push_back(k);
  }
  {
    KernelSpec k;
    k.name = "forward_dynamics";
    k.return_type = "Status";
    k.doc = "Accelerations qdd = H^-1 (tau - C qd" + std::string(has_extra_forces() ? " - forces" : "") +
            ") by an emitted L D L^T of H (no heap). Status::singular (qdd = 0) when H is not positive definite "
            "numerically.";
    k.args = {in("q", n_, 1, "coordinates"), in("qd", n_, 1, "rates"), in("tau", n_, 1, "generalized forces"),
              out("qdd", n_, 1, "accelerations"), parameters()};
    k.body = "  double H[dof * dof];\n  double h[dof];\n  inertia_and_bias(q, qd, H, h, p);\n" + extra_text +
             "  for (int i = 0; i < dof; ++i) qdd[i] = tau[i] - h[i];\n"
             "  if (!ldlt_factor<dof>(H)) {\n    for (int i = 0; i < dof; ++i) qdd[i] = 0.0;\n"
             "    return Status::singular;\n  }\n  ldlt_solve<dof>(H, qdd);\n  return Status::ok;\n";
    k.count = dynamics + extra + ldlt_factor_count(n_) + ldlt_solve_count(n_);
    k.count.additions += n_;
    result_.kernels.push_back(k);
  }

  // Kinematics.
  const KinematicModel& kin = d_.kinematics;
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < 3; ++i) outs.push_back({d_.end_effector(i, 0), {fmt::format("x[{}]", i)}, 0});
  result_.kernels.push_back(tape_kernel("end_effector",
                                        std::string("End-effector position in the base frame") +
                                            (result_.free_floating ? " (origin at the base CM)." : " (fixed base: world)."),
                                        {in("q", n_, 1, "coordinates"), out("x", 3, 1, "position"), parameters()},
                                        false, outs));
  outs.clear();
  const matrix& J = kin.end_effector_jacobian;
  const int joint_columns = static_cast<int>(J.cols());
  const int first_joint = n_ - static_cast<int>(kin.coordinates().size());  // base coordinates come first
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n_; ++j) {
      int jc = j - first_joint;
      ex e = jc >= 0 && jc < joint_columns ? J(i, jc) : ex(0);
      outs.push_back({e, {fmt::format("J[{}]", i * n_ + j)}, 0});
    }
  result_.kernels.push_back(tape_kernel(
      "end_effector_jacobian", "Linear Jacobian of the end effector, base frame, base at rest (3 x dof).",
      {in("q", n_, 1, "coordinates"), out("J", 3, n_, "dx/dq"), parameters()}, false, outs));
  outs.clear();
  const int links = static_cast<int>(kin.bodies.size()) - 1;
  for (int b = 0; b < links; ++b)
    for (int i = 0; i < 3; ++i)
      outs.push_back({kin.bodies[b + 1].origin(i, 0), {fmt::format("origins[{}]", 3 * b + i)}, 0});
  result_.kernels.push_back(tape_kernel("link_origins", "Origins of the link frames in the base frame (link_count x 3).",
                                        {in("q", n_, 1, "coordinates"), out("origins", links, 3, "positions"),
                                         parameters()},
                                        false, outs));

  if (d_.robot->base.mode == BaseMode::attitude_controlled) result_.kernels.push_back(base_cm_kernel());

  bool all_actuated = true;
  for (const auto& c : d_.coordinates) all_actuated = all_actuated && c.actuated;
  if (!result_.flexible && all_actuated && n_ >= 2)
    build_failure_recovery();
  else
    result_.notes.push_back("No failure-recovery kernels: paper 1 eqs. (9)-(12) need every coordinate actuated "
                            "by its own joint torque.");
  return result_;
}

}  // namespace

RobotKernels build_kernels(const SymbolicDynamics& dynamics, const GenerateOptions& options) {
  if (options.kernels == GenerateOptions::Kernels::dynamics) {
    if (!dynamics_only_applies(*dynamics.robot))
      throw std::invalid_argument("--kernels dynamics: needs a rigid serial chain on a fixed or free-floating base");
    return Builder(dynamics, options).build_dynamics_only();
  }
  return Builder(dynamics, options).build();
}

bool dynamics_only_applies(const RobotDescription& robot) {
  return (robot.base.mode == BaseMode::fixed || robot.base.mode == BaseMode::free_floating) && !robot.flexible();
}

SymbolicDynamics kinematic_dynamics(const RobotDescription& robot) {
  SymbolicDynamics d;
  d.robot = &robot;
  d.kinematics = build_kinematics(robot);
  d.coordinates = d.kinematics.coordinates();
  d.end_effector = d.kinematics.end_effector;
  return d;
}

std::vector<FailurePair> coupled_pairs(const SymbolicDynamics& d, int points) {
  const int n = static_cast<int>(d.dof());
  std::vector<symbol> inputs;
  for (const auto& c : d.coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);
  }
  std::vector<symbol> params = d.parameter_symbols();
  inputs.insert(inputs.end(), params.begin(), params.end());
  const matrix& H = d.free_floating ? d.full_blocks.full : d.inertia;
  std::vector<ex> entries;
  for (unsigned i = 0; i < H.rows(); ++i)
    for (unsigned j = 0; j < H.cols(); ++j) entries.push_back(H(i, j));
  ExpressionTape tape(inputs, entries);
  const int dim = static_cast<int>(H.rows()), nb = dim - n;

  std::mt19937_64 rng(0x5eed);
  std::uniform_int_distribution<long> numerator(-(1L << 31), 1L << 31), denominator(1, 1L << 31);
  auto random_rational = [&] { return numeric(numerator(rng)) / numeric(denominator(rng)); };
  std::vector<std::vector<bool>> nonzero(n, std::vector<bool>(n, false));
  for (int point = 0; point < points; ++point) {
    std::vector<ex> values;
    for (const auto& c : d.coordinates) {
      if (c.trigonometric()) {  // rational point of the circle
        numeric t = random_rational(), den = 1 + t * t;
        values.push_back((1 - t * t) / den);
        values.push_back(2 * t / den);
      }
      values.push_back(random_rational());
    }
    for (std::size_t k = 0; k < params.size(); ++k) values.push_back(abs(random_rational()) + 1);
    std::vector<ex> v = tape.evaluate_exact(values);
    matrix M(dim, dim);
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) M(i, j) = v[i * dim + j];
    matrix Hq(n, n);
    if (nb > 0) {  // exact Schur complement
      matrix Hbb(nb, nb), Hbq(nb, n);
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < nb; ++j) Hbb(i, j) = M(i, j);
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < n; ++j) Hbq(i, j) = M(i, nb + j);
      matrix X = Hbb.inverse().mul(Hbq);
      matrix S = Hbq.transpose().mul(X);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Hq(i, j) = M(nb + i, nb + j) - S(i, j);
    } else {
      Hq = M;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && !Hq(i, j).normal().is_zero()) nonzero[i][j] = true;
  }
  std::vector<FailurePair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (nonzero[i][j]) pairs.push_back({i, j, d.coordinates[i].name, d.coordinates[j].name});
  return pairs;
}

}  // namespace recoverdyn::codegen
