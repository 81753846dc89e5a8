#include "generator/analysis/coupling.hpp"

#include "generator/analysis/modular_torus.hpp"
#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/trig_canonical.hpp"

namespace recoverdyn::analysis {

using namespace GiNaC;

CouplingResult analyze_coupling(const AnalysisModel& model, const ExactZeroTester& tester, int failed, int working,
                                const std::optional<ZeroDecision>& decided) {
  CouplingResult r;
  r.failed = failed;
  r.working = working;
  const ex h = model.inertia(failed, working);
  const ex h_symbolic = model.inertia_symbolic(failed, working);
  r.value_expression = h;
  ZeroDecision d = decided ? *decided : tester.decide(h);
  r.coupled = !d.identically_zero;
  r.method = d.method;
  TrigCanonicalizer canon(model.coordinates);
  const bool symbolic_known = !model.symbolic_canonical.empty();
  if (d.canonical) {
    ex shown = canon.to_trig_functions(*d.canonical);
    r.expression = to_text(shown);
    r.expression_latex = to_latex(shown);
  }
  if (r.coupled) {
    if (d.numerator) {
      std::optional<ex> symbolic_numerator;
      if (symbolic_known) symbolic_numerator = model.symbolic_canonical[failed][working].numerator;
      r.vanishes = zero_set_of(*d.numerator, symbolic_numerator, model.coordinates);
    } else {
      r.vanishes.kind = ZeroSet::Kind::not_computed;
      r.vanishes.equation = "not computed: expression too large to canonicalise (coupling decided by " + d.method + ")";
    }
    return r;
  }
  r.vanishes.kind = ZeroSet::Kind::everywhere;
  if (model.parameters.empty()) {
    r.decoupling_conditions = conditions_not_computed(ParameterConditions::Status::no_symbols, "no design symbols declared");
    return r;
  }
  if (!symbolic_known) {
    r.decoupling_conditions = conditions_not_computed(ParameterConditions::Status::not_computed,
                                                      "not computed: expression too large");
    return r;
  }
  const RationalEntry& entry = model.symbolic_canonical[failed][working];
  // Which single symbol, let free with the others at their values, makes h_ij nonzero?
  // (h_ij = N / D with D != 0, so h_ij vanishes identically exactly when N does.)
  for (const auto& p : model.parameters) {
    exmap others = model.values;
    others.erase(p);
    ex num = canon.reduce_polynomial(entry.numerator.subs(others));
    if (num.is_zero()) continue;
    CouplingBreaker b;
    b.symbol = p.get_name();
    ex den = canon.reduce_polynomial(entry.denominator.subs(others));
    ex shown = canon.to_trig_functions(factor_expanded((num / den).normal()));
    b.expression = to_text(shown);
    b.expression_latex = to_latex(shown);
    r.breakers.push_back(b);
  }
  if (model.parameters.size() > kMaxConditionSymbols) {
    r.decoupling_conditions = conditions_not_computed(
        ParameterConditions::Status::not_computed,
        "not computed: " + std::to_string(model.parameters.size()) + " design symbols, more than the branch search handles");
    return r;
  }
  r.decoupling_conditions = solve_polynomial_system(coordinate_coefficients(entry.numerator, model.coordinates),
                                                    model.parameters, *model.robot, {entry.denominator},
                                                    model.coordinates);
  return r;
}

CouplingTable::CouplingTable(const AnalysisModel& model, const ExactZeroTester& tester)
    : model_(model), tester_(tester) {}

void CouplingTable::evaluate_large() {
  large_evaluated_ = true;
  const int n = static_cast<int>(model_.dof());
  std::vector<std::pair<int, int>> pairs;
  std::vector<ex> entries;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (!tester_.small_enough(model_.inertia(a, b))) {
        pairs.emplace_back(a, b);
        entries.push_back(model_.inertia(a, b));
      }
  if (entries.empty()) return;
  // As ExactZeroTester::decide_all per entry: one point certifies a nonzero entry, a zero needs
  // every point (the same points: they depend on the seed and the coordinates only).
  auto first = modular_torus_test(entries, model_.coordinates, {}, 1);
  if (!first) return;  // an irrational constant: each entry goes through the tester
  bool all_nonzero = true;
  for (bool nz : first->nonzero) all_nonzero = all_nonzero && nz;
  std::optional<ModularTorusResult> all = first;
  if (!all_nonzero) all = modular_torus_test(entries, model_.coordinates, {}, tester_.torus_points());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ZeroDecision d;
    const int points = first->nonzero[k] ? first->points : all->points;
    d.identically_zero = !(first->nonzero[k] || all->nonzero[k]);
    d.method = "exact torus evaluation mod 2^61-1, " + std::to_string(points) + (points == 1 ? " point" : " points");
    evaluated_.emplace(pairs[k], d);
  }
}

CouplingResult CouplingTable::get(int failed, int working) {
  const std::pair<int, int> key{std::min(failed, working), std::max(failed, working)};
  auto found = done_.find(key);
  if (found == done_.end()) {
    if (!large_evaluated_) evaluate_large();
    auto e = evaluated_.find(key);
    std::optional<ZeroDecision> decided;
    if (e != evaluated_.end()) decided = e->second;
    found = done_.emplace(key, analyze_coupling(model_, tester_, key.first, key.second, decided)).first;
  }
  CouplingResult r = found->second;
  r.failed = failed;
  r.working = working;
  r.value_expression = model_.inertia(failed, working);
  return r;
}

}  // namespace recoverdyn::analysis
