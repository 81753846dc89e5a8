#include "generator/analysis/report.hpp"

#include <nlohmann/json.hpp>

namespace recoverdyn::analysis {

namespace {
nlohmann::json names(const AnalysisReport& r, const std::vector<int>& idx) {
  nlohmann::json a = nlohmann::json::array();
  for (int k : idx) a.push_back(r.name(k));
  return a;
}
const char* kind_name(ZeroSet::Kind k) {
  switch (k) {
    case ZeroSet::Kind::never: return "never";
    case ZeroSet::Kind::everywhere: return "everywhere";
    case ZeroSet::Kind::angles: return "angles";
    case ZeroSet::Kind::equation: return "equation";
    case ZeroSet::Kind::not_computed: return "not_computed";
  }
  return "";
}
}  // namespace

std::string render_json(const AnalysisReport& r) {
  nlohmann::json j;
  j["schema"] = "recoverdyn.analyze/1";
  j["robot"] = r.robot;
  j["base_mode"] = r.base_mode;
  j["geometry"] = r.geometry;
  j["coordinates"] = r.coordinates;
  j["actuated"] = r.actuated;
  j["parameters"] = nlohmann::json::object();
  for (const auto& [n, v] : r.parameter_values) j["parameters"][n] = v;
  j["ignorable_coordinates"] = nlohmann::json::array();
  j["ignorability_survey"] = nlohmann::json::array();
  for (const auto& s : r.survey) {
    if (s.ignorable) j["ignorable_coordinates"].push_back(r.name(s.coordinate));
    j["ignorability_survey"].push_back({{"coordinate", r.name(s.coordinate)}, {"ignorable", s.ignorable}, {"method", s.method}});
  }
  j["notes"] = r.notes;
  // Trees: each coordinate's branch (the base child it descends from; null for base coordinates).
  j["branches"] = nlohmann::json::array();
  for (const auto& b : r.branches.branches)
    j["branches"].push_back({{"name", b.name}, {"root_link", b.root_link}, {"coordinates", names(r, b.coordinates)}});
  j["coordinate_branches"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.coordinates.size(); ++k) {
    const std::string b = r.branches.branch_name(static_cast<int>(k));
    if (b.empty()) j["coordinate_branches"].push_back(nullptr);
    else j["coordinate_branches"].push_back(b);
  }
  j["branch_notes"] = r.branches.notes;
  j["failures"] = nlohmann::json::array();
  for (const auto& f : r.failures) {
    nlohmann::json o;
    o["failed"] = names(r, f.failed);
    o["working"] = names(r, f.working);
    o["passive"] = names(r, f.passive);
    o["coupled_with"] = names(r, f.coupled_with);
    o["coupling"] = nlohmann::json::array();
    o["coupling_vanishes"] = nlohmann::json::array();
    for (const auto& c : f.couplings) {
      nlohmann::json cj;
      cj["failed"] = r.name(c.failed);
      cj["working"] = r.name(c.working);
      cj["coupled"] = c.coupled;
      cj["branch"] = r.branches.branch_name(c.working);
      cj["method"] = c.method;
      cj["h"] = c.expression;
      cj["vanishes"] = {{"kind", kind_name(c.vanishes.kind)}, {"coordinate", c.vanishes.coordinate},
                        {"angles_deg", c.vanishes.angles_deg}, {"exact", c.vanishes.exact_form},
                        {"symbolic", c.vanishes.symbolic_form}, {"equation", c.vanishes.equation}};
      if (!c.coupled) {
        cj["breaking_symbols"] = nlohmann::json::array();
        for (const auto& b : c.breakers) cj["breaking_symbols"].push_back({{"symbol", b.symbol}, {"h", b.expression}});
        cj["decoupling_conditions"] = nlohmann::json::array();
        for (const auto& s : c.decoupling_conditions.solutions) cj["decoupling_conditions"].push_back(s.text());
        cj["decoupling_conditions_status"] = c.decoupling_conditions.status_text;
      } else {
        o["coupling_vanishes"].push_back("h_" + r.name(c.failed) + r.name(c.working) + " = 0: " + c.vanishes.summary());
      }
      o["coupling"].push_back(cj);
    }
    const auto& oc = f.controllability;
    o["output_controllability"] = {{"rank", oc.rank_generic}, {"full_rank", oc.rank_full}, {"matrix", oc.matrix},
                                   {"method", oc.method}, {"drops_where", oc.drops_where}};
    o["ignorable"] = f.ignorable;
    o["ignorability_method"] = f.ignorability_method;
    o["ignorability_conditions"] = nlohmann::json::array();
    o["ignorability_solutions"] = nlohmann::json::array();
    std::string status;
    for (const auto& ig : f.ignorability) {
      status += (status.empty() ? "" : "; ") + r.name(ig.coordinate) + ": " + ig.conditions.status_text;
      for (const auto& s : ig.conditions.solutions) {
        o["ignorability_conditions"].push_back(s.text());
        o["ignorability_solutions"].push_back({{"failed", r.name(ig.coordinate)}, {"condition", s.text()},
                                               {"readings", s.readings}, {"degenerate", s.degenerate}});
      }
    }
    o["ignorability_conditions_status"] = status;
    o["verdict"] = to_string(f.verdict);
    o["verdict_reason"] = f.verdict_reason;
    o["method"] = {{"coupling", f.coupling_method}, {"ignorability", f.ignorability_method}};
    o["equations"] = f.equations;
    if (f.recommendation.sacrifice.empty()) o["sacrifice"] = nullptr;
    else {
      std::string s;
      for (int k : f.recommendation.sacrifice) s += (s.empty() ? "" : ",") + r.name(k);
      o["sacrifice"] = s;
    }
    o["sacrifice_reason"] = f.recommendation.reason;
    o["sacrifice_ranking"] = nlohmann::json::array();
    for (const auto& c : f.recommendation.ranking)
      if (c.coupled) {
        nlohmann::json branches = nlohmann::json::array();
        for (int k : c.joints) branches.push_back(r.branches.branch_name(k));
        o["sacrifice_ranking"].push_back({{"joints", names(r, c.joints)}, {"sampled_min_abs", c.sampled_min_abs},
                                          {"sampled_mean_abs", c.sampled_mean_abs}, {"branches", branches}});
      }
    o["cross_branch"] = nlohmann::json::array();
    for (const auto& x : f.cross_branch) {
      nlohmann::json xj = {{"failed", r.name(x.failed)}, {"branch", r.branches.branches[x.branch].name},
                           {"coupled_with", names(r, x.coupled)}, {"not_coupled", names(r, x.decoupled)},
                           {"vanishing_status", x.conditions.status_text}, {"vanishing_method", x.conditions_method}};
      xj["vanishing_conditions"] = nlohmann::json::array();
      for (const auto& s : x.conditions.solutions) xj["vanishing_conditions"].push_back(s.text());
      xj["vanishing_per_symbol"] = nlohmann::json::object();
      for (const auto& [sym, verdict] : x.per_symbol) xj["vanishing_per_symbol"][sym] = verdict;
      o["cross_branch"].push_back(xj);
    }
    o["notes"] = f.notes;
    j["failures"].push_back(o);
  }
  j["seconds"] = r.seconds;
  return j.dump(2) + "\n";
}

}  // namespace recoverdyn::analysis
