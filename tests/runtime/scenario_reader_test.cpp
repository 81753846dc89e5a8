// Scenario files: the shipped ones parse; bad ones are reported as file:line: field: reason.
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace recoverdyn;

namespace {

std::string robots_dir() { return std::string(RECOVERDYN_SOURCE_DIR) + "/robots"; }

// Parses a scenario text as if it were robots/scenarios/bad.yaml; returns the error message.
std::string error_of(const std::string& text) {
  try {
    runtime::parse_scenario(text, robots_dir() + "/scenarios/bad.yaml", test::hand_lookup());
  } catch (const runtime::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kGood =
    "robot: ../pd1991_fixed_2link.yaml\n"
    "failed_joints: [q1]\n"
    "controller: {law: recovery, sacrificed: q2, kp: 4, kd: 4, set_points: {q1_deg: 20}}\n"
    "initial: {q2_deg: 30}\n"
    "duration: 1\n"
    "output_period: 0.1\n";

}  // namespace

TEST_CASE("shipped paper scenarios parse with degrees converted") {
  for (const char* name : {"pd1991_fig4_drift", "pd1991_fig6_stable", "pd1991_fig2_recovery"}) {
    INFO(name);
    runtime::Scenario s = runtime::load_scenario(test::scenario_path(name), test::hand_lookup());
    CHECK(s.kernels != nullptr);
    CHECK(s.failed_joints.size() == 1);
  }
  runtime::Scenario fig4 = runtime::load_scenario(test::scenario_path("pd1991_fig4_drift"), test::hand_lookup());
  CHECK(fig4.setup.base_angle0 == Approx(39.6 * M_PI / 180));
  CHECK(fig4.setup.q0[0] == Approx(-134.2 * M_PI / 180));
  CHECK(fig4.setup.q0[1] == Approx(134.4 * M_PI / 180));
  CHECK(fig4.setup.qd0.norm() == 0.0);
  REQUIRE(fig4.pd_terms.size() == 1);
  CHECK(fig4.pd_terms[0].kp == 50);
  CHECK(fig4.pd_terms[0].kd == 45);
  CHECK(fig4.pd_terms[0].torque_joint == 0);
  CHECK(fig4.pd_terms[0].error_coordinate == 1);
  CHECK(error_of(kGood) == "(no error)");
}

TEST_CASE("bad scenarios name file, line and field") {
  const std::string file = robots_dir() + "/scenarios/bad.yaml";
  auto with_line = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  CHECK(error_of(with_line(kGood, "failed_joints: [q1]", "failed_joints: [q9]")) ==
        file + ":2: failed_joints[0]: 'q9' is not a coordinate of robot pd1991_fixed_2link (q1, q2)");
  CHECK_THAT(error_of(with_line(kGood, "duration: 1", "duration: -1")),
             Catch::StartsWith(file + ":5: duration: must be positive"));
  CHECK_THAT(error_of(with_line(kGood, "duration: 1", "duration: soon")),
             Catch::StartsWith(file + ":5: duration: 'soon' is not a number"));
  CHECK_THAT(error_of(with_line(kGood, "initial: {q2_deg: 30}", "initial: {q3_deg: 30}")),
             Catch::StartsWith(file + ":4: initial.q3_deg: unknown key 'q3_deg'"));
  CHECK_THAT(error_of(with_line(kGood, "sacrificed: q2", "sacrificed: q1")),
             Catch::StartsWith(file + ":3: controller.sacrificed: the sacrificed joint j must differ"));
  CHECK_THAT(error_of(with_line(kGood, "law: recovery", "law: magic")),
             Catch::StartsWith(file + ":3: controller.law: unknown law 'magic'"));
  CHECK_THAT(error_of(with_line(kGood, "robot: ../pd1991_fixed_2link.yaml", "robot: ../nothing.yaml")),
             Catch::StartsWith(file + ":1: robot: cannot open robot description"));
  CHECK_THAT(error_of(with_line(kGood, "output_period: 0.1\n", "output_period: 0.1\nspeed: 3\n")),
             Catch::StartsWith(file + ":7: speed: unknown key 'speed'"));
  CHECK_THAT(error_of(with_line(kGood, "duration: 1\n", "")),
             Catch::Contains("missing required field 'duration'"));
  CHECK_THAT(error_of("robot: [unclosed\n"), Catch::StartsWith(file + ":"));
  // A PD term may not drive a failed joint.
  CHECK_THAT(error_of("robot: ../pd1991_free_floating.yaml\nfailed_joints: [q2]\n"
                      "controller:\n  law: pd\n  terms:\n    - {torque: q2, error: q2, kp: 1, kd: 1}\n"
                      "duration: 1\noutput_period: 0.1\n"),
             Catch::StartsWith(file + ":6: controller.terms[0].torque: 'q2' has failed"));
}
