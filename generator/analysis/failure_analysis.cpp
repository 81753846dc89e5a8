#include "generator/analysis/failure_analysis.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "support/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

// RECOVERDYN_ANALYSIS_TRACE=1 prints the time of each stage to stderr.
void trace(const std::string& what, std::chrono::steady_clock::time_point& since) {
  static const bool on = std::getenv("RECOVERDYN_ANALYSIS_TRACE") != nullptr;
  auto now = std::chrono::steady_clock::now();
  if (on) std::fprintf(stderr, "[analysis] %-40s %.3f s\n", what.c_str(), std::chrono::duration<double>(now - since).count());
  since = now;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::vector<int> resolve(const AnalysisModel& model, const std::vector<std::string>& names) {
  std::vector<std::string> known;
  for (const auto& c : model.coordinates) known.push_back(c.name);
  static const std::set<std::string> base_names = {"x0", "y0", "z0", "theta0", "rx0", "ry0", "rz0"};
  std::vector<int> out;
  if (names.empty()) throw AnalysisInputError("no failed coordinate named");
  for (const auto& n : names) {
    int k = model.index_of(n);
    if (k < 0) {
      if (base_names.count(n)) {
        const BaseMode mode = model.robot->base.mode;
        if (mode == BaseMode::fixed)
          throw AnalysisInputError("failed coordinate '" + n + "': the base of " + model.robot->name +
                                   " is fixed (held inertially): it has no coordinates and no actuators to fail");
        if (mode == BaseMode::free_floating)
          throw AnalysisInputError("failed coordinate '" + n + "': the base of " + model.robot->name +
                                   " is free-floating: its coordinates are eliminated by momentum conservation "
                                   "(paper 1 eqs. A2-A4) and it has no actuators to fail");
        throw AnalysisInputError("failed coordinate '" + n + "': not a base coordinate of this " +
                                 std::string(model.robot->geometry == Geometry::planar ? "planar" : "spatial") +
                                 " floating base (its coordinates: " + joined(known) + ")");
      }
      throw AnalysisInputError("failed coordinate '" + n + "': " + model.robot->name + " has no coordinate '" + n +
                               "' (its coordinates: " + joined(known) + ")");
    }
    if (std::find(out.begin(), out.end(), k) != out.end())
      throw AnalysisInputError("failed coordinate '" + n + "': named twice");
    out.push_back(k);
  }
  return out;
}

FailureAnalysis analyze_failure(const AnalysisModel& model, const ExactZeroTester& tester, const WorkspaceSampler& sampler,
                                const std::vector<int>& failed, const std::vector<IgnorabilityResult>& survey,
                                CouplingTable& couplings) {
  FailureAnalysis f;
  f.failed = failed;
  auto clock = std::chrono::steady_clock::now();
  for (int k = 0; k < static_cast<int>(model.dof()); ++k) {
    if (std::find(failed.begin(), failed.end(), k) != failed.end()) continue;
    (model.coordinates[k].actuated ? f.working : f.passive).push_back(k);
  }
  for (int fi : failed)
    if (!model.coordinates[fi].actuated)
      f.notes.push_back(model.coordinates[fi].name + " has no actuator: it is passive whether or not it failed");
  if (!f.passive.empty()) {
    std::vector<std::string> p;
    for (int k : f.passive) p.push_back(model.coordinates[k].name);
    f.notes.push_back("unactuated coordinates (torque-free as well): " + joined(p) +
                      "; output controllability uses the rows of H^-1 (generalised eq. 6)");
  }
  // 1. Coupling.
  std::set<std::string> coupling_methods;
  for (int fi : failed)
    for (int j : f.working) {
      f.couplings.push_back(couplings.get(fi, j));
      coupling_methods.insert(f.couplings.back().method);
      if (f.couplings.back().coupled && std::find(f.coupled_with.begin(), f.coupled_with.end(), j) == f.coupled_with.end())
        f.coupled_with.push_back(j);
    }
  std::sort(f.coupled_with.begin(), f.coupled_with.end());
  trace("coupling", clock);
  // 2. Output controllability.
  f.controllability = analyze_output_controllability(model, tester, failed, f.working, f.passive, f.couplings);
  const bool controllable = f.controllability.rank_generic == f.controllability.rank_full;
  trace("output controllability", clock);
  // 3. Ignorability.
  std::set<std::string> ignorability_methods;
  f.ignorable = true;
  for (int fi : failed) {
    // The verdict is the survey's (same tester); only the design conditions are new here.
    IgnorabilityResult r = survey[fi];
    r.conditions = ignorability_conditions(model, fi);
    f.ignorability.push_back(r);
    f.ignorable = f.ignorable && f.ignorability.back().ignorable;
    ignorability_methods.insert(f.ignorability.back().method);
  }
  trace("ignorability", clock);
  std::vector<std::string> cm(coupling_methods.begin(), coupling_methods.end());
  if (f.couplings.empty()) cm.push_back("structural (no working coordinate)");
  if (failed.size() > 1 || !f.passive.empty()) cm.push_back(f.controllability.method + " (rank)");
  f.coupling_method = joined(cm);
  f.ignorability_method = joined(std::vector<std::string>(ignorability_methods.begin(), ignorability_methods.end()));
  // 4. Verdict and recommendation.
  f.verdict = decide_verdict(controllable, f.ignorable);
  f.equations = verdict_equations(f.verdict);
  std::vector<std::string> fnames;
  for (int fi : failed) fnames.push_back(model.coordinates[fi].name);
  switch (f.verdict) {
    case Verdict::not_recoverable:
      if (f.working.empty()) f.verdict_reason = "no working actuator is left";
      else if (f.controllability.rank_generic == 0)
        f.verdict_reason = "no dynamic coupling: h_ij = 0 identically for every working j, rank F = 0 everywhere";
      else
        f.verdict_reason = "the coupling block has rank " + std::to_string(f.controllability.rank_generic / 2) + " < " +
                           std::to_string(failed.size()) + ": not every failed coordinate is output controllable";
      break;
    case Verdict::recoverable_stable:
      f.verdict_reason = "coupled, and " + joined(fnames) +
                         " ignorable (dH/dq = 0): sum_m h_im qd_m is an integral of motion and qd_j -> 0";
      break;
    case Verdict::recoverable_drift:
      f.verdict_reason = "coupled, but dH/d" + joined(fnames) +
                         " != 0: the failed joint reaches its set point while the sacrificed joint may drift";
      break;
  }
  if (f.verdict != Verdict::not_recoverable)
    f.recommendation = recommend_sacrifice(model, failed, f.working, f.couplings, sampler);
  else
    f.recommendation.reason = "nothing to sacrifice: " + f.verdict_reason;
  trace("recommendation", clock);
  if (!f.passive.empty() && f.verdict != Verdict::not_recoverable)
    f.notes.push_back("with unactuated coordinates besides the failed ones, eq. 12 needs the reduced dynamics of every "
                      "torque-free coordinate; the verdict assumes the sacrificed joint absorbs them");
  return f;
}

// Stops before the survey when it would be too large; the work is about the operations of H's
// straight-line program times the coordinates (dH/dq_k for each k, each h_ij once).
void check_size(const AnalysisModel& model, const AnalysisLimits& limits) {
  if (limits.max_work == 0) return;
  const unsigned n = model.inertia.rows();
  std::vector<ex> entries;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = a; b < n; ++b) entries.push_back(model.inertia(a, b));
  auto inputs = coordinate_inputs(model.coordinates);
  const std::size_t operations = ExpressionTape(inputs, entries).size() - inputs.size();
  const std::size_t work = operations * model.dof();
  if (work <= limits.max_work) return;
  throw AnalysisSizeError("analyze " + model.robot->name + ": too large for the size guard: H(q) has " +
                          std::to_string(operations) + " operations (its straight-line program at the parameter values)" +
                          " over " + std::to_string(model.dof()) + " coordinates, " + std::to_string(work) +
                          " units of work (operations x coordinates) > " + limits.limit_option + " " +
                          std::to_string(limits.max_work) + "; run with " + limits.limit_option + " " +
                          std::to_string(work) + " (or 0: no limit) to analyze it anyway, with progress on stderr");
}

}  // namespace

AnalysisReport analyze_failures(const RobotDescription& robot,
                                const std::vector<std::vector<std::string>>& failure_sets,
                                const AnalysisLimits& limits) {
  auto start = std::chrono::steady_clock::now();
  AnalysisReport report;
  Progress progress("analyze " + robot.name, 0);
  progress.step("deriving H(q) (" + std::to_string(robot.links.size()) + " links)");
  report.model = build_analysis_model(robot);
  auto clock = start;
  trace("model", clock);
  const AnalysisModel& model = report.model;
  report.robot = robot.name;
  report.description = robot.description;
  report.base_mode = to_string(robot.base.mode);
  report.geometry = robot.geometry == Geometry::planar ? "planar" : "spatial";
  for (const auto& c : model.coordinates) {
    report.coordinates.push_back(c.name);
    report.actuated.push_back(c.actuated);
  }
  for (const auto& name : robot.symbol_order) report.parameter_values.emplace_back(name, to_text(robot.symbol_defaults.at(name)));
  report.notes = model.notes;
  report.branches = branch_structure(model);
  if (robot.flexible())
    report.notes.push_back("flexible joints (paper 2): the verdicts use the inertia matrix only (paper 1); the coupling "
                           "of motor and link through the drive springs K (paper 2 eq. 16a) is not taken into account");

  std::vector<std::vector<int>> sets;
  if (failure_sets.empty()) {
    for (int k = 0; k < static_cast<int>(model.dof()); ++k)
      if (!model.coordinates[k].is_base || model.coordinates[k].actuated) sets.push_back({k});
  } else {
    for (const auto& names : failure_sets) sets.push_back(resolve(model, names));
  }
  check_size(model, limits);
  ExactZeroTester tester(model.coordinates, {});
  WorkspaceSampler sampler(model.coordinates);
  report.survey = survey_ignorability(model, tester, [&](const std::string& what) { progress.step(what); });
  trace("ignorability survey", clock);
  CouplingTable couplings(model, tester);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    std::vector<std::string> fnames;
    for (int c : sets[k]) fnames.push_back(model.coordinates[c].name);
    progress.step("failure " + std::to_string(k + 1) + "/" + std::to_string(sets.size()) + " (" + joined(fnames) +
                  "): coupling, output controllability, ignorability, sacrifice");
    report.failures.push_back(analyze_failure(model, tester, sampler, sets[k], report.survey, couplings));
    FailureAnalysis& f = report.failures.back();
    for (int fi : f.failed) {
      auto cross = cross_branch_couplings(model, tester, report.branches, fi, f.couplings);
      f.cross_branch.insert(f.cross_branch.end(), cross.begin(), cross.end());
    }
  }
  std::vector<CrossBranchCoupling> all_cross;
  for (const auto& f : report.failures) all_cross.insert(all_cross.end(), f.cross_branch.begin(), f.cross_branch.end());
  confirm_branch_decoupling(report.branches, all_cross);
  trace("branches", clock);
  progress.finish();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace recoverdyn::analysis
