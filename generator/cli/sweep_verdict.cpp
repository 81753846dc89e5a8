#include "generator/cli/sweep_verdict.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/parameter_conditions.hpp"
#include "generator/analysis/verdict.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/exact_number.hpp"
#include "generator/symbolic/coordinates.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <algorithm>
#include <optional>

namespace recoverdyn::cli {

using GiNaC::ex;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The derived conditions of one failure set.
struct FailureConditions {
  std::string not_computed;                      // why there is no exact verdict ("" when there is)
  std::vector<std::vector<ex>> controllability;  // per coupling (k = 1) or minor (k = 2): its coefficients
  std::vector<ex> ignorability;                  // every coefficient of every dH/dq_i numerator
};

bool all_vanish(const std::vector<ex>& coefficients, const GiNaC::exmap& values) {
  for (const ex& c : coefficients)
    if (!c.subs(values).expand().is_zero()) return false;
  return true;
}

}  // namespace

struct ExactVerdicts::Impl {
  std::string robot_file;
  std::map<std::string, std::string> fixed;
  bool loaded = false;
  std::string global_reason;
  std::unique_ptr<RobotDescription> robot;
  std::unique_ptr<analysis::AnalysisModel> model;
  GiNaC::exmap base_values;
  std::map<std::vector<std::string>, FailureConditions> conditions;
  std::map<std::string, std::string> cache;
  std::string last_reason;

  void load() {
    loaded = true;
    if (ends_with(robot_file, ".urdf")) {
      global_reason = "a bare URDF (no design symbols)";
      return;
    }
    robot = std::make_unique<RobotDescription>(read_robot_description(robot_file));
    model = std::make_unique<analysis::AnalysisModel>(analysis::build_analysis_model(*robot));
    base_values = robot->default_substitution();
    for (const auto& [name, text] : fixed) {
      for (const auto& p : model->parameters)
        if (p.get_name() == name) base_values[p] = *parse_exact_number(text);
    }
    if (!model->parameters.empty() && model->symbolic_canonical.empty())
      global_reason = "entries of H too large for the symbolic canonical form";
  }

  const FailureConditions& derive(const std::vector<std::string>& failed) {
    auto found = conditions.find(failed);
    if (found != conditions.end()) return found->second;
    FailureConditions& f = conditions[failed];
    std::vector<int> fi, working;
    for (const auto& name : failed) fi.push_back(model->index_of(name));
    for (int k = 0; k < static_cast<int>(model->dof()); ++k) {
      if (std::find(fi.begin(), fi.end(), k) != fi.end()) continue;
      if (!model->coordinates[k].actuated) {
        f.not_computed = "unactuated coordinates (output controllability through H^-1)";
        return f;
      }
      working.push_back(k);
    }
    if (std::find(fi.begin(), fi.end(), -1) != fi.end()) f.not_computed = "a failed coordinate the analysis does not know";
    else if (fi.size() > 2) f.not_computed = "more than two failed joints";
    else if (model->symbolic_canonical.empty() && !model->parameters.empty()) f.not_computed = global_reason;
    if (!f.not_computed.empty()) return f;
    for (int i : fi)
      if (model->coordinates[i].quasi) {
        f.not_computed = "a quasi-velocity failed";
        return f;
      }
    TrigCanonicalizer canon(model->coordinates);
    // Entry (a, b) as numerator / denominator: the canonical form with the symbols kept, or the
    // (symbol-free) entry itself.
    auto entry = [&](int a, int b) -> std::pair<ex, ex> {
      if (!model->symbolic_canonical.empty())
        return {model->symbolic_canonical[a][b].numerator, model->symbolic_canonical[a][b].denominator};
      ex nd = model->inertia_symbolic(a, b).normal().numer_denom();
      return {canon.reduce_polynomial(nd.op(0)), canon.reduce_polynomial(nd.op(1))};
    };
    if (fi.size() == 1) {
      for (int j : working) f.controllability.push_back(analysis::coordinate_coefficients(entry(fi[0], j).first, model->coordinates));
    } else {
      // rank H_FW = 2 where some 2 x 2 minor h_ia h_kb - h_ib h_ka is nonzero (over a common denominator).
      for (std::size_t a = 0; a < working.size(); ++a)
        for (std::size_t b = a + 1; b < working.size(); ++b) {
          auto [n1, d1] = entry(fi[0], working[a]);
          auto [n2, d2] = entry(fi[1], working[b]);
          auto [n3, d3] = entry(fi[0], working[b]);
          auto [n4, d4] = entry(fi[1], working[a]);
          ex minor = canon.reduce_polynomial((n1 * n2 * d3 * d4 - n3 * n4 * d1 * d2).expand());
          f.controllability.push_back(analysis::coordinate_coefficients(minor, model->coordinates));
        }
    }
    // d/dq (N / D) = (N' D - N D') / D^2, reduced (ignorability.cpp): every coefficient of every
    // entry's numerator must vanish.
    const unsigned n = model->dof();
    for (int i : fi) {
      CoordinateDifferentiator d_dq(model->coordinates[i]);
      for (unsigned a = 0; a < n; ++a)
        for (unsigned b = a; b < n; ++b) {
          auto [num, den] = entry(static_cast<int>(a), static_cast<int>(b));
          ex derivative = canon.reduce_polynomial(d_dq(num) * den - num * d_dq(den));
          auto c = analysis::coordinate_coefficients(derivative, model->coordinates);
          f.ignorability.insert(f.ignorability.end(), c.begin(), c.end());
        }
    }
    return f;
  }

  std::string verdict(const std::vector<std::string>& failed, const std::vector<std::pair<std::string, std::string>>& values) {
    if (!loaded) load();
    if (!global_reason.empty() && !model) {
      last_reason = global_reason;
      return "not_computed";
    }
    const FailureConditions& f = derive(failed);
    if (!f.not_computed.empty()) {
      last_reason = f.not_computed;
      return "not_computed";
    }
    GiNaC::exmap v = base_values;
    for (const auto& [name, text] : values)
      for (const auto& p : model->parameters)
        if (p.get_name() == name) v[p] = *parse_exact_number(text);
    bool controllable = false;
    for (const auto& coefficients : f.controllability)
      if (!all_vanish(coefficients, v)) {
        controllable = true;
        break;
      }
    const bool ignorable = all_vanish(f.ignorability, v);
    return analysis::to_string(analysis::decide_verdict(controllable, ignorable));
  }
};

ExactVerdicts::ExactVerdicts(std::string robot_file, std::map<std::string, std::string> fixed)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot_file = std::move(robot_file);
  impl_->fixed = std::move(fixed);
}

ExactVerdicts::~ExactVerdicts() = default;

std::string ExactVerdicts::verdict(const std::vector<std::string>& failed,
                                   const std::vector<std::pair<std::string, std::string>>& values) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string key;
  for (const auto& j : failed) key += j + ",";
  key += "|";
  for (const auto& [name, text] : values) key += name + "=" + text + ",";
  auto hit = impl_->cache.find(key);
  if (hit != impl_->cache.end()) return hit->second;
  std::string v = impl_->verdict(failed, values);
  impl_->cache.emplace(key, v);
  return v;
}

std::string ExactVerdicts::not_computed_reason() const { return impl_->last_reason; }

}  // namespace recoverdyn::cli
