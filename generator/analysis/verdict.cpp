#include "generator/analysis/verdict.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace recoverdyn::analysis {

using namespace GiNaC;

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::recoverable_stable: return "recoverable_stable";
    case Verdict::recoverable_drift: return "recoverable_drift";
    case Verdict::not_recoverable: return "not_recoverable";
  }
  return "";
}

Verdict decide_verdict(bool output_controllable, bool ignorable) {
  if (!output_controllable) return Verdict::not_recoverable;
  return ignorable ? Verdict::recoverable_stable : Verdict::recoverable_drift;
}

std::vector<std::string> verdict_equations(Verdict v) {
  switch (v) {
    case Verdict::recoverable_stable:
      return {"(2)-(6) output controllability, rank F_i = 2", "(8)-(12) reduced dynamics and control law",
              "(14)-(16) q_i ignorable: integral of motion, qd_j -> 0 (cf. (21)-(22))"};
    case Verdict::recoverable_drift:
      return {"(2)-(6) output controllability, rank F_i = 2", "(8)-(12) reduced dynamics and control law",
              "(13) unstable qd_j dynamics", "(16) dH/dq_i != 0: qd_j need not converge to 0"};
    case Verdict::not_recoverable:
      return {"(4)-(7) h_ij = 0 for the working j: rank F_i < 2, the failed coordinate is not output controllable"};
  }
  return {};
}

Recommendation recommend_sacrifice(const AnalysisModel& model, const std::vector<int>& failed,
                                   const std::vector<int>& working, const std::vector<CouplingResult>& couplings,
                                   const WorkspaceSampler& sampler) {
  Recommendation rec;
  rec.sample_points = sampler.points();
  const int k = static_cast<int>(failed.size());
  if (static_cast<int>(working.size()) < k) {
    rec.reason = "fewer working joints than failed ones: nothing to sacrifice";
    return rec;
  }
  std::vector<SacrificeCandidate> candidates;
  std::vector<ex> measures;
  if (k == 1) {
    for (const auto& c : couplings) {
      SacrificeCandidate s;
      s.joints = {c.working};
      s.coupled = c.coupled;
      s.never_vanishes = c.coupled && c.vanishes.kind == ZeroSet::Kind::never;
      candidates.push_back(s);
      measures.push_back(c.value_expression);
    }
  } else {
    std::vector<int> pick(k);
    std::function<void(int, int)> choose = [&](int start, int depth) {
      if (candidates.size() >= 200) return;
      if (depth == k) {
        matrix m(k, k);
        for (int a = 0; a < k; ++a)
          for (int b = 0; b < k; ++b) m(a, b) = model.inertia(failed[a], pick[b]);
        SacrificeCandidate s;
        s.joints = pick;
        candidates.push_back(s);
        measures.push_back(m.determinant(determinant_algo::laplace));
        return;
      }
      for (int j = start; j < static_cast<int>(working.size()); ++j) {
        pick[depth] = working[j];
        choose(j + 1, depth + 1);
      }
    };
    choose(0, 0);
  }
  // One failed joint: its row of H, from the sampler's table of every entry (shared by all failures).
  std::vector<SampleStatistics> stats;
  if (k == 1)
    for (const auto& c : candidates) stats.push_back(sampler.inertia_entry(model.inertia, failed[0], c.joints[0]));
  else
    stats = sampler.statistics(measures);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates[i].sampled_min_abs = stats[i].min_abs;
    candidates[i].sampled_mean_abs = stats[i].mean_abs;
    if (k > 1) candidates[i].coupled = stats[i].mean_abs > 0;  // ranking only; the verdict is exact
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const SacrificeCandidate& a, const SacrificeCandidate& b) {
    if (a.coupled != b.coupled) return a.coupled;
    if (a.never_vanishes != b.never_vanishes) return a.never_vanishes;
    if (a.sampled_min_abs != b.sampled_min_abs) return a.sampled_min_abs > b.sampled_min_abs;
    return a.sampled_mean_abs > b.sampled_mean_abs;
  });
  rec.ranking = candidates;
  if (candidates.empty() || !candidates.front().coupled) {
    rec.reason = "no working joint is dynamically coupled to the failed one";
    return rec;
  }
  const SacrificeCandidate& best = candidates.front();
  rec.sacrifice = best.joints;
  std::string names;
  for (int j : best.joints) names += (names.empty() ? "" : ", ") + model.coordinates[j].name;
  std::string measure = k == 1 ? "|h_" + model.coordinates[failed[0]].name + model.coordinates[best.joints[0]].name + "|"
                               : "|det H_FJ|";
  rec.reason = fmt::format("{} {}; {} over {} sampled configurations: min {:.4g}, mean {:.4g}", names,
                           best.never_vanishes ? "couples everywhere (its coupling never vanishes)"
                                               : "couples except on a lower-dimensional set",
                           measure, rec.sample_points, best.sampled_min_abs, best.sampled_mean_abs);
  if (candidates.size() > 1 && candidates[1].coupled)
    rec.reason += fmt::format(" (next best min {:.4g})", candidates[1].sampled_min_abs);
  return rec;
}

}  // namespace recoverdyn::analysis
