// `recoverdyn analyze`: the exact failure-recoverability analysis of paper 1 for each failed
// joint (or set of failed joints) of a described robot: dynamic coupling (eqs. 6-7), output
// controllability of the linearisation (eqs. 2-6 and their k > 1 generalisation), ignorability
// (eqs. 14-16) with the design conditions that would give it, the verdict, the joint to
// sacrifice, the paper equations each verdict rests on and the method that decided it.
#pragma once

#include "generator/analysis/analysis_error.hpp"
#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/branches.hpp"
#include "generator/analysis/coupling.hpp"
#include "generator/analysis/ignorability.hpp"
#include "generator/analysis/output_controllability.hpp"
#include "generator/analysis/verdict.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace recoverdyn::analysis {

struct FailureAnalysis {
  std::vector<int> failed, working, passive;  // coordinate indices
  std::vector<CouplingResult> couplings;      // each failed coordinate against each working one
  std::vector<int> coupled_with;              // working coordinates with some h_fj != 0
  OutputControllability controllability;
  std::vector<IgnorabilityResult> ignorability;  // per failed coordinate
  bool ignorable = false;                         // all failed coordinates ignorable
  Verdict verdict = Verdict::not_recoverable;
  std::string verdict_reason;
  std::vector<std::string> equations;
  std::string coupling_method, ignorability_method;
  Recommendation recommendation;
  std::vector<CrossBranchCoupling> cross_branch;  // trees: the failed joints against every other branch
  std::vector<std::string> notes;
};

struct AnalysisReport {
  std::string robot, description, base_mode, geometry;
  std::vector<std::string> coordinates;
  std::vector<bool> actuated;
  std::vector<std::pair<std::string, std::string>> parameter_values;  // design symbol -> value
  std::vector<IgnorabilityResult> survey;      // every coordinate: ignorable at all?
  std::vector<FailureAnalysis> failures;
  std::vector<std::string> notes;
  BranchStructure branches;                   // the tree's branches (one for a serial chain)
  AnalysisModel model;
  double seconds = 0;

  const std::string& name(int coordinate) const { return coordinates.at(coordinate); }
};

// The size guard: the analysis evaluates dH/dq_k for every coordinate k (the ignorability
// survey) and every h_ij, so its work grows like (operations of H's straight-line program) x
// (coordinates). Beyond the limit it stops before that work with an AnalysisSizeError that
// names the size reached and the option that raises the limit. Measured (bench/README.md,
// analyze growth; 2 loaded cores): 458k units (planar free-floating N = 30) take 1.5 min and the
// time grows faster than the units, so the default stops what would run beyond ~10 minutes.
constexpr std::size_t kDefaultMaxAnalysisWork = 2'000'000;

struct AnalysisLimits {
  std::size_t max_work = kDefaultMaxAnalysisWork;  // operations of H x coordinates; 0: no limit
  std::string limit_option = "--max-work";         // named in the size error
};

// failure_sets: each entry is one failure (k names); empty = every joint (and every actuated
// base coordinate of a floating base) failing alone. `robot` must outlive the report.
// Progress goes to stderr once the analysis has run a few seconds (support/progress.hpp).
AnalysisReport analyze_failures(const RobotDescription& robot,
                                const std::vector<std::vector<std::string>>& failure_sets,
                                const AnalysisLimits& limits = {});

}  // namespace recoverdyn::analysis
