#include "generator/analysis/report.hpp"
#include "generator/analysis/report_branches.hpp"

#include <fmt/format.h>

namespace recoverdyn::analysis {

namespace {
std::string names(const AnalysisReport& r, const std::vector<int>& idx) {
  std::string s;
  for (int k : idx) s += (s.empty() ? "" : ",") + r.name(k);
  return s.empty() ? "-" : s;
}
std::string conditions_line(const ParameterConditions& c) {
  if (c.status != ParameterConditions::Status::solved) return c.status_text;
  std::string s;
  for (const auto& sol : c.solutions) {
    s += "\n        " + sol.text();
    for (const auto& r : sol.readings) s += "   (" + r + ")";
    if (sol.degenerate) s += "   [degenerate]";
  }
  return s;
}
}  // namespace

std::string render_text(const AnalysisReport& r) {
  std::string out;
  std::string coords;
  for (std::size_t k = 0; k < r.coordinates.size(); ++k)
    coords += (k ? ", " : "") + r.coordinates[k] + (r.actuated[k] ? "" : " (passive)");
  out += fmt::format("recoverdyn analyze: {} ({} base, {}): coordinates {}\n", r.robot, r.base_mode, r.geometry, coords);
  if (!r.parameter_values.empty()) {
    std::string p;
    for (const auto& [n, v] : r.parameter_values) p += (p.empty() ? "" : ", ") + n + " = " + v;
    out += "parameters: " + p + "\n";
  }
  out += "\n";
  out += fmt::format("{:<14} {:<20} {:<16} {:<10} {:<10} {}\n", "failed", "verdict", "coupled with", "ignorable",
                     "sacrifice", "method");
  for (const auto& f : r.failures)
    out += fmt::format("{:<14} {:<20} {:<16} {:<10} {:<10} {}\n", names(r, f.failed), to_string(f.verdict),
                       names(r, f.coupled_with), f.ignorable ? "yes" : "no", names(r, f.recommendation.sacrifice),
                       f.coupling_method == f.ignorability_method ? f.coupling_method
                                                                  : f.coupling_method + " / " + f.ignorability_method);
  std::string ign;
  for (const auto& s : r.survey)
    if (s.ignorable) ign += (ign.empty() ? "" : ", ") + r.name(s.coordinate);
  out += "\nignorable coordinates (H does not depend on them): " + (ign.empty() ? std::string("none") : ign) + "\n";
  for (const auto& n : r.notes) out += "note: " + n + "\n";
  out += branches_text(r);

  out += "\nDetails\n";
  for (const auto& f : r.failures) {
    out += fmt::format("\n{} failed: {}\n", names(r, f.failed), to_string(f.verdict));
    out += "  coupling (paper 1 eqs. 6-7):\n";
    if (f.couplings.empty()) out += "    no working coordinate\n";
    for (const auto& c : f.couplings) {
      std::string h = "h_" + r.name(c.failed) + r.name(c.working);
      out += fmt::format("    {}{} {} [{}]\n", h, branch_suffix(r, c.working), c.coupled ? "coupled" : "not coupled (identically 0)",
                         c.method);
      if (c.coupled) {
        if (!c.expression.empty()) out += fmt::format("      {} = {}\n", h, c.expression);
        out += "      vanishes: " + c.vanishes.summary() + "\n";
      } else {
        if (!c.breakers.empty()) {
          out += "      the decoupling breaks if one of these symbols leaves its value:\n";
          for (const auto& b : c.breakers) out += fmt::format("        {}: {} = {}\n", b.symbol, h, b.expression);
        }
        out += "      " + h + " = 0 identically exactly when: " + conditions_line(c.decoupling_conditions) + "\n";
      }
    }
    out += cross_branch_text(r, f);
    const auto& oc = f.controllability;
    out += fmt::format("  output controllability (eqs. 2-6): rank F = {} of {} generically [{}; {}]\n", oc.rank_generic,
                       oc.rank_full, oc.matrix, oc.method);
    if (oc.rank_generic == oc.rank_full) {
      // (drops_where without drops_somewhere: where it drops was not computed, not "never")
      if (!oc.drops_somewhere && oc.drops_where.empty()) out += "    the rank never drops\n";
      for (const auto& d : oc.drops_where) out += "    rank drops where " + d + "\n";
    }
    out += "  ignorability (eqs. 14-16):\n";
    for (const auto& ig : f.ignorability) {
      out += fmt::format("    dH/d{} {} [{}]\n", r.name(ig.coordinate),
                         !ig.applicable ? "- not applicable" : ig.ignorable ? "= 0 identically" : "!= 0", ig.method);
      if (!ig.note.empty()) out += "      " + ig.note + "\n";
      if (!ig.nonzero_entries.empty()) {
        std::string e;
        for (std::size_t k = 0; k < ig.nonzero_entries.size() && k < 4; ++k) e += (k ? ", " : "") + ig.nonzero_entries[k];
        if (ig.nonzero_entries.size() > 4) e += ", ...";
        out += "      nonzero: " + e + "\n";
      }
      out += "      over the design symbols, ignorable exactly when: " + conditions_line(ig.conditions) + "\n";
    }
    out += "  verdict: " + std::string(to_string(f.verdict)) + " - " + f.verdict_reason + "\n";
    out += "    rests on paper 1 eqs.";
    for (const auto& e : f.equations) out += "\n      " + e;
    out += "\n";
    if (!f.recommendation.sacrifice.empty())
      out += "  sacrifice " + names(r, f.recommendation.sacrifice) +
             (f.recommendation.sacrifice.size() == 1 ? branch_suffix(r, f.recommendation.sacrifice.front()) : "") + ": " +
             f.recommendation.reason + "\n";
    else
      out += "  sacrifice: none - " + f.recommendation.reason + "\n";
    out += sacrifice_by_branch(r, f);
    for (const auto& n : f.notes) out += "  note: " + n + "\n";
  }
  out += fmt::format("\nanalysis time {:.2f} s\n", r.seconds);
  return out;
}

}  // namespace recoverdyn::analysis
