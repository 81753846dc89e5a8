#include "generator/analysis/ignorability.hpp"

#include "generator/analysis/modular_derivatives.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

std::string entry_name(const AnalysisModel& model, unsigned a, unsigned b, const Coordinate& q) {
  return "dh_" + model.coordinates[a].name + model.coordinates[b].name + "/d" + q.name;
}

IgnorabilityResult not_applicable(const Coordinate& q, int coordinate) {
  IgnorabilityResult r;
  r.coordinate = coordinate;
  r.applicable = false;
  r.ignorable = false;
  r.method = "not applicable";
  r.note = q.name + " is a quasi-velocity (a base rotation rate in the base frame), not a coordinate: its momentum "
                    "is not an integral of motion (Euler-Poincare terms), so eq. 16 does not apply";
  r.conditions = conditions_not_computed(ParameterConditions::Status::not_computed, "not applicable");
  return r;
}

std::string points_method(int points) {
  return "exact torus evaluation mod 2^61-1, " + std::to_string(points) + (points == 1 ? " point" : " points");
}

}  // namespace

IgnorabilityResult analyze_ignorability(const AnalysisModel& model, const ExactZeroTester& tester, int coordinate,
                                        bool with_conditions) {
  const Coordinate& q = model.coordinates[coordinate];
  if (q.quasi) return not_applicable(q, coordinate);
  IgnorabilityResult r;
  r.coordinate = coordinate;
  const unsigned n = model.inertia_symbolic.rows();
  CoordinateDifferentiator d_dq(q);
  std::vector<ex> valued;
  std::vector<std::string> names;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = a; b < n; ++b) {
      valued.push_back(d_dq(model.inertia(a, b)));  // H at the values: no substitution on large DAGs
      names.push_back(entry_name(model, a, b, q));
    }
  ZeroDecision all = tester.decide_all(valued);
  r.ignorable = all.identically_zero;
  r.method = all.method;
  for (std::size_t k = 0; k < all.nonzero.size(); ++k)  // certified nonzero, by either method
    if (all.nonzero[k]) r.nonzero_entries.push_back(names[k]);
  if (with_conditions) r.conditions = ignorability_conditions(model, coordinate);
  return r;
}

std::vector<IgnorabilityResult> survey_ignorability(const AnalysisModel& model, const ExactZeroTester& tester,
                                                    const std::function<void(const std::string&)>& progress) {
  const unsigned n = model.inertia.rows();
  std::vector<ex> entries;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = a; b < n; ++b) entries.push_back(model.inertia(a, b));
  // A small polynomial H (fixed bases): its derivatives reduce cheaply to their canonical form.
  bool polynomial_and_small = tester.max_nodes() > 0 && !tester.divides(entries);
  for (std::size_t k = 0; k < entries.size() && polynomial_and_small; ++k)
    polynomial_and_small = tester.small_enough(entries[k]);
  std::vector<int> directions;
  for (unsigned k = 0; k < n; ++k)
    if (!model.coordinates[k].quasi) directions.push_back(static_cast<int>(k));
  std::optional<ModularDerivativeResult> batch;
  if (!polynomial_and_small) {
    if (progress) progress("ignorability survey: dH/dq for all " + std::to_string(directions.size()) + " coordinates");
    batch = modular_derivative_test(entries, model.coordinates, directions, tester.torus_points());
  }
  std::vector<IgnorabilityResult> out;
  std::size_t d = 0;
  for (unsigned k = 0; k < n; ++k) {
    const Coordinate& q = model.coordinates[k];
    if (q.quasi) {
      out.push_back(not_applicable(q, static_cast<int>(k)));
      continue;
    }
    if (!batch) {
      if (progress) progress("ignorability survey: dH/d" + q.name);
      out.push_back(analyze_ignorability(model, tester, static_cast<int>(k), false));
      ++d;
      continue;
    }
    IgnorabilityResult r;
    r.coordinate = static_cast<int>(k);
    r.method = points_method(batch->points[d]);
    std::size_t e = 0;
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = a; b < n; ++b, ++e)
        if (batch->derivative_nonzero[d][e]) r.nonzero_entries.push_back(entry_name(model, a, b, q));
    r.ignorable = r.nonzero_entries.empty();
    out.push_back(r);
    ++d;
  }
  return out;
}

ParameterConditions ignorability_conditions(const AnalysisModel& model, int coordinate) {
  // In this order, the reasons the reports have always given.
  const Coordinate& q = model.coordinates[coordinate];
  if (model.parameters.empty())
    return conditions_not_computed(ParameterConditions::Status::no_symbols, "no design symbols declared");
  if (model.parameters.size() > kMaxConditionSymbols)
    return conditions_not_computed(ParameterConditions::Status::not_computed,
                                   "not computed: " + std::to_string(model.parameters.size()) +
                                       " design symbols, more than the branch search handles (" +
                                       std::to_string(kMaxConditionSymbols) + ")");
  if (model.symbolic_canonical.empty())
    return conditions_not_computed(ParameterConditions::Status::not_computed, "not computed: expression too large");
  if (q.quasi) return conditions_not_computed(ParameterConditions::Status::not_computed, "not applicable");
  // d/dq (N / D) = (N' D - N D') / D^2 with N, D canonical: the derivation d/dq = -s d/dc + c d/ds
  // maps the ideal (s^2 + c^2 - 1) into itself, so reducing N' D - N D' is exact, and (D != 0)
  // dh/dq vanishes identically exactly when it does.
  const unsigned n = model.inertia_symbolic.rows();
  CoordinateDifferentiator d_dq(q);
  TrigCanonicalizer canon(model.coordinates);
  auto started = std::chrono::steady_clock::now();
  std::vector<ex> coefficients, denominators;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = a; b < n; ++b) {
      const RationalEntry& e = model.symbolic_canonical[a][b];
      ex numerator = canon.reduce_polynomial(d_dq(e.numerator) * e.denominator - e.numerator * d_dq(e.denominator));
      auto c = coordinate_coefficients(numerator, model.coordinates);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
      denominators.push_back(e.denominator);
    }
  if (std::getenv("RECOVERDYN_ANALYSIS_TRACE"))
    std::fprintf(stderr, "[analysis]   dH/d%s: %zu coefficient polynomials in %.3f s\n", q.name.c_str(), coefficients.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return solve_polynomial_system(coefficients, model.parameters, *model.robot, denominators, model.coordinates);
}

}  // namespace recoverdyn::analysis
