#include "generator/cli/sweep_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace recoverdyn::cli {

namespace {

using runtime::ControlLaw;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : "+") + n;
  return out;
}

// The set point of failed coordinate i: the recovery law's z set point (z = q without the
// sacrificed joint, ascending), or the PD term that feeds back i's error (eq. 23).
bool set_point_of(const runtime::Scenario& s, int i, double& value) {
  if (s.law == ControlLaw::recovery) {
    const int j = s.recovery.sacrificed_joint;
    if (i == j) return false;
    const int z = i < j ? i : i - 1;
    if (z >= s.recovery.z_set_point.size()) return false;
    value = s.recovery.z_set_point[z];
    return true;
  }
  if (s.law == ControlLaw::pd)
    for (const auto& t : s.pd_terms)
      if (t.error_coordinate == i) {
        value = t.set_point;
        return true;
      }
  return false;
}

// The joint that moves for the failed one: the recovery law's j, or the PD law's torque joint.
int sacrificed_of(const runtime::Scenario& s) {
  if (s.law == ControlLaw::recovery) return s.recovery.sacrificed_joint;
  if (s.law == ControlLaw::pd && !s.pd_terms.empty()) return s.pd_terms.front().torque_joint;
  return -1;
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

std::vector<std::string> metric_columns(const SweepSpec& spec) {
  std::vector<std::string> out;
  for (const auto& m : spec.metrics) {
    if (m != "max_abs_torque") {
      out.push_back(m);
      continue;
    }
    for (const auto& j : spec.scenario_template->joints()) out.push_back("max_abs_torque_" + j);
  }
  return out;
}

std::string sweep_header(const SweepSpec& spec) {
  std::vector<std::string> c{"case", "seed"};
  for (const auto& in : spec.inputs) c.push_back(in.column);
  c.emplace_back("failed");
  c.emplace_back("verdict");
  for (const auto& m : metric_columns(spec)) c.push_back(m);
  std::string out;
  for (const auto& name : c) out += (out.empty() ? "" : ",") + csv_field(name);
  return out + "\n";
}

std::vector<std::string> run_metrics(const SweepSpec& spec, const runtime::Scenario& s, const runtime::RobotModel& model,
                                     const runtime::SimulationResult& r) {
  const auto& failed = s.setup.failed_joints;
  const auto& names = model.coordinate_names();
  const std::size_t t_col = 0;
  const bool any = !r.rows.empty();
  const auto& last = any ? r.rows.back() : std::vector<double>{};
  auto q_at = [&](const std::vector<double>& row) {
    runtime::Vector q(model.dof());
    for (int k = 0; k < model.dof(); ++k) q[k] = row[r.column(names[k])];
    return q;
  };
  // reached / settle_time: every failed coordinate with a set point within the tolerance at the
  // end, and from which sample on it stayed there.
  bool has_set_points = !failed.empty(), reached = r.completed && any;
  std::size_t settled_from = 0;
  for (int i : failed) {
    double sp = 0;
    if (!set_point_of(s, i, sp)) {
      has_set_points = false;
      break;
    }
    const std::size_t c = r.column(names[i]);
    for (std::size_t k = 0; k < r.rows.size(); ++k)
      if (std::abs(r.rows[k][c] - sp) > spec.tolerance) settled_from = std::max(settled_from, k + 1);
    if (settled_from >= r.rows.size()) reached = false;
  }
  const int j = sacrificed_of(s);
  double final_rate = std::numeric_limits<double>::quiet_NaN();
  if (j >= 0 && any) final_rate = last[r.column(names[j] + "_dot")];
  std::vector<std::string> out;
  for (const auto& m : spec.metrics) {
    if (m == "reached") {
      out.push_back(has_set_points ? (reached ? "1" : "0") : "");
    } else if (m == "settle_time") {
      out.push_back(has_set_points && reached ? number_text(r.rows[settled_from][t_col]) : "");
    } else if (m == "max_abs_torque") {
      for (const auto& joint : spec.scenario_template->joints()) {
        const std::size_t c = r.column("tau_" + joint);
        double mx = 0;
        for (const auto& row : r.rows) mx = std::max(mx, std::abs(row[c]));
        out.push_back(any ? number_text(mx) : "");
      }
    } else if (m == "final_rate") {
      out.push_back(std::isnan(final_rate) ? "" : number_text(final_rate));
    } else if (m == "drift_free") {
      out.push_back(has_set_points && !std::isnan(final_rate)
                        ? (reached && std::abs(final_rate) <= spec.rate_tolerance ? "1" : "0")
                        : "");
    } else if (m == "base_attitude_change") {
      if (any && r.has_column("theta0")) {
        const std::size_t c = r.column("theta0");
        out.push_back(number_text(last[c] - r.rows.front()[c]));
      } else if (any && r.has_column("base_qw")) {
        const std::size_t c = r.column("base_qw");
        const auto& f = r.rows.front();
        const Eigen::Quaterniond q0(f[c], f[c + 1], f[c + 2], f[c + 3]), q1(last[c], last[c + 1], last[c + 2], last[c + 3]);
        out.push_back(number_text(q0.angularDistance(q1)));
      } else {
        out.push_back("");
      }
    } else if (m == "min_coupling_margin") {
      // |h_ij| / sqrt(h_ii h_jj) along the run (the recovery law's singularity measure, eq. 12),
      // i failed, j the sacrificed joint (without one: the best-coupled working joint).
      double margin = std::numeric_limits<double>::infinity();
      for (const auto& row : r.rows) {
        const runtime::Matrix H = model.mass_matrix(q_at(row));
        for (int i : failed) {
          double best = 0;
          for (int k = 0; k < model.dof(); ++k) {
            if ((j >= 0 && k != j) || std::find(failed.begin(), failed.end(), k) != failed.end()) continue;
            best = std::max(best, std::abs(H(i, k)) / std::sqrt(std::abs(H(i, i) * H(k, k))));
          }
          margin = std::min(margin, best);
        }
      }
      out.push_back(any && !failed.empty() ? number_text(margin) : "");
    } else if (m == "stop_reason") {
      out.push_back(csv_field(r.completed ? "completed" : r.stop_reason));
    } else if (m == "momentum_error") {
      // Largest |L| relative to the largest single contribution to it (simulator.hpp).
      const bool planar = r.has_column("angular_momentum");
      if (any && (planar || r.has_column("angular_momentum_x"))) {
        const std::size_t c = planar ? r.column("angular_momentum") : r.column("angular_momentum_x");
        const std::size_t sc = r.column("momentum_scale");
        double worst = 0;
        for (const auto& row : r.rows) {
          const double l = planar ? std::abs(row[c]) : std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]);
          worst = std::max(worst, row[sc] > 0 ? l / row[sc] : l);
        }
        out.push_back(number_text(worst));
      } else {
        out.push_back("");
      }
    }
  }
  return out;
}

std::string run_sweep_case(const SweepSpec& spec, ExactVerdicts& verdicts, std::size_t index) {
  const CaseInputs c = case_inputs(spec, index);
  std::string row = std::to_string(index) + "," + std::to_string(c.seed);
  std::vector<std::pair<std::string, std::string>> design;
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    row += "," + number_text(c.values[k].value);
    if (spec.inputs[k].kind == SweptInput::Kind::parameter) design.emplace_back(spec.inputs[k].key, c.values[k].exact);
  }
  // The failure set: the case's, or the template's (the verdict needs no scenario: a case the
  // scenario reader rejects still gets it).
  std::vector<std::string> failed = c.failed;
  const YAML::Node listed = static_cast<const YAML::Node&>(spec.scenario)["failed_joints"];
  if (!spec.failed_swept && listed.IsDefined() && listed.IsSequence())
    for (const auto& j : listed)
      if (j.IsScalar()) failed.push_back(j.Scalar());
  std::vector<std::string> metrics;
  std::string verdict, failed_text = joined(failed), error;
  try {
    verdict = verdicts.verdict(failed, design);
    runtime::Scenario scenario = spec.scenario_template->case_scenario(spec, c);
    runtime::RobotModel model(*scenario.kernels);
    runtime::apply_parameters(scenario, model);
    std::unique_ptr<runtime::Controller> controller = runtime::make_controller(scenario, model);
    runtime::Simulator simulator(model, *controller, scenario.setup);
    const runtime::SimulationResult result = simulator.run();
    metrics = run_metrics(spec, scenario, model, result);
  } catch (const std::exception& e) {
    error = std::string("error: ") + e.what();
  }
  row += "," + csv_field(failed_text) + "," + verdict;
  const std::vector<std::string> columns = metric_columns(spec);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!error.empty()) row += "," + (columns[k] == "stop_reason" ? csv_field(error) : std::string());
    else row += "," + metrics[k];
  }
  return row + "\n";
}

}  // namespace recoverdyn::cli
