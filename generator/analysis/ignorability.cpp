#include "generator/analysis/ignorability.hpp"

#include "generator/symbolic/trig_canonical.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace recoverdyn::analysis {

using namespace GiNaC;

IgnorabilityResult analyze_ignorability(const AnalysisModel& model, const ExactZeroTester& tester, int coordinate,
                                        bool with_conditions) {
  IgnorabilityResult r;
  r.coordinate = coordinate;
  const Coordinate& q = model.coordinates[coordinate];
  if (q.quasi) {
    r.applicable = false;
    r.ignorable = false;
    r.method = "not applicable";
    r.note = q.name + " is a quasi-velocity (a base rotation rate in the base frame), not a coordinate: its momentum "
                      "is not an integral of motion (Euler-Poincare terms), so eq. 16 does not apply";
    r.conditions = conditions_not_computed(ParameterConditions::Status::not_computed, "not applicable");
    return r;
  }
  const unsigned n = model.inertia_symbolic.rows();
  CoordinateDifferentiator d_dq(q);
  std::vector<ex> valued;
  std::vector<std::string> names;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = a; b < n; ++b) {
      valued.push_back(d_dq(model.inertia(a, b)));  // H at the values: no substitution on large DAGs
      names.push_back("dh_" + model.coordinates[a].name + model.coordinates[b].name + "/d" + q.name);
    }
  ZeroDecision all = tester.decide_all(valued);
  r.ignorable = all.identically_zero;
  r.method = all.method;
  if (!r.ignorable && all.method == "canonical form") {
    TrigCanonicalizer canon(model.coordinates);
    for (std::size_t k = 0; k < valued.size(); ++k)
      if (!canon.is_zero(valued[k])) r.nonzero_entries.push_back(names[k]);
  }
  if (!with_conditions) return r;
  if (model.parameters.empty()) {
    r.conditions = conditions_not_computed(ParameterConditions::Status::no_symbols, "no design symbols declared");
    return r;
  }
  if (model.symbolic_canonical.empty()) {
    r.conditions = conditions_not_computed(ParameterConditions::Status::not_computed, "not computed: expression too large");
    return r;
  }
  if (model.parameters.size() > kMaxConditionSymbols) {
    r.conditions = conditions_not_computed(ParameterConditions::Status::not_computed,
                                           "not computed: " + std::to_string(model.parameters.size()) +
                                               " design symbols, more than the branch search handles (" +
                                               std::to_string(kMaxConditionSymbols) + ")");
    return r;
  }
  // d/dq (N / D) = (N' D - N D') / D^2 with N, D canonical: the derivation d/dq = -s d/dc + c d/ds
  // maps the ideal (s^2 + c^2 - 1) into itself, so reducing N' D - N D' is exact, and (D != 0)
  // dh/dq vanishes identically exactly when it does.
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
  r.conditions = solve_polynomial_system(coefficients, model.parameters, *model.robot, denominators, model.coordinates);
  return r;
}

}  // namespace recoverdyn::analysis
