#include "generator/analysis/report_branches.hpp"

#include <fmt/format.h>

namespace recoverdyn::analysis {

namespace {
std::string names(const AnalysisReport& r, const std::vector<int>& idx) {
  std::string s;
  for (int k : idx) s += (s.empty() ? "" : ", ") + r.name(k);
  return s.empty() ? "-" : s;
}
std::string conditions_text(const ParameterConditions& c) {
  if (c.status != ParameterConditions::Status::solved) return c.status_text;
  std::string s;
  for (const auto& sol : c.solutions) {
    s += (s.empty() ? "" : "; ") + sol.text();
    if (sol.degenerate) s += " [degenerate]";
  }
  return s;
}
}  // namespace

std::string branch_suffix(const AnalysisReport& r, int coordinate) {
  if (!r.branches.several() || r.branches.branch_of.at(coordinate) < 0) return "";
  return " (branch " + r.branches.branch_name(coordinate) + ")";
}

std::string branches_text(const AnalysisReport& r) {
  if (!r.branches.several()) return "";
  std::string out = r.branches.statement + "\n";
  for (const auto& n : r.branches.notes) out += "note: " + n + "\n";
  return out;
}

std::string cross_branch_text(const AnalysisReport& r, const FailureAnalysis& f) {
  if (f.cross_branch.empty()) return "";
  std::string out = "  across branches (" + r.name(f.failed.front()) + " is on " +
                    r.branches.branch_name(f.failed.front()) + "):\n";
  for (const auto& x : f.cross_branch) {
    const std::string& other = r.branches.branches[x.branch].name;
    out += fmt::format("    {} with {}: coupled {} (h_ij not identically 0, exact); not coupled {}\n", r.name(x.failed),
                       other, names(r, x.coupled), names(r, x.decoupled));
    if (!x.coupled.empty()) {
      out += "      every h_ij with " + other + " vanishes identically exactly when: " + conditions_text(x.conditions) + "\n";
      for (const auto& [sym, verdict] : x.per_symbol)
        out += "        " + sym + " alone (the others at their values): " + verdict + "\n";
      if (!x.conditions_method.empty()) out += "        [" + x.conditions_method + "]\n";
    }
  }
  return out;
}

std::string sacrifice_by_branch(const AnalysisReport& r, const FailureAnalysis& f) {
  if (!r.branches.several()) return "";
  std::string out;
  for (std::size_t b = 0; b < r.branches.branches.size(); ++b)
    for (const auto& c : f.recommendation.ranking) {
      if (!c.coupled || c.joints.size() != 1 || r.branches.branch_of[c.joints.front()] != static_cast<int>(b)) continue;
      out += fmt::format("    best on {}: {} (sampled |h_ij| min {:.4g}, mean {:.4g})\n", r.branches.branches[b].name,
                         r.name(c.joints.front()), c.sampled_min_abs, c.sampled_mean_abs);
      break;
    }
  return out.empty() ? out : "  sacrifice candidates by branch:\n" + out;
}

std::string branches_markdown(const AnalysisReport& r) {
  if (!r.branches.several()) return "";
  std::string out = "\n**Branches**:";
  for (const auto& b : r.branches.branches) out += " `" + b.name + "` (" + names(r, b.coordinates) + ")";
  out += "\n";
  for (const auto& n : r.branches.notes) out += "\n> " + n + "\n";
  return out;
}

std::string cross_branch_markdown(const AnalysisReport& r, const FailureAnalysis& f) {
  if (f.cross_branch.empty()) return "";
  std::string out = "\n**Across branches** (`" + r.name(f.failed.front()) + "` is on `" +
                    r.branches.branch_name(f.failed.front()) + "`)\n\n";
  for (const auto& x : f.cross_branch) {
    out += "- `" + r.branches.branches[x.branch].name + "`: coupled " + names(r, x.coupled) + "; not coupled " +
           names(r, x.decoupled) + "\n";
    if (!x.coupled.empty()) {
      out += "  - vanishes identically exactly when: " + conditions_text(x.conditions) + "\n";
      for (const auto& [sym, verdict] : x.per_symbol) out += "  - `" + sym + "` alone: " + verdict + "\n";
    }
  }
  return out;
}

}  // namespace recoverdyn::analysis
