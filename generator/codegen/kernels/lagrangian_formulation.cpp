// The Lagrangian formulation: the kernels read the symbolic model of generator/dynamics (H from
// the kinetic energy, the Christoffel symbols, gravity), for any base (quasi-velocity floating
// bases, attitude control) and for rotors and flexible joints, which the recursions do not
// describe. A free-floating base is eliminated numerically, by the Schur complement of the
// emitted full inertia with c* = c_q - X^T c_b, X = H_bb^-1 H_bq.
#include "generator/codegen/kernels/formulation.hpp"
#include "generator/codegen/kernels/kernel_bodies.hpp"
#include "generator/codegen/numeric_blocks.hpp"
#include "generator/symbolic/coordinates.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

// Lagrangian bias from the generalized momentum p = H nu: b = Hdot nu - dT/dq with
// (Hdot nu)_i = sum_k dp_i/dq_k qd_k and dT/dq_i = 1/2 sum_m nu_m dp_m/dq_i. Equal to
// C(q, qd) qd of paper 1 eq. (1), but shares the derivatives of p instead of summing n^3
// Christoffel symbols. `rates` are the velocity symbols of the columns of H (quasi-velocities
// allowed); only `coordinates` are differentiated along.
struct MomentumDerivatives {
  std::vector<ex> momentum;                    // p = H nu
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

// Full bias of a floating base in quasi-velocity form nu = (nu_b, qd): c = Hdot nu - dT/dq
// (joint rows) plus the Euler-Poincare terms of the base rows (force w x p_v, torque
// w x p_w + v x p_v, p = Hf nu).
std::vector<ex> full_bias(const KernelContext& c, const matrix& Hf, std::vector<ex> nu, bool planar) {
  const int full = static_cast<int>(Hf.rows()), nb = full - c.n;
  std::vector<ex> bias(full);
  for (int j = 0; j < c.n; ++j) nu.push_back(c.d.coordinates[j].qd);
  MomentumDerivatives m = momentum_derivatives(Hf, nu, c.d.coordinates);
  for (int i = 0; i < full; ++i) {
    ex hdot_nu = 0;
    for (int k = 0; k < c.n; ++k) hdot_nu += m.by_coordinate[i][k] * c.d.coordinates[k].qd;
    bias[i] = hdot_nu;
  }
  for (int k = 0; k < c.n; ++k) {
    ex dT = 0;
    for (int i = 0; i < full; ++i) dT += nu[i] * m.by_coordinate[i][k];
    bias[nb + k] -= dT / 2;
  }
  const std::vector<ex>& p = m.momentum;
  if (planar) {  // nu_b = (vx, vy, w)
    bias[0] += -nu[2] * p[1];
    bias[1] += nu[2] * p[0];
    bias[2] += nu[0] * p[1] - nu[1] * p[0];
  } else {  // nu_b = (v, w)
    auto cross = [](const ex a[3], const ex b[3], int r) {
      return a[(r + 1) % 3] * b[(r + 2) % 3] - a[(r + 2) % 3] * b[(r + 1) % 3];
    };
    const ex v[3] = {nu[0], nu[1], nu[2]}, w[3] = {nu[3], nu[4], nu[5]};
    const ex pv[3] = {p[0], p[1], p[2]}, pw[3] = {p[3], p[4], p[5]};
    for (int r = 0; r < 3; ++r) {
      bias[r] += cross(w, pv, r);
      bias[3 + r] += cross(w, pw, r) + cross(v, pv, r);
    }
  }
  return bias;
}

class LagrangianFormulation : public Formulation {
 public:
  explicit LagrangianFormulation(KernelContext& c) : c_(c) {}

  void mass_matrix_and_bias() override {
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, c_.d.inertia, "H");
    c_.result.kernels.push_back(
        c_.tape_kernel(c_.spec("mass_matrix", "Inertia matrix H(q) of H qdd + C qd (+ g) = tau (paper 1 eq. 1)."),
                       false, outs));
    bias_ = bias();
    outs.clear();
    KernelContext::vector_outputs(outs, bias_, "b");
    c_.result.kernels.push_back(
        c_.tape_kernel(c_.spec("bias", "Velocity-product vector b = C(q, qd) qd (paper 1 eq. 1)."), true, outs));
  }

  void coriolis() override {
    const int n = c_.n;
    std::vector<ProgramOutput> outs;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) outs.push_back({c_.d.velocity.coriolis(i, j), {fmt::format("C[{}]", i * n + j)}, 0});
    c_.result.kernels.push_back(c_.tape_kernel(
        c_.spec("coriolis_matrix",
                "Coriolis matrix C_ij = sum_k c_ijk qd_k from the Christoffel symbols (paper 1 eq. 8), so that "
                "dH/dt - 2C is skew-symmetric" +
                    std::string(c_.d.quasi_velocity_base ? " (base rows include the Euler-Poincare terms)." : ".")),
        true, outs));
    if (!c_.result.christoffel) return;
    outs.clear();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = j; k < n; ++k) {
          ProgramOutput o{c_.d.velocity.christoffel[i][j][k], {fmt::format("gamma[{}]", (i * n + j) * n + k)}, 0};
          if (k != j) o.targets.push_back(fmt::format("gamma[{}]", (i * n + k) * n + j));
          outs.push_back(o);
        }
    c_.result.kernels.push_back(c_.tape_kernel(
        c_.spec("christoffel",
                "Christoffel symbols of the first kind c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i) (paper 1 eq. "
                "8, h_imk), at gamma[(i * dof + j) * dof + k]."),
        false, outs));
  }

  void inertia_and_bias() override {
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, c_.d.inertia, "H");
    KernelContext::vector_outputs(outs, bias_, "b");
    c_.result.helpers.push_back(c_.tape_kernel(inertia_and_bias_helper(c_), true, outs));
  }

  void kinetic_energy() override {
    c_.result.kernels.push_back(energy_kernel(c_, c_.d.kinetic_energy, {}));
  }

  void momentum() override {
    c_.result.kernels.push_back(momentum_kernel(c_, c_.d.inertia, {}));
  }

  bool inverse_dynamics() override { return false; }

  void full_mass_matrix(const BaseTwist&) override {
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, c_.d.full_blocks.full, "Hf");
    c_.result.kernels.push_back(c_.tape_kernel(full_mass_matrix_spec(c_), false, outs));
  }

  void reduced_dynamics(const BaseTwist& twist) override {
    twist_ = twist;
    const int n = c_.n, nb = c_.result.base_dim;
    const OperationCount full_count = c_.find("full_mass_matrix").count;
    KernelSpec mass = c_.spec("mass_matrix",
                              "Joint-space inertia of the free-floating system H* = H_qq - H_bq^T H_bb^-1 H_bq (zero "
                              "momentum, paper 1 eqs. A2-A4), by the Schur complement of the emitted full inertia.");
    mass.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  full_mass_matrix(q, Hf, p);\n"
                "  eliminate_base(Hf, X, H);\n";
    mass.count = full_count + eliminate_base_count(nb, n);
    c_.result.kernels.push_back(mass);

    const matrix& Hf = c_.d.full_blocks.full;
    const std::vector<ex> c = full_bias(c_, Hf, twist.symbols, c_.d.kinematics.geometry == Geometry::planar);
    std::vector<ProgramOutput> outs;
    KernelContext::symmetric_outputs(outs, Hf, "Hf", 0);
    KernelContext::vector_outputs(outs, c, "c", 1);
    StraightLineProgram program(c_.inputs(true, twist.inputs), outs, "t");
    KernelSpec both;
    both.name = "inertia_and_bias";
    both.is_public = false;
    both.doc = "H* and b* = c_q - X^T c_b: the full bias c (quasi-velocity form with the Euler-Poincare terms) "
               "at the momentum-conserving base twist nu_b = -X qd, X = H_bb^-1 H_bq, reduced like H.";
    both.args = {helper_in("q", n), helper_in("qd", n), helper_out("H", n, n), helper_out("b", n), parameters_argument()};
    both.count = program.count();
    const std::string pre = c_.trig_preamble({&program}, both.count);
    both.body = "  double Hf[full_dim * full_dim];\n  double X[base_dim * dof];\n  double nu[base_dim];\n"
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
    both.count += eliminate_base_count(nb, n) + matrix_vector_count(nb, n) + matrix_vector_count(n, nb);
    c_.result.helpers.push_back(both);

    KernelSpec bias = c_.spec("bias", "Velocity-product vector b* = C*(q, qd) qd of the free-floating system (zero "
                                      "momentum).");
    document_argument(bias, "b", "C*(q, qd) qd");
    bias.body = "  double H[dof * dof];\n  inertia_and_bias(q, qd, H, b, p);\n";
    bias.count = c_.find("inertia_and_bias").count;
    c_.result.kernels.push_back(bias);
  }

  void full_inertia_derivatives(const BaseTwist&, std::vector<ProgramOutput>& outs, Bindings&) override {
    const matrix& Hf = c_.d.full_blocks.full;
    const int full = static_cast<int>(Hf.rows());
    KernelContext::symmetric_outputs(outs, Hf, "Hf");
    for (int k = 0; k < c_.n; ++k) {
      CoordinateDifferentiator diff(c_.d.coordinates[k]);
      matrix dH(full, full);
      for (int i = 0; i < full; ++i)
        for (int j = i; j < full; ++j) dH(i, j) = dH(j, i) = diff(Hf(i, j));
      KernelContext::symmetric_outputs(outs, dH, "dHf", 0, k * full * full);
    }
  }

  bool free_floating_inverse_dynamics() override { return false; }

  // tau = H qdd + C qd + g + spring + damping as expressions, differentiated symbolically; a
  // free-floating base (eliminated numerically) through the full system.
  bool inverse_dynamics_derivatives() override {
    std::vector<ProgramInput> accelerations;
    std::vector<ex> qdd;
    c_.acceleration_symbols(accelerations, qdd);
    if (c_.result.free_floating) {
      if (c_.has_gravity) return false;
      EliminatedBase e;
      full_inertia_derivatives(twist_, e.inertia_outputs, e.inertia_bindings);
      const matrix& Hf = c_.d.full_blocks.full;
      e.forces = full_bias(c_, Hf, twist_.symbols, c_.d.kinematics.geometry == Geometry::planar);
      const int nb = static_cast<int>(Hf.rows()) - c_.n;
      for (std::size_t m = 0; m < e.forces.size(); ++m)
        for (int j = 0; j < c_.n; ++j) e.forces[m] += Hf(m, nb + j) * qdd[j];
      e.twist = twist_.symbols;
      e.twist_inputs = twist_.inputs;
      e.accelerations = accelerations;
      c_.result.kernels.push_back(eliminated_base_derivatives_kernel(c_, e, "symbolically"));
      return true;
    }
    std::vector<ex> tau(c_.n);
    for (int i = 0; i < c_.n; ++i) {
      ex t = bias_[i];
      for (int j = 0; j < c_.n; ++j) t += c_.d.inertia(i, j) * qdd[j];
      if (c_.has_gravity) t += (*c_.d.gravity)(i, 0);
      if (c_.d.spring_force) t += (*c_.d.spring_force)(i, 0) + (*c_.d.damping_force)(i, 0);
      tau[i] = t;
    }
    c_.result.kernels.push_back(
        inverse_dynamics_derivatives_kernel(c_, tau, {}, accelerations, "of the Lagrangian expressions"));
    return true;
  }

 private:
  std::vector<ex> bias() const {
    if (c_.d.quasi_velocity_base) return KernelContext::entries(c_.d.velocity.bias);  // Euler-Poincare terms included
    const std::vector<ex> rates = c_.rate_symbols();
    MomentumDerivatives m = momentum_derivatives(c_.d.inertia, rates, c_.d.coordinates);
    std::vector<ex> b(c_.n);
    for (int i = 0; i < c_.n; ++i) {
      ex hdot_qd = 0, dT = 0;
      for (int k = 0; k < c_.n; ++k) hdot_qd += m.by_coordinate[i][k] * rates[k];
      for (int mm = 0; mm < c_.n; ++mm) dT += rates[mm] * m.by_coordinate[mm][i];
      b[i] = hdot_qd - dT / 2;
    }
    return b;
  }

  KernelContext& c_;
  std::vector<ex> bias_;  // C qd, shared by the bias kernel and inertia_and_bias
  BaseTwist twist_;       // free-floating: the base twist placeholders
};

}  // namespace

std::unique_ptr<Formulation> lagrangian_formulation(KernelContext& context) {
  return std::make_unique<LagrangianFormulation>(context);
}

}  // namespace recoverdyn::codegen
