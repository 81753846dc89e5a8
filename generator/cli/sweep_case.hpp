// One case of a sweep: its scenario read from the template (sweep_template.hpp), the exact
// verdict for its design (sweep_verdict.hpp), the simulation, and the metrics of the run - one
// CSV row. A case that cannot run (a singular configuration, a stalled integrator, a scenario the
// reader rejects) is still a row: its metrics empty and stop_reason saying why.
#pragma once

#include "generator/cli/sweep_spec.hpp"
#include "generator/cli/sweep_template.hpp"
#include "generator/cli/sweep_verdict.hpp"
#include "runtime/scenario/scenario.hpp"

#include <string>
#include <vector>

namespace recoverdyn::cli {

// The metric columns of a spec's metrics (max_abs_torque expands to max_abs_torque_<joint> for
// every joint; a failed joint's reads 0).
std::vector<std::string> metric_columns(const SweepSpec& spec);
// The whole CSV header: case, seed, the inputs, failed, verdict, the metric columns.
std::string sweep_header(const SweepSpec& spec);

// The metrics of a finished (or stopped) run of `scenario`, by column name, as CSV text.
std::vector<std::string> run_metrics(const SweepSpec& spec, const runtime::Scenario& scenario,
                                     const runtime::RobotModel& model, const runtime::SimulationResult& result);

// Runs case `index` and returns its CSV row (with the newline).
std::string run_sweep_case(const SweepSpec& spec, ExactVerdicts& verdicts, std::size_t index);

// A CSV field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);

}  // namespace recoverdyn::cli
