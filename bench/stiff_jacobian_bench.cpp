// The stiff integrators with the exact closed-loop Jacobian (runtime/simulation/
// closed_loop_jacobian.cpp: the robot's partials from the emitted derivative kernels, the law's
// exact or differenced) against finite differences of the right-hand side (rosenbrock4: 2 n + 2
// per step attempt; CVODE: its difference quotients, n per Jacobian), on the paper 2 scenarios
// Example 2 (law 45, 120 s) and Example 1 PID (law 34, 100 s of the quintic plus 50 s), each
// run whole, in one process on the generated kernels. Names: <scenario>/<method>/<jacobian>;
// counters: rhs (every right-hand side, those of differenced Jacobians included), jacobians,
// steps, rejected. See bench/README.md, "Stiff integration".
#include "generated/registry.hpp"
#include "runtime/scenario/scenario.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace recoverdyn::runtime;

void run_scenario(benchmark::State& state, const std::string& name, StiffMethod method, StiffJacobian jacobian) {
  const KernelLookup lookup = [](const RobotReference& robot) {
    return recoverdyn::generated::builtin_registry().find(robot.name);
  };
  Scenario s = load_scenario(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/scenarios/" + name + ".yaml", lookup);
  s.setup.stiff.method = method;
  s.setup.stiff.jacobian = jacobian;
  RobotModel model(*s.kernels);
  apply_parameters(s, model);
  const auto controller = make_controller(s, model);
  const Simulator simulator(model, *controller, s.setup);
  SimulationResult r;
  for (auto _ : state) {
    r = simulator.run();
    benchmark::DoNotOptimize(r.rows.data());
  }
  if (!r.completed) state.SkipWithError(r.stop_reason.c_str());
  state.counters["rhs"] = static_cast<double>(r.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(r.jacobian_evaluations);
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["rejected"] = static_cast<double>(r.rejected_steps);
}

void register_all() {
  for (const char* name : {"np2015_ex2_circle", "np2015_ex1_pid"})
    for (StiffMethod method : {StiffMethod::cvode_bdf, StiffMethod::rosenbrock4})
      for (StiffJacobian jacobian : {StiffJacobian::analytic, StiffJacobian::finite_difference}) {
        const std::string label = std::string(name) + "/" + to_string(method) + "/" + to_string(jacobian);
        benchmark::RegisterBenchmark(label.c_str(), [=](benchmark::State& st) { run_scenario(st, name, method, jacobian); })
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
      }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
