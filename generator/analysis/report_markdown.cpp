#include "generator/analysis/report.hpp"
#include "generator/analysis/report_branches.hpp"

#include <fmt/format.h>

namespace recoverdyn::analysis {

namespace {
std::string names(const AnalysisReport& r, const std::vector<int>& idx) {
  std::string s;
  for (int k : idx) s += (s.empty() ? "" : ", ") + r.name(k);
  return s.empty() ? "-" : s;
}
std::string tex_coordinate(const std::string& n) {
  std::size_t d = n.find_first_of("0123456789");
  if (d == std::string::npos) return n;
  std::string stem = n.substr(0, d);
  if (stem == "theta") stem = "\\theta";
  return stem + "_{" + n.substr(d) + "}";
}
std::string h_tex(const AnalysisReport& r, int a, int b) {
  return "h_{" + tex_coordinate(r.name(a)) + tex_coordinate(r.name(b)) + "}";
}
void conditions(std::string& out, const ParameterConditions& c) {
  if (c.status != ParameterConditions::Status::solved) {
    out += "  " + c.status_text + ".\n";
    return;
  }
  for (const auto& s : c.solutions) {
    out += "  - $" + s.latex() + "$";
    for (const auto& rd : s.readings) out += " — " + rd;
    if (s.degenerate) out += " *(degenerate)*";
    out += "\n";
  }
}
}  // namespace

std::string render_markdown(const AnalysisReport& r) {
  std::string out = "# Failure recoverability: `" + r.robot + "`\n\n";
  if (!r.description.empty()) out += r.description + "\n\n";
  out += fmt::format("{} base, {} geometry; coordinates {}.\n\n", r.base_mode, r.geometry, names(r, [&] {
                       std::vector<int> all;
                       for (int k = 0; k < static_cast<int>(r.coordinates.size()); ++k) all.push_back(k);
                       return all;
                     }()));
  if (!r.parameter_values.empty()) {
    out += "Parameter values:";
    for (const auto& [n, v] : r.parameter_values) out += " `" + n + " = " + v + "`";
    out += "\n\n";
  }
  out += "| failed | verdict | coupled with | ignorable | sacrifice | method |\n|---|---|---|---|---|---|\n";
  for (const auto& f : r.failures)
    out += fmt::format("| {} | `{}` | {} | {} | {} | {} / {} |\n", names(r, f.failed), to_string(f.verdict),
                       names(r, f.coupled_with), f.ignorable ? "yes" : "no", names(r, f.recommendation.sacrifice),
                       f.coupling_method, f.ignorability_method);
  std::string ign;
  for (const auto& s : r.survey)
    if (s.ignorable) ign += (ign.empty() ? "" : ", ") + ("$" + tex_coordinate(r.name(s.coordinate)) + "$");
  out += "\nIgnorable coordinates ($\\partial H/\\partial q = 0$): " + (ign.empty() ? std::string("none") : ign) + ".\n";
  for (const auto& n : r.notes) out += "\n> " + n + "\n";
  out += branches_markdown(r);
  for (const auto& f : r.failures) {
    out += "\n## " + names(r, f.failed) + " failed: `" + to_string(f.verdict) + "`\n\n";
    out += "**Coupling** (paper 1 eqs. 6-7)\n\n";
    for (const auto& c : f.couplings) {
      std::string h = h_tex(r, c.failed, c.working);
      if (c.coupled) {
        out += "- $" + h + (c.expression_latex.empty() ? "" : " = " + c.expression_latex) + "$ (" + c.method + ")\n";
        switch (c.vanishes.kind) {
          case ZeroSet::Kind::never: out += "  - never vanishes\n"; break;
          case ZeroSet::Kind::angles: {
            out += "  - vanishes where $" + c.vanishes.exact_form_latex + "$, i.e. $" + tex_coordinate(c.vanishes.coordinate) + " = ";
            for (std::size_t k = 0; k < c.vanishes.angles_deg.size(); ++k)
              out += fmt::format("{}{:.2f}^\\circ", k ? ",\\ " : "", c.vanishes.angles_deg[k]);
            out += "$";
            if (!c.vanishes.symbolic_form_latex.empty()) out += "; symbolically $" + c.vanishes.symbolic_form_latex + "$";
            out += "\n";
            break;
          }
          case ZeroSet::Kind::equation: out += "  - vanishes where $" + c.vanishes.equation_latex + "$\n"; break;
          default: out += "  - " + c.vanishes.summary() + "\n"; break;
        }
      } else {
        out += "- $" + h + " \\equiv 0$ (" + c.method + ")\n";
        for (const auto& b : c.breakers) out += "  - `" + b.symbol + "` breaks it: $" + h + " = " + b.expression_latex + "$\n";
        out += "  - $" + h + " \\equiv 0$ exactly when:\n";
        conditions(out, c.decoupling_conditions);
      }
    }
    out += cross_branch_markdown(r, f);
    const auto& oc = f.controllability;
    out += fmt::format("\n**Output controllability** (eqs. 2-6): generic rank of $F$ is {} of {} ({}; {}).\n",
                       oc.rank_generic, oc.rank_full, oc.matrix, oc.method);
    if (oc.rank_generic == oc.rank_full && oc.drops_somewhere)
      for (const auto& d : oc.drops_where_latex) out += "- rank drops where $" + d + "$\n";
    out += "\n**Ignorability** (eqs. 14-16)\n\n";
    for (const auto& ig : f.ignorability) {
      out += "- $\\partial H/\\partial " + tex_coordinate(r.name(ig.coordinate)) +
             (ig.ignorable ? " \\equiv 0$" : " \\neq 0$") + " (" + ig.method + ")" +
             (ig.note.empty() ? "" : " — " + ig.note) + "\n";
      out += "  - over the design symbols, ignorable exactly when:\n";
      conditions(out, ig.conditions);
    }
    out += "\n**Verdict** `" + std::string(to_string(f.verdict)) + "`: " + f.verdict_reason + ". Paper 1 eqs.: ";
    for (std::size_t k = 0; k < f.equations.size(); ++k) out += (k ? "; " : "") + f.equations[k];
    out += ".\n\n**Sacrifice**: " +
           (f.recommendation.sacrifice.empty() ? std::string("none") : "`" + names(r, f.recommendation.sacrifice) + "`") +
           " — " + f.recommendation.reason + "\n";
    for (const auto& n : f.notes) out += "\n> " + n + "\n";
  }
  return out;
}

}  // namespace recoverdyn::analysis
