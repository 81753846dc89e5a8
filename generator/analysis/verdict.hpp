// The verdict for a failure (paper 1 Secs. II-III) and which working joint to sacrifice.
//   recoverable_stable  coupled and ignorable: eq. 12 drives q_i to any set point and, q_i being
//                       ignorable, eqs. 14-16 (cf. 21-22) give qd_j -> 0
//   recoverable_drift   coupled, not ignorable: q_i reaches its set point but eq. 13 / eq. 16
//                       leave qd_j free to drift (Figs. 4-5)
//   not_recoverable     no coupling: F_i has rank 0 (eqs. 6-7), no working actuator moves q_i
// The sacrificed joint j must couple (h_ij != 0), preferably where h_ij does not vanish in the
// operating region: candidates are ranked by the smallest |h_ij| over a sampled workspace (for
// k failed joints, |det H_FJ| over k working joints J) - sampling ranks, it never decides.
#pragma once

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/coupling.hpp"
#include "generator/analysis/workspace_sampling.hpp"

#include <string>
#include <vector>

namespace recoverdyn::analysis {

enum class Verdict { recoverable_stable, recoverable_drift, not_recoverable };
const char* to_string(Verdict v);

Verdict decide_verdict(bool output_controllable, bool ignorable);
// Paper 1 equation numbers the verdict rests on.
std::vector<std::string> verdict_equations(Verdict v);

struct SacrificeCandidate {
  std::vector<int> joints;      // k working coordinates
  bool coupled = false;         // h_ij (det H_FJ) not identically zero
  bool never_vanishes = false;  // exactly: no configuration makes it zero (k = 1)
  double sampled_min_abs = 0;
  double sampled_mean_abs = 0;
};

struct Recommendation {
  std::vector<int> sacrifice;   // empty when nothing can be sacrificed
  std::string reason;
  std::vector<SacrificeCandidate> ranking;  // best first
  int sample_points = 0;
};

Recommendation recommend_sacrifice(const AnalysisModel& model, const std::vector<int>& failed,
                                   const std::vector<int>& working, const std::vector<CouplingResult>& couplings,
                                   const WorkspaceSampler& sampler);

}  // namespace recoverdyn::analysis
