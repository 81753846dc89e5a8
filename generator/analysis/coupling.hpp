// Dynamic coupling between a failed coordinate i and a working one j (paper 1 eqs. 6-7):
// h_ij(q) not identically zero. Decided exactly at the parameter values (canonical form, or
// exact torus evaluation for very large expressions); where h_ij vanishes is solved in closed
// form when it is a condition on one angle. When h_ij vanishes identically (Fig. 1, joint 1),
// the analysis also names the design symbols that would break the decoupling if they left
// their values, and solves for the design conditions under which h_ij = 0 identically.
#pragma once

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/exact_zero.hpp"
#include "generator/analysis/parameter_conditions.hpp"
#include "generator/analysis/trig_zero_set.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace recoverdyn::analysis {

struct CouplingBreaker {
  std::string symbol;              // a design symbol
  std::string expression;          // h_ij with only this symbol kept symbolic (canonical)
  std::string expression_latex;
};

struct CouplingResult {
  int failed = -1, working = -1;   // coordinate indices
  bool coupled = false;
  std::string method;
  std::string expression;          // canonical h_ij at the parameter values ("" when too large)
  std::string expression_latex;
  ZeroSet vanishes;                // where h_ij(q) = 0
  std::vector<CouplingBreaker> breakers;   // not coupled: symbols that would couple
  ParameterConditions decoupling_conditions;  // not coupled: when h_ij == 0 over the symbols
  GiNaC::ex value_expression;      // h_ij at the values (for sampling)
};

// decided: the zero test of h_ij already made (by exact evaluation, CouplingTable); otherwise the
// tester decides it.
CouplingResult analyze_coupling(const AnalysisModel& model, const ExactZeroTester& tester, int failed, int working,
                                const std::optional<ZeroDecision>& decided = std::nullopt);

// Every coupling of a model, each unordered pair decided once (h_ij = h_ji) and shared by the
// failures of i and of j. Entries small enough for the canonical form get it (it also gives
// where h_ij vanishes); the others are decided together, by one exact evaluation of all of them
// on one straight-line program (modular_torus.hpp) instead of one program per entry.
class CouplingTable {
 public:
  CouplingTable(const AnalysisModel& model, const ExactZeroTester& tester);
  CouplingResult get(int failed, int working);

 private:
  void evaluate_large();
  const AnalysisModel& model_;
  const ExactZeroTester& tester_;
  std::map<std::pair<int, int>, CouplingResult> done_;
  std::map<std::pair<int, int>, ZeroDecision> evaluated_;
  bool large_evaluated_ = false;
};

}  // namespace recoverdyn::analysis
