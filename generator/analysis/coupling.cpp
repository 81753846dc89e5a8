#include "generator/analysis/coupling.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/trig_canonical.hpp"


namespace recoverdyn::analysis {

using namespace GiNaC;

CouplingResult analyze_coupling(const AnalysisModel& model, const ExactZeroTester& tester, int failed, int working) {
  CouplingResult r;
  r.failed = failed;
  r.working = working;
  const ex h = model.inertia(failed, working);
  const ex h_symbolic = model.inertia_symbolic(failed, working);
  r.value_expression = h;
  ZeroDecision d = tester.decide(h);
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

}  // namespace recoverdyn::analysis
