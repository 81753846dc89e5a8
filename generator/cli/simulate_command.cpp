// recoverdyn simulate SCENARIO.yaml [-o run.csv]: runs a scenario (robots/scenarios/*.yaml)
// on the generated kernels linked into this binary, or, for a robot that is not built in, on
// kernels generated and compiled at run time into the robot cache (generator/compile/
// robot_cache.hpp; the first run shows generating / compiling, later runs load the cached
// library), with the scenario's `parameters:` set, and writes the sampled run as CSV, atomically (temporary file + rename: an error or an interrupt leaves no half
// file). A run stopped early (singular controller, diverging motion) still writes the rows
// so far, prints why, and exits with status 3.
#include "generator/cli/cli_common.hpp"
#include "generated/registry.hpp"
#include "generator/compile/robot_cache.hpp"
#include "runtime/scenario/scenario.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace recoverdyn::cli {

namespace {

struct SimulateOptions {
  std::string scenario;
  std::string output;
  bool quiet = false;
};

std::string csv_text(const runtime::SimulationResult& r) {
  std::string out;
  for (std::size_t c = 0; c < r.columns.size(); ++c) out += (c ? "," : "") + r.columns[c];
  out += "\n";
  for (const auto& row : r.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      out += fmt::format("{:.12g}", row[c]);
    }
    out += "\n";
  }
  return out;
}

// Progress on stderr, only once a run has taken longer than a second.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()), last_(start_) {}
  void operator()(double t, double t_end) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    std::cerr << fmt::format("\rsimulating: {:5.1f}% (t = {:.3g} of {:.3g} s)", 100.0 * t / t_end, t, t_end) << std::flush;
  }
  void finish() {
    if (shown_) std::cerr << "\n";
  }

 private:
  bool quiet_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

int run_simulate(const SimulateOptions& o) {
  compile::RobotCache cache;
  auto lookup = [&](const runtime::RobotReference& robot) -> const runtime::KernelTable* {
    // A bare URDF (empty name) is always built from its file: a built-in robot of the same
    // name may have another base or other data.
    if (!robot.name.empty())
      if (const runtime::KernelTable* builtin = generated::builtin_registry().find(robot.name)) return builtin;
    const runtime::KernelTable& table = cache.load(robot.file, [&](const std::string& line) {
      if (!o.quiet) std::cerr << line << "\n";
    });
    return &table;
  };
  runtime::Scenario scenario = runtime::load_scenario(o.scenario, lookup);
  runtime::RobotModel model(*scenario.kernels);
  runtime::apply_parameters(scenario, model);
  std::unique_ptr<runtime::Controller> controller = runtime::make_controller(scenario, model);
  runtime::Simulator simulator(model, *controller, scenario.setup);
  Progress progress(o.quiet);
  runtime::SimulationResult result = simulator.run([&](double t, double t_end) { progress(t, t_end); });
  progress.finish();
  const std::string output = o.output.empty() ? scenario.name + ".csv" : o.output;
  write_file_atomically(output, csv_text(result));
  if (!o.quiet)
    std::cout << fmt::format("{}: {} on {}, {} rows (t = 0 .. {:.6g} s), {} rhs evaluations -> {}\n", scenario.name,
                             controller->description(), scenario.robot_name, result.rows.size(),
                             result.rows.empty() ? 0.0 : result.rows.back()[0], result.rhs_evaluations, output);
  if (!result.completed) {
    std::cerr << "recoverdyn: simulation stopped early at " << result.stop_reason << " (rows so far written to "
              << output << ")\n";
    return 3;
  }
  return 0;
}

}  // namespace

void register_simulate(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate a scenario on generated kernels and write a CSV");
  cmd->add_option("scenario", o->scenario, "scenario file (robots/scenarios/*.yaml)")->required();
  cmd->add_option("-o,--output", o->output, "CSV file to write (default: <scenario>.csv)");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress or summary");
  cmd->callback([o, &run] { run = [o] { return run_simulate(*o); }; });
}

}  // namespace recoverdyn::cli
