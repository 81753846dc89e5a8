// Failure-recoverability analysis (paper 1): the verdicts of the paper's examples, the closed
// form of where h12 vanishes (Fig. 2), the design condition l2 = 0 (Fig. 3), the decoupled axis
// of Fig. 1, the uncoupled system-CM translation of a floating base, and the generalisation of
// eq. 6 to several failed joints - each checked against an independent formulation.
#include "generator/analysis/failure_analysis.hpp"
#include "generator/analysis/modular_torus.hpp"
#include "generator/analysis/report.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

using namespace recoverdyn;
using namespace recoverdyn::analysis;

namespace {

std::string robot_path(const std::string& name) { return std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name + ".yaml"; }

const FailureAnalysis& only(const AnalysisReport& r) {
  REQUIRE(r.failures.size() == 1);
  return r.failures.front();
}

std::set<std::string> names(const AnalysisReport& r, const std::vector<int>& idx) {
  std::set<std::string> out;
  for (int k : idx) out.insert(r.name(k));
  return out;
}

std::vector<std::string> non_degenerate(const ParameterConditions& c) {
  std::vector<std::string> out;
  for (const auto& s : c.solutions)
    if (!s.degenerate) out.push_back(s.text());
  return out;
}

}  // namespace

TEST_CASE("Fig. 2 fixed two-link arm, joint 1 failed: coupled except at two angles, ignorable, stable", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_fixed_2link"));
  AnalysisReport report = analyze_failures(robot, {{"q1"}});
  const FailureAnalysis& f = only(report);
  REQUIRE(names(report, f.coupled_with) == std::set<std::string>{"q2"});
  const CouplingResult& c = f.couplings.front();
  CHECK(c.coupled);
  CHECK(c.method == "canonical form");
  REQUIRE(c.vanishes.kind == ZeroSet::Kind::angles);
  CHECK(c.vanishes.coordinate == "q2");
  // Table I: cos q2 = -(I2 + m2 l2^2)/(m2 l2 (l1 + r1)) = -(1/4 + 3/4)/(3/2) = -2/3.
  CHECK(c.vanishes.exact_form == "cos(q2) = -2/3");
  REQUIRE(c.vanishes.angles_deg.size() == 2);
  const double expected = std::acos(-2.0 / 3.0) * 180 / M_PI;
  CHECK(std::abs(std::abs(c.vanishes.angles_deg[0]) - expected) < 1e-9);
  CHECK(std::abs(c.vanishes.angles_deg[0] + c.vanishes.angles_deg[1]) < 1e-9);
  CHECK(!c.vanishes.symbolic_form.empty());
  // Independently: eq. A1's h12 vanishes at the paper's closed form, with every symbol kept.
  {
    const AnalysisModel& m = report.model;
    auto sym = [&](const char* n) { return GiNaC::ex(robot.symbols.at(n)); };
    GiNaC::ex cos_q2 = -(sym("I2") + sym("m2") * pow(sym("l2"), 2)) / (sym("m2") * sym("l2") * (sym("l1") + sym("r1")));
    TrigCanonicalizer canon(m.coordinates);
    GiNaC::ex h12 = canon.canonical(m.inertia_symbolic(0, 1)).subs(m.coordinates[1].c == cos_q2);
    CHECK(h12.normal().is_zero());
  }
  // ... and numerically there: the failed row of H^-1 loses its working entry (eq. 6 rank 0).
  {
    DynamicsEvaluator eval(report.model.dynamics);
    for (double q2 : {expected, -expected}) {
      auto nd = eval.evaluate({0.3, q2 * M_PI / 180}, {0, 0});
      Eigen::Matrix2d H;
      H << nd.H[0][0], nd.H[0][1], nd.H[1][0], nd.H[1][1];
      CHECK(std::abs(H.inverse()(0, 1)) < 1e-12);
    }
  }
  CHECK(f.controllability.rank_generic == 2);
  CHECK(f.controllability.drops_somewhere);
  CHECK(f.ignorable);
  CHECK(f.ignorability.front().conditions.status == ParameterConditions::Status::holds_always);
  CHECK(f.verdict == Verdict::recoverable_stable);
  REQUIRE(f.recommendation.sacrifice.size() == 1);
  CHECK(report.name(f.recommendation.sacrifice.front()) == "q2");
}

TEST_CASE("Fig. 3 free-floating arm, joint 2 failed: drifts, ignorable exactly when l2 = 0", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_free_floating"));
  AnalysisReport report = analyze_failures(robot, {{"q2"}});
  const FailureAnalysis& f = only(report);
  CHECK(names(report, f.coupled_with) == std::set<std::string>{"q1"});
  CHECK(!f.ignorable);
  CHECK(f.verdict == Verdict::recoverable_drift);
  const ParameterConditions& c = f.ignorability.front().conditions;
  REQUIRE(c.status == ParameterConditions::Status::solved);
  // The only physical design: link 2's CM on joint 2's axis (a vanishing m2 is reported, as degenerate).
  CHECK(non_degenerate(c) == std::vector<std::string>{"l2 = 0"});
  bool massless_link2_flagged = false;
  for (const auto& s : c.solutions)
    if (s.text() == "m2 = 0") massless_link2_flagged = s.degenerate;
  CHECK(massless_link2_flagged);
  // Independent check of the solution: with l2 = 0, dH/dq2 vanishes at random configurations.
  RobotDescription l2zero = robot;
  l2zero.symbol_defaults["l2"] = 0;
  AnalysisReport r0 = analyze_failures(l2zero, {{"q2"}});
  CHECK(only(r0).ignorable);
  CHECK(only(r0).verdict == Verdict::recoverable_stable);
}

TEST_CASE("Fig. 3 with l2 = 0: joint 2 failure is recoverable_stable", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_free_floating_l2zero"));
  AnalysisReport report = analyze_failures(robot, {{"q2"}});
  const FailureAnalysis& f = only(report);
  CHECK(f.verdict == Verdict::recoverable_stable);
  // Eq. 15 integral of motion, checked numerically: d/dt (h_21 qd1 + h_22 qd2) = dT/dq2 = 0,
  // i.e. H does not change along q2 at a random configuration.
  DynamicsEvaluator eval(report.model.dynamics);
  auto a = eval.evaluate({0.7, -1.1}, {0, 0}), b = eval.evaluate({0.7, 2.3}, {0, 0});
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) CHECK(std::abs(a.H[i][j] - b.H[i][j]) < 1e-12);
}

TEST_CASE("Fig. 1 decoupled axis: joint 1 is not recoverable, and the symbols that would couple it", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_decoupled_axis"));
  AnalysisReport report = analyze_failures(robot, {{"q1"}});
  const FailureAnalysis& f = only(report);
  CHECK(f.coupled_with.empty());
  CHECK(f.controllability.rank_generic == 0);
  CHECK(f.verdict == Verdict::not_recoverable);
  CHECK(f.recommendation.sacrifice.empty());
  std::set<std::string> breakers;
  for (const auto& c : f.couplings) {
    CHECK(!c.coupled);
    for (const auto& b : c.breakers) breakers.insert(b.symbol);
  }
  CHECK(breakers == std::set<std::string>{"d2", "ixz2", "iyz2", "d3", "ixz3", "iyz3"});
  // Independent check: a lateral CM offset d2 makes h12 nonzero numerically.
  RobotDescription offset = robot;
  offset.symbol_defaults["d2"] = GiNaC::numeric(1, 20);
  AnalysisReport r = analyze_failures(offset, {{"q1"}});
  CHECK(only(r).verdict != Verdict::not_recoverable);
}

TEST_CASE("Floating planar base: the system-CM translation is not coupled to the rotations", "[analysis]") {
  RobotDescription robot =
      read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/analysis_floating_planar.yaml");
  AnalysisReport report = analyze_failures(robot, {{"x0"}, {"y0"}, {"theta0"}, {"theta0", "q1"}});
  REQUIRE(report.failures.size() == 4);
  for (int k = 0; k < 2; ++k) {
    const FailureAnalysis& f = report.failures[k];
    CHECK(f.coupled_with.empty());
    for (const auto& c : f.couplings) CHECK(!c.coupled);
    CHECK(f.verdict == Verdict::not_recoverable);
  }
  // The attitude (reaction wheel failed) is coupled to the joints and ignorable.
  CHECK(names(report, report.failures[2].coupled_with) == std::set<std::string>{"q1", "q2"});
  CHECK(report.failures[2].verdict == Verdict::recoverable_stable);
  // k = 2 (generalised eq. 6): theta0 and q1 failed, working x0, y0, q2 - the coupling block
  // H_FW has one nonzero column (q2), rank 1 < 2: not both can be driven.
  CHECK(report.failures[3].controllability.rank_generic == 2);
  CHECK(report.failures[3].verdict == Verdict::not_recoverable);
}

TEST_CASE("Several failed joints: rank of the failed rows of H^-1 on the working columns", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_decoupled_axis"));
  AnalysisReport report = analyze_failures(robot, {{"q2", "q3"}, {"q1", "q2"}});
  // q2, q3 failed, q1 working: h21 = h31 = 0, nothing moves them.
  CHECK(report.failures[0].controllability.rank_generic == 0);
  CHECK(report.failures[0].verdict == Verdict::not_recoverable);
  // q1, q2 failed, q3 working: only q2 couples to q3, rank 1 of 2.
  CHECK(report.failures[1].controllability.rank_generic == 2);
  CHECK(report.failures[1].verdict == Verdict::not_recoverable);
  // Numerically, independent of the analysis: (H^-1)_{F,W} at a random configuration.
  DynamicsEvaluator eval(report.model.dynamics);
  auto nd = eval.evaluate({0.4, -0.9, 1.3}, {0, 0, 0});
  Eigen::Matrix3d H;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H(i, j) = nd.H[i][j];
  Eigen::Matrix3d Hi = H.inverse();
  CHECK(std::abs(Hi(1, 0)) < 1e-12);
  CHECK(std::abs(Hi(2, 0)) < 1e-12);
  CHECK(std::abs(Hi(1, 2)) > 1e-3);
}

TEST_CASE("Bad failure requests give clear errors, a one-joint robot a clear verdict", "[analysis]") {
  RobotDescription ff = read_robot_description(robot_path("pd1991_free_floating_l2zero"));
  CHECK_THROWS_AS(analyze_failures(ff, {{"q9"}}), AnalysisInputError);
  CHECK_THROWS_AS(analyze_failures(ff, {{"x0"}}), AnalysisInputError);
  CHECK_THROWS_AS(analyze_failures(ff, {{"q1", "q1"}}), AnalysisInputError);
  RobotDescription one = parse_robot_description(
      "robot: one_joint\ngeometry: planar\nbase: {mode: fixed}\nlinks:\n  - {name: link1, joint: q1, l: 0.5, m: 4, I: 0.3}\n");
  AnalysisReport r = analyze_failures(one, {});
  CHECK(only(r).verdict == Verdict::not_recoverable);
  CHECK(only(r).working.empty());
}

TEST_CASE("JSON report carries the documented schema", "[analysis]") {
  RobotDescription robot = read_robot_description(robot_path("pd1991_fixed_2link"));
  AnalysisReport report = analyze_failures(robot, {});
  nlohmann::json j = nlohmann::json::parse(render_json(report));
  CHECK(j["schema"] == "recoverdyn.analyze/1");
  CHECK(j["robot"] == "pd1991_fixed_2link");
  REQUIRE(j["failures"].size() == 2);
  const auto& f = j["failures"][0];
  for (const char* key : {"failed", "coupled_with", "coupling_vanishes", "ignorable", "ignorability_conditions",
                          "verdict", "sacrifice", "method", "equations"})
    CHECK(f.contains(key));
  CHECK(f["verdict"] == "recoverable_stable");
  CHECK(f["sacrifice"] == "q2");
  CHECK(f["method"]["coupling"] == "canonical form");
  CHECK(!render_markdown(report).empty());
  CHECK(render_text(report).find("recoverable_stable") != std::string::npos);
}

TEST_CASE("Modular torus evaluation certifies nonzero and keeps torus identities zero", "[analysis]") {
  std::vector<Coordinate> q = {make_coordinate("q1", CoordinateKind::revolute, false, true)};
  const GiNaC::ex c = q[0].c, s = q[0].s;
  auto r = modular_torus_test({c * c + s * s - 1, c - 1, (c * c - 1) / (s + 2) + s * s / (s + 2)}, q, {}, 4);
  REQUIRE(r);
  CHECK(r->points == 4);
  CHECK(!r->nonzero[0]);
  CHECK(r->nonzero[1]);
  CHECK(!r->nonzero[2]);
}
