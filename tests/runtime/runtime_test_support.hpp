// Shared helpers of the runtime tests: running a shipped scenario against a kernel source
// (the hand-written tables of hand_kernels.hpp, or the generated ones when linked).
#pragma once

#include "runtime/scenario/scenario.hpp"
#include "generated/registry.hpp"
#include "tests/runtime/hand_kernels.hpp"

#include <string>

namespace recoverdyn::test {

inline std::string scenario_path(const std::string& name) {
  return std::string(RECOVERDYN_SOURCE_DIR) + "/robots/scenarios/" + name + ".yaml";
}

inline runtime::KernelLookup hand_lookup() {
  return [](const std::string& name) { return hand_kernels(name); };
}
inline runtime::KernelLookup generated_lookup() {
  return [](const std::string& name) { return generated::builtin_registry().find(name); };
}

struct ScenarioRun {
  runtime::Scenario scenario;
  runtime::SimulationResult result;
};

// Loads a scenario, optionally changes it, and runs it.
template <class Edit>
ScenarioRun run_scenario(const std::string& name, const runtime::KernelLookup& lookup, Edit edit) {
  ScenarioRun run{runtime::load_scenario(scenario_path(name), lookup), {}};
  edit(run.scenario);
  runtime::RobotModel model(*run.scenario.kernels);
  runtime::apply_parameters(run.scenario, model);
  auto controller = runtime::make_controller(run.scenario, model);
  runtime::Simulator simulator(model, *controller, run.scenario.setup);
  run.result = simulator.run();
  return run;
}
inline ScenarioRun run_scenario(const std::string& name, const runtime::KernelLookup& lookup) {
  return run_scenario(name, lookup, [](runtime::Scenario&) {});
}

inline double max_abs_after(const runtime::SimulationResult& r, const std::string& column, double t_from) {
  double m = 0;
  const std::size_t t = r.column("t"), c = r.column(column);
  for (const auto& row : r.rows)
    if (row[t] >= t_from) m = std::max(m, std::abs(row[c]));
  return m;
}

}  // namespace recoverdyn::test
