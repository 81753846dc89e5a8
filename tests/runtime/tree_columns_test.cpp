// CSV columns of a kinematic tree: every named end effector's inertial position after the ee_*
// columns (the first named one is ee itself), and the constant structure columns `plot` draws
// the branches from (joint<k>_parent, <ee>_link). The positions are checked against the tree's
// geometry row by row: each link spans its parent's joint to its own at the link's length, each
// arm's point sits l + r beyond its last joint. A serial robot's columns are unchanged.
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace recoverdyn;

namespace {

double distance(const runtime::SimulationResult& r, const std::vector<double>& row, const std::string& a,
                const std::string& b) {
  return std::hypot(row[r.column(a + "_x")] - row[r.column(b + "_x")], row[r.column(a + "_y")] - row[r.column(b + "_y")]);
}

}  // namespace

TEST_CASE("a tree's CSV has a column pair per named end effector and its parent array", "[runtime][tree]") {
  REQUIRE(generated::builtin_registry().find("dual_arm_free_floating") != nullptr);
  const test::ScenarioRun run = test::run_scenario("dual_arm_cross_recovery", test::generated_lookup(), [](runtime::Scenario& s) {
    s.setup.duration = 0.3;
    s.setup.output_period = 0.1;
  });
  const runtime::SimulationResult& r = run.result;
  REQUIRE(r.completed);
  REQUIRE(r.rows.size() >= 3);
  for (const char* c : {"arm_a_x", "arm_a_y", "arm_b_x", "arm_b_y", "arm_a_link", "arm_b_link"}) CHECK(r.has_column(c));
  CHECK(!r.has_column("arm_a_z"));
  // After the existing ee columns, in description order, before the energies.
  CHECK(r.column("ee_y") + 1 == r.column("arm_a_x"));
  CHECK(r.column("arm_a_y") + 1 == r.column("arm_b_x"));
  CHECK(r.column("arm_b_y") < r.column("kinetic_energy"));

  const std::vector<int> parents{0, 1, 2, 0, 4, 5};  // 1-based joints, 0 the base
  for (const auto& row : r.rows) {
    for (int k = 1; k <= 6; ++k) CHECK(row[r.column("joint" + std::to_string(k) + "_parent")] == parents[k - 1]);
    CHECK(row[r.column("arm_a_link")] == 3);
    CHECK(row[r.column("arm_b_link")] == 6);
    // The first named end effector is the primary one.
    CHECK(std::abs(row[r.column("arm_a_x")] - row[r.column("ee_x")]) <= 1e-12);
    CHECK(std::abs(row[r.column("arm_a_y")] - row[r.column("ee_y")]) <= 1e-12);
    // Inertial positions along the tree: mounts rA = rB = 0.5 from the spacecraft CM, 1 m links.
    CHECK(distance(r, row, "joint1", "base") == Approx(0.5).margin(1e-12));
    CHECK(distance(r, row, "joint4", "base") == Approx(0.5).margin(1e-12));
    for (int k : {2, 3, 5, 6})
      CHECK(distance(r, row, "joint" + std::to_string(k), "joint" + std::to_string(k - 1)) == Approx(1.0).margin(1e-12));
    CHECK(distance(r, row, "arm_a", "joint3") == Approx(1.0).margin(1e-12));
    CHECK(distance(r, row, "arm_b", "joint6") == Approx(1.0).margin(1e-12));
    // Arm B points away from arm A through the spacecraft: joints 1 and 4 are 1 m apart.
    CHECK(distance(r, row, "joint1", "joint4") == Approx(1.0).margin(1e-12));
  }
}

TEST_CASE("a serial robot's CSV has no tree columns", "[runtime][tree]") {
  const test::ScenarioRun run = test::run_scenario("pd1991_fig2_recovery", test::generated_lookup(), [](runtime::Scenario& s) {
    s.setup.duration = 0.1;
    s.setup.output_period = 0.1;
  });
  for (const auto& c : run.result.columns) {
    INFO(c);
    CHECK(c.find("_parent") == std::string::npos);
    CHECK(c.find("_link") == std::string::npos);
  }
  CHECK(run.result.column("ee_y") + 1 == run.result.column("kinetic_energy"));
}
