#include "generator/analysis/decoupling_matrix.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/torus_identity.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

namespace {

// Canonical forms stay cheap for planar models; spatial free-floating ones use exact torus
// evaluation for zero tests instead (the brief's fallback), so the method is reported.
constexpr std::size_t kCanonicalNodeLimit = 4000;

std::size_t dag_size(const SymbolicDynamics& d, const ex& e) {
  std::vector<symbol> inputs;
  for (const auto& c : d.coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);
    inputs.push_back(c.qd);
  }
  for (const auto& s : d.parameter_symbols()) inputs.push_back(s);
  return ExpressionTape(inputs, {e}).size() - inputs.size();
}

}  // namespace

FlexibleStructure flexible_structure(const SymbolicDynamics& d) {
  if (!d.robot->flexible()) throw std::invalid_argument("the robot has no flexible joints (no motors)");
  const unsigned n = static_cast<unsigned>(d.robot->links.size());
  const unsigned offset = static_cast<unsigned>(d.dof()) - 2 * n;
  FlexibleStructure s;
  s.link_block = block(d.inertia, offset, offset, n, n);
  s.coupling_block = block(d.inertia, offset, offset + n, n, n);
  s.motor_block = block(d.inertia, offset + n, offset + n, n, n);
  // 31a: strictly upper triangular <=> every entry on or below the diagonal vanishes identically.
  std::vector<ex> lower;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j <= i; ++j) lower.push_back(s.coupling_block(i, j));
  std::size_t size = 0;
  for (const ex& e : lower) size = std::max(size, dag_size(d, e));
  if (size <= kCanonicalNodeLimit) {
    TrigCanonicalizer canon(d.coordinates);
    bool all_zero = true;
    for (const ex& e : lower) all_zero = all_zero && canon.is_zero(e.subs(d.robot->default_substitution()));
    s.coupling_strictly_upper_triangular = all_zero;
    s.triangularity_method = "canonical form";
  } else {
    std::vector<ex> values;
    for (const ex& e : lower) values.push_back(e.subs(d.robot->default_substitution()));
    TorusIdentityResult r = torus_identity_test(values, d.coordinates, {});
    s.coupling_strictly_upper_triangular = r.identically_zero;
    s.triangularity_method = r.method();
  }
  return s;
}

DecouplingAnalysis analyze_decoupling(const SymbolicDynamics& d) {
  DecouplingAnalysis a;
  a.structure = flexible_structure(d);
  const FlexibleStructure& s = a.structure;
  const unsigned n = s.link_block.rows();
  // A = -S^-1 Hqm Hmm^-1 with S = Hqq - Hqm Hmm^-1 Hqm^T (44a, 44c), so
  // det A = (-1)^N det Hqm / (det S det Hmm); S and Hmm are positive definite (Schur complement
  // and principal block of the positive definite H*), hence det A = 0 <=> det Hqm = 0.
  TrigCanonicalizer canon(d.coordinates);
  const exmap values = d.robot->default_substitution();
  ex det_coupling = s.coupling_block.determinant(determinant_algo::laplace);
  // det S det Hmm is positive: only det Hqm's numerator decides where A is singular, so that is
  // the part brought to canonical form (with the design symbols at their values).
  ex det_coupling_value = det_coupling.subs(values);
  if (dag_size(d, det_coupling_value) <= kCanonicalNodeLimit) {
    a.determinant = canon.canonical(det_coupling_value);
    a.determinant_method = "canonical form of det H_q,theta_m; det A = (-1)^N det H_q,theta_m / (det S det H_theta_m,theta_m)";
  } else {
    a.determinant = det_coupling_value;
    a.determinant_method = "unsimplified det H_q,theta_m (too large for a canonical form)";
  }
  // Singular set: configuration-dependent factors of det Hqm's canonical numerator.
  if (a.determinant.is_zero()) {
    a.singular_set = "every configuration (det A = 0 identically: H_q,theta_m is singular, e.g. strictly upper triangular as for a fixed base, eq. 31a)";
    return a;
  }
  ex numerator = a.determinant.numer_denom().op(0);
  ex factored = factor_expanded(numerator);
  exvector factors;
  if (is_a<mul>(factored)) {
    for (std::size_t i = 0; i < factored.nops(); ++i) factors.push_back(factored.op(i));
  } else {
    factors.push_back(factored);
  }
  auto depends_on_configuration = [&](const ex& e) {
    for (const auto& c : d.coordinates)
      if (e.has(c.c) || e.has(c.s) || (c.kind == CoordinateKind::prismatic && e.has(c.q))) return true;
    return false;
  };
  // factor() returns the factors in GiNaC's operand order and with arbitrary signs: list them in
  // canonical order, leading term positive, so the report does not change from run to run.
  for (const ex& f : factors)
    if (depends_on_configuration(f)) a.singular_factors.push_back(sign_normalized(is_a<power>(f) ? f.op(0) : f));
  sort_canonically(a.singular_factors);
  std::string set;
  for (const ex& f : a.singular_factors) set += (set.empty() ? "" : " or ") + to_text(canon.to_trig_functions(f)) + " = 0";
  a.singular_set = set.empty() ? "none (det A never vanishes)" : set;

  // Planar two-link free-floating: 0D2* is the angular-momentum coefficient of q2_dot about the
  // system CM (paper 1 A2-A4 notation, paper 2 B2.3): W(0, q2) of the momentum reduction.
  if (d.free_floating && d.robot->geometry == Geometry::planar && n == 2) {
    const auto& ff = *d.free_floating;
    ex d2 = -ff.base_angular_map(0, 1) * ff.locked_inertia(0, 0);
    ex canonical = canon.canonical(d2);
    a.d2_star = canonical;
    ex nd = canonical.numer_denom();
    ex num = nd.op(0).expand(), den = nd.op(1);
    const Coordinate &q1 = d.coordinates[0], &q2 = d.coordinates[1];
    auto coefficient = [&](int c1, int s1, int c2, int s2) {
      return num.coeff(q1.c, c1).coeff(q1.s, s1).coeff(q2.c, c2).coeff(q2.s, s2);
    };
    ex a20 = coefficient(1, 0, 1, 0), minus_a20 = coefficient(0, 1, 0, 1);
    ex a21 = coefficient(0, 0, 1, 0), a22 = coefficient(0, 0, 0, 0);
    ex rebuilt = a20 * (q1.c * q2.c - q1.s * q2.s) + a21 * q2.c + a22;
    if ((rebuilt - num).expand().is_zero() && (a20 + minus_a20).expand().is_zero()) {
      a.a20 = (a20 / den).normal();
      a.a21 = (a21 / den).normal();
      a.a22 = (a22 / den).normal();
      exmap values = d.robot->default_substitution();
      a.a20_value = ex_to<numeric>(a.a20->subs(values).evalf()).to_double();
      a.a21_value = ex_to<numeric>(a.a21->subs(values).evalf()).to_double();
      a.a22_value = ex_to<numeric>(a.a22->subs(values).evalf()).to_double();
    }
  }
  return a;
}

}  // namespace recoverdyn
