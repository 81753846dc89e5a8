// A scenario's `parameters:` set the robot's design parameters for one run; the kernels take them
// at every call, so the physics changes with no regeneration. Paper 1 Figs. 4 and 6: the Fig. 4
// scenario (robot with l2 = 0.5, q1 drifts under the PD law 23) run with `parameters: {l2: 0}`
// is the Fig. 6 run (the robot generated with l2 = 0: q2 ignorable, no drift).
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace recoverdyn;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

runtime::SimulationResult run(const runtime::Scenario& scenario) {
  runtime::RobotModel model(*scenario.kernels);
  runtime::apply_parameters(scenario, model);
  auto controller = runtime::make_controller(scenario, model);
  runtime::Simulator simulator(model, *controller, scenario.setup);
  return simulator.run();
}

}  // namespace

TEST_CASE("Fig. 4's scenario with parameters {l2: 0} converges like the l2 = 0 robot of Fig. 6", "[runtime][parameters]") {
  const std::string fig4 = test::scenario_path("pd1991_fig4_drift");
  const runtime::Scenario drift = runtime::load_scenario(fig4, test::generated_lookup());
  const runtime::Scenario counterweight =
      runtime::parse_scenario(read_text(fig4) + "\nparameters: {l2: 0}\n", fig4, test::generated_lookup());
  const runtime::Scenario stable = runtime::load_scenario(test::scenario_path("pd1991_fig6_stable"), test::generated_lookup());
  REQUIRE(counterweight.robot_name == "pd1991_free_floating");
  REQUIRE(stable.robot_name == "pd1991_free_floating_l2zero");
  const runtime::SimulationResult a = run(drift), b = run(counterweight), c = run(stable);
  REQUIRE(b.completed);
  REQUIRE(c.completed);
  REQUIRE(b.rows.size() == c.rows.size());
  // Same physics from two kernels (l2 a parameter set to 0, l2 folded to 0): equal trajectories
  // up to the integrator tolerance.
  double largest = 0;
  for (const char* column : {"q1", "q2", "theta0"})
    for (std::size_t r = 0; r < b.rows.size(); ++r)
      largest = std::max(largest, std::abs(b.rows[r][b.column(column)] - c.rows[r][c.column(column)]));
  CHECK(largest < 1e-6);
  // And not the drifting run: with l2 = 0.5 joint 1 ends elsewhere (eq. 16).
  const double q1_drift = a.rows.back()[a.column("q1")], q1_stable = b.rows.back()[b.column("q1")];
  CHECK(std::abs(q1_drift - q1_stable) > 1e-2);
}

TEST_CASE("scenario parameters that the robot does not have are input errors at their line", "[runtime][parameters]") {
  const std::string fig4 = test::scenario_path("pd1991_fig4_drift");
  const std::string text = read_text(fig4);
  try {
    runtime::parse_scenario(text + "\nparameters:\n  l9: 0.1\n", fig4, test::generated_lookup());
    FAIL("accepted an unknown parameter");
  } catch (const runtime::ScenarioError& e) {
    CHECK(e.field() == "parameters.l9");
    CHECK(e.line() > 0);
    CHECK(std::string(e.what()).find("l2") != std::string::npos);  // lists the robot's parameters
  }
  CHECK_THROWS_AS(runtime::parse_scenario(text + "\nparameters: {l2: abc}\n", fig4, test::generated_lookup()),
                  runtime::ScenarioError);
  CHECK_THROWS_AS(runtime::parse_scenario(text + "\nparameters: [l2]\n", fig4, test::generated_lookup()),
                  runtime::ScenarioError);
}
