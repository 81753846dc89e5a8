// The failure analysis across the branches of a kinematic tree (robots/dual_arm_free_floating.yaml):
// each joint's branch, the cross-branch couplings of a failed joint and the sacrifice from the
// other arm. Fixed base: the branches are decoupled exactly (h_ij = 0 identically, from the tree
// structure, confirmed by the exact test); free-floating: every joint of the other arm couples
// through the spacecraft, and no single design symbol (base mass, inertia, mounting distances)
// makes that coupling vanish.
#include "generator/analysis/failure_analysis.hpp"
#include "generator/analysis/report.hpp"
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

using namespace recoverdyn;
using namespace recoverdyn::analysis;

namespace {
std::string dual_arm_text() {
  std::ifstream in(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/dual_arm_free_floating.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string fixed_copy(std::string text) {
  const std::string from = "mode: free-floating";
  text.replace(text.find(from), from.size(), "mode: fixed");
  return text;
}
std::vector<std::string> names(const AnalysisReport& r, const std::vector<int>& idx) {
  std::vector<std::string> out;
  for (int k : idx) out.push_back(r.name(k));
  return out;
}
}  // namespace

TEST_CASE("dual arm on a fixed base: the branches are decoupled exactly", "[analysis][tree]") {
  const RobotDescription robot = parse_robot_description(fixed_copy(dual_arm_text()), "dual_arm_fixed.yaml");
  const AnalysisReport r = analyze_failures(robot, {{"qa1"}, {"qb2"}});
  REQUIRE(r.branches.several());
  REQUIRE(r.branches.branches.size() == 2);
  CHECK(r.branches.branches[0].name == "arm_a");  // named after the end effector of the leaf
  CHECK(r.branches.branches[1].name == "arm_b");
  CHECK(r.branches.branches[1].root_link == "b1");
  CHECK(r.branches.branch_name(r.model.index_of("qa3")) == "arm_a");
  CHECK(r.branches.branch_name(r.model.index_of("qb1")) == "arm_b");
  for (const auto& f : r.failures) {
    REQUIRE(f.cross_branch.size() == 1);
    CHECK(f.cross_branch[0].coupled.empty());
    CHECK(f.cross_branch[0].decoupled.size() == 3);
    // Within its own branch the failed joint still couples (paper 1 eq. 7 for a 3-link arm).
    CHECK(f.coupled_with.size() == 2);
    for (int j : f.coupled_with) CHECK(r.branches.branch_of[j] == r.branches.branch_of[f.failed[0]]);
  }
  REQUIRE(r.branches.notes.size() == 1);
  CHECK(r.branches.notes[0].find("decoupled") != std::string::npos);
}

TEST_CASE("dual arm on a free-floating base: the other arm couples through the spacecraft", "[analysis][tree]") {
  const RobotDescription robot = parse_robot_description(dual_arm_text(), "dual_arm_free_floating.yaml");
  const AnalysisReport r = analyze_failures(robot, {{"qa1"}});
  const FailureAnalysis& f = r.failures.at(0);
  CHECK(names(r, f.coupled_with) == std::vector<std::string>{"qa2", "qa3", "qb1", "qb2", "qb3"});
  REQUIRE(f.cross_branch.size() == 1);
  const CrossBranchCoupling& x = f.cross_branch[0];
  CHECK(r.branches.branches[x.branch].name == "arm_b");
  CHECK(names(r, x.coupled) == std::vector<std::string>{"qb1", "qb2", "qb3"});
  // No value of one design symbol alone makes the cross-arm coupling vanish identically (a
  // constant gcd of the exact point conditions); only the immovable-base limit does.
  REQUIRE(x.per_symbol.size() == 4);
  for (const auto& [symbol, verdict] : x.per_symbol) {
    INFO(symbol);
    CHECK(verdict == "never");
  }
  // The sacrifice may come from the other arm: qb1 ranks first for qa1
  // (robots/scenarios/dual_arm_cross_recovery.yaml runs it).
  REQUIRE(f.recommendation.sacrifice.size() == 1);
  CHECK(r.name(f.recommendation.sacrifice[0]) == "qb1");

  const nlohmann::json j = nlohmann::json::parse(render_json(r));
  CHECK(j["coordinate_branches"] == nlohmann::json({"arm_a", "arm_a", "arm_a", "arm_b", "arm_b", "arm_b"}));
  CHECK(j["branches"][1]["name"] == "arm_b");
  CHECK(j["failures"][0]["cross_branch"][0]["coupled_with"] == nlohmann::json({"qb1", "qb2", "qb3"}));
  CHECK(j["failures"][0]["cross_branch"][0]["vanishing_per_symbol"]["I0"] == "never");
  for (const auto& c : j["failures"][0]["coupling"]) CHECK(c.contains("branch"));
  CHECK(render_text(r).find("(branch arm_b)") != std::string::npos);
  CHECK(render_markdown(r).find("Across branches") != std::string::npos);
}
