// A kinematic tree compiled at run time (generator/compile): a two-arm spacecraft that no build
// contains simulates through the robot cache with its parent array and named end effectors in
// the loaded table (CSV columns per end effector, structure columns), and `plot` draws one
// polyline per branch, each from its parent's joint. The stick figure's branches are also
// checked on a hand with two fingers on one link (a branch off a joint, not the base).
#include <catch2/catch.hpp>

#include "generator/cli/plot_figure.hpp"
#include "tests/compile/cli_run.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using namespace recoverdyn::test;

// Two one-link arms on opposite sides of a free-floating spacecraft (plausible values: 100 kg,
// 1 m links of 4 kg); written by the test so that it is compiled at run time.
const char* two_arms = R"(robot: test_two_arm_tree
description: two one-link arms on a free-floating spacecraft (written by the test)
geometry: planar
base: {mode: free-floating, m: 100, I: 16.7, r0: 0.5}
links:
  - {name: a1, joint: qa, l: 0.5, r: 0.5, m: 4, I: 0.333}
  - {name: b1, joint: qb, parent: base, mount: {r0: 0.5, angle: pi}, l: 0.5, r: 0.5, m: 4, I: 0.333}
end_effectors:
  hand_a: {link: a1}
  hand_b: {link: b1}
)";

const char* two_arms_scenario = R"(scenario: test_two_arm_tree_recovery
robot: two_arms.yaml
failed_joints: [qa]
controller: {law: recovery, sacrificed: qb, kp: 4, kd: 4, set_points: {qa_deg: 20}}
initial: {qa_deg: 0, qb_deg: 30}
duration: 1
output_period: 0.1
)";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

// The first frame's points of every polyline the animated SVG draws with `stroke`.
std::vector<std::string> first_frames(const std::string& svg, const std::string& stroke) {
  std::vector<std::string> out;
  const std::regex polyline("<polyline [^>]*stroke=\"" + stroke + "\"[^>]* points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), polyline); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

}  // namespace

TEST_CASE("a tree compiled at run time has its end-effector columns, and the plot follows its parents", "[compile][tree]") {
  Scratch s;
  write_file(s.dir / "two_arms.yaml", two_arms);
  write_file(s.dir / "scenario.yaml", two_arms_scenario);
  const fs::path cache = s.dir / "cache", csv = s.dir / "run.csv";
  Run simulate = run(cache, "simulate -q '" + (s.dir / "scenario.yaml").string() + "' -o '" + csv.string() + "'");
  INFO(simulate.err);
  REQUIRE(simulate.status == 0);
  std::istringstream text(read_file(csv));
  std::string line;
  std::getline(text, line);
  const std::vector<std::string> columns = split(line);
  auto index = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    REQUIRE(it != columns.end());
    return static_cast<std::size_t>(it - columns.begin());
  };
  std::vector<std::vector<double>> rows;
  while (std::getline(text, line)) {
    rows.emplace_back();
    for (const auto& cell : split(line)) rows.back().push_back(std::stod(cell));
  }
  REQUIRE(rows.size() == 11);
  for (const auto& v : rows) {
    CHECK(v[index("joint1_parent")] == 0);
    CHECK(v[index("joint2_parent")] == 0);
    CHECK(v[index("hand_a_link")] == 1);
    CHECK(v[index("hand_b_link")] == 2);
    CHECK(v[index("hand_a_x")] == Approx(v[index("ee_x")]).margin(1e-12));
    CHECK(std::hypot(v[index("hand_b_x")] - v[index("joint2_x")], v[index("hand_b_y")] - v[index("joint2_y")]) ==
          Approx(1.0).margin(1e-9));
    CHECK(v[index("tau_qa")] == 0.0);
  }
  // Law (12) through the other arm drives qa along q_des (1 - e^{-2t} (1 + 2t)).
  const double t = rows.back()[index("t")];
  CHECK(rows.back()[index("qa")] == Approx(20 * M_PI / 180 * (1 - std::exp(-2 * t) * (1 + 2 * t))).margin(1e-6));

  // The plot: one arm polyline per branch, both from the spacecraft CM, and a path per hand.
  const fs::path prefix = s.dir / "plot";
  Run plot = run(cache, "plot '" + csv.string() + "' -o '" + prefix.string() + "' --animation 2");
  INFO(plot.err);
  REQUIRE(plot.status == 0);
  const std::string svg = read_file(prefix.string() + "_animation.svg");
  const std::vector<std::string> arms = first_frames(svg, "#444444"), paths = first_frames(svg, "#1f77b4");
  REQUIRE(arms.size() == 2);
  CHECK(paths.size() == 2);
  auto points = [](const std::string& p) {
    std::vector<std::string> out;
    std::istringstream in(p);
    for (std::string xy; in >> xy;) out.push_back(xy);
    return out;
  };
  const auto a = points(arms[0]), b = points(arms[1]);
  REQUIRE(a.size() == 3);
  REQUIRE(b.size() == 3);
  CHECK(a.front() == b.front());  // base CM
  CHECK(a[1] != b[1]);            // the two shoulders
}

TEST_CASE("the stick figure follows the parent array: fingers branch off the wrist", "[compile][tree]") {
  // joint1 -> joint2 (wrist) -> fingers joint3, joint4 on the wrist link; one point per finger.
  const std::vector<std::string> columns{"t",        "base_x",   "base_y",   "joint1_x",      "joint1_y",      "joint2_x",
                                         "joint2_y", "joint3_x", "joint3_y", "joint4_x",      "joint4_y",      "ee_x",
                                         "ee_y",     "left_x",   "left_y",   "right_x",       "right_y",       "joint1_parent",
                                         "joint2_parent", "joint3_parent", "joint4_parent", "left_link", "right_link"};
  std::vector<double> row(columns.size(), 0.0);
  const std::vector<std::pair<std::string, double>> structure{
      {"joint1_parent", 0}, {"joint2_parent", 1}, {"joint3_parent", 2}, {"joint4_parent", 2}, {"left_link", 3}, {"right_link", 4}};
  for (const auto& [name, value] : structure)
    row[static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin())] = value;
  const recoverdyn::cli::StickFigure figure = recoverdyn::cli::stick_figure(columns, row);
  REQUIRE(figure.branches.size() == 2);
  CHECK(figure.branches[0] == std::vector<std::string>{"base", "joint1", "joint2", "joint3", "left"});
  CHECK(figure.branches[1] == std::vector<std::string>{"joint2", "joint4", "right"});
  CHECK(figure.paths == std::vector<std::string>{"left", "right"});
  // Without structure columns: the serial chain of old.
  const std::vector<std::string> serial{"t", "base_x", "base_y", "joint1_x", "joint1_y", "joint2_x", "joint2_y", "ee_x", "ee_y"};
  const recoverdyn::cli::StickFigure chain = recoverdyn::cli::stick_figure(serial, std::vector<double>(serial.size(), 0.0));
  REQUIRE(chain.branches.size() == 1);
  CHECK(chain.branches[0] == std::vector<std::string>{"base", "joint1", "joint2", "ee"});
  CHECK(chain.paths == std::vector<std::string>{"ee"});
}
