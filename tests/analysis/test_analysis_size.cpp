// The analysis of a longer free-floating chain (the rational H* of paper 1 eq. A4), decided by
// exact evaluation with derivatives carried along every coordinate, against what the mechanics
// says and against the route that builds each dH/dq_i symbolically; the forward-mode derivative
// test on small identities; the size guard (exit status 2, the option that helps) and progress.
#include "generator/analysis/failure_analysis.hpp"
#include "generator/analysis/modular_derivatives.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace recoverdyn;
using namespace recoverdyn::analysis;

namespace {

// A planar N-link chain on a free-floating base (paper 1 Table I values, numeric); the last
// link's CM at `last_l` from its joint.
RobotDescription free_floating_chain(int n, const std::string& last_l) {
  std::string y = "robot: planar" + std::to_string(n) + "_free\ngeometry: planar\n"
                  "base: {mode: free-floating, m: 40, I: 6.667, r0: 0.5}\nlinks:\n";
  for (int i = 1; i <= n; ++i)
    y += "  - {name: link" + std::to_string(i) + ", joint: q" + std::to_string(i) +
         ", l: " + (i == n ? last_l : std::string("0.5")) + ", r: 0.5, m: " + (i % 2 ? "4" : "3") +
         ", I: " + (i % 2 ? "0.333" : "0.25") + "}\n";
  return parse_robot_description(y);
}

std::string run_cli(const std::string& arguments, int& status) {
  const std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buffer[4096];
  while (std::size_t k = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, k);
  const int raw = pclose(pipe);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

}  // namespace

TEST_CASE("Free-floating planar 4-link chain: every joint coupled, none ignorable, each failure drifts",
          "[analysis][size]") {
  RobotDescription robot = free_floating_chain(4, "0.5");
  AnalysisReport report = analyze_failures(robot, {});
  REQUIRE(report.failures.size() == 4);
  // H* depends on every angle, q1 included: joint 1 turns the chain against the spacecraft,
  // which moves the system CM relative to the links (nothing is rotationally symmetric).
  for (const auto& s : report.survey) {
    INFO(report.name(s.coordinate) << ": " << s.method);
    CHECK(!s.ignorable);
    CHECK(s.method.rfind("exact torus evaluation", 0) == 0);
    CHECK(!s.nonzero_entries.empty());
  }
  for (const auto& f : report.failures) {
    CHECK(f.coupled_with.size() == 3);  // a planar chain with links of nonzero length: h_ij != 0
    CHECK(f.verdict == Verdict::recoverable_drift);
    CHECK(f.recommendation.sacrifice.size() == 1);
  }
  // The same verdicts and the same nonzero entries through the symbolic derivatives of H.
  ExactZeroTester tester(report.model.coordinates, {});
  for (int k = 0; k < 4; ++k) {
    IgnorabilityResult r = analyze_ignorability(report.model, tester, k, false);
    CHECK(r.ignorable == report.survey[k].ignorable);
    CHECK(r.nonzero_entries == report.survey[k].nonzero_entries);
  }
  // Numerically: H changes along every joint at a generic configuration.
  DynamicsEvaluator eval(report.model.dynamics);
  const std::vector<double> q = {0.3, -0.7, 1.1, 0.4}, rest(4, 0.0);
  for (int k = 0; k < 4; ++k) {
    std::vector<double> moved = q;
    moved[k] += 1e-3;
    auto a = eval.evaluate(q, rest), b = eval.evaluate(moved, rest);
    double change = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) change = std::max(change, std::abs(a.H[i][j] - b.H[i][j]));
    CHECK(change > 1e-6);
  }
}

TEST_CASE("Free-floating chain with the last CM on its joint axis: that joint is ignorable (paper 1 Fig. 3)",
          "[analysis][size]") {
  // l4 = 0: turning link 4 about its own CM changes no distance in the system, and its planar
  // inertia is the same in every orientation - H* does not depend on q4 (the l2 = 0 of Fig. 3).
  RobotDescription robot = free_floating_chain(4, "0");
  AnalysisReport report = analyze_failures(robot, {{"q4"}});
  for (const auto& s : report.survey) {
    INFO(report.name(s.coordinate) << ": " << s.method);
    CHECK(s.ignorable == (report.name(s.coordinate) == "q4"));
  }
  CHECK(report.survey[3].method.find("8 points") != std::string::npos);  // a zero needs every point
  REQUIRE(report.failures.size() == 1);
  CHECK(report.failures[0].verdict == Verdict::recoverable_stable);
}

TEST_CASE("Modular forward-mode derivatives certify nonzero and keep torus identities zero", "[analysis][size]") {
  std::vector<Coordinate> q = {make_coordinate("q1", CoordinateKind::revolute, false, true),
                               make_coordinate("q2", CoordinateKind::prismatic, false, true)};
  const GiNaC::ex c = q[0].c, s = q[0].s, x = q[1].q;
  // c^2 + s^2: constant on the torus; c: -s; x c/(2+c) + 2x/(2+c) = x: no q1 dependence;
  // x^2/(2+s): depends on both.
  auto r = modular_derivative_test({c * c + s * s, c, x * c / (2 + c) + 2 * x / (2 + c), x * x / (2 + s)}, q,
                                   {0, 1}, 4);
  REQUIRE(r);
  CHECK(r->derivative_nonzero[0] == std::vector<bool>{false, true, false, true});
  CHECK(r->derivative_nonzero[1] == std::vector<bool>{false, false, true, true});
  CHECK(r->value_nonzero == std::vector<bool>{true, true, true, true});
  CHECK(r->points == std::vector<int>{1, 1});
}

TEST_CASE("Size guard: a request over the limit stops with exit status 2 and names the option", "[analysis][size]") {
  // A numeric chain (no design conditions to solve): each run takes a fraction of a second.
  RobotDescription robot = free_floating_chain(2, "0.5");
  AnalysisLimits tight;
  tight.max_work = 10;
  CHECK_THROWS_AS(analyze_failures(robot, {}, tight), AnalysisSizeError);
  CHECK_THROWS_AS(analyze_failures(robot, {}, tight), InputError);
  const std::string yaml = (std::filesystem::temp_directory_path() /
                            ("recoverdyn_size_" + std::to_string(::getpid()) + ".yaml")).string();
  {
    std::ofstream f(yaml);
    f << "robot: planar2_free\ngeometry: planar\nbase: {mode: free-floating, m: 40, I: 6.667, r0: 0.5}\nlinks:\n"
         "  - {name: link1, joint: q1, l: 0.5, r: 0.5, m: 4, I: 0.333}\n"
         "  - {name: link2, joint: q2, l: 0.5, r: 0.5, m: 3, I: 0.25}\n";
  }
  int status = 0;
  const std::string out = run_cli("analyze '" + yaml + "' --max-work 10 2>&1", status);
  CHECK(status == 2);
  CHECK(out.find("too large") != std::string::npos);
  CHECK(out.find("operations") != std::string::npos);
  CHECK(out.find("--max-work") != std::string::npos);
  CHECK(out.find("internal error") == std::string::npos);
  // Within the default limit, and with progress forced on: the steps on stderr, the report on stdout.
  const std::string quiet = run_cli("analyze '" + yaml + "' 2>&1 >/dev/null", status);
  CHECK(status == 0);
  CHECK(quiet.empty());  // a short run stays silent
  setenv("RECOVERDYN_PROGRESS", "always", 1);
  const std::string shown = run_cli("analyze '" + yaml + "' 2>&1 >/dev/null", status);
  unsetenv("RECOVERDYN_PROGRESS");
  std::filesystem::remove(yaml);
  CHECK(status == 0);
  CHECK(shown.find("ignorability survey") != std::string::npos);
  CHECK(shown.find("failure 2/2 (q2)") != std::string::npos);
  CHECK(shown.find("done") != std::string::npos);
}
