// The failure-recoverability analysis on a real arm: the Universal Robots UR5 of robots/ur5.urdf,
// on a fixed base (the URDF read directly) and on a free-floating spacecraft (the overlay
// robots/ur5_free_floating.yaml, elbow passive). The free-floating inertia matrix H* = J - W^T D^-1 W
// (paper 1 eqs. A2-A4) is far too large for canonical forms, so its verdicts come from exact
// evaluation mod 2^61-1 on the torus. Each verdict is checked here against what the mechanics
// says, and against the generated kernels (a separate derivation path: closed-form base
// elimination, CSE'd C++), evaluated in floating point only as a cross-check.
#include "generator/analysis/failure_analysis.hpp"
#include "generated/registry.hpp"
#include "generator/analysis/modular_torus.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/symbolic/coordinates.hpp"
#include "runtime/model/kernel_table.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>

using namespace recoverdyn;
using namespace recoverdyn::analysis;

namespace {

std::string robot_file(const std::string& name) { return std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name; }

// Random configurations well inside the torus (no special angles).
std::vector<std::vector<double>> random_configurations(int count, int dof, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<std::vector<double>> out(count, std::vector<double>(dof));
  for (auto& q : out)
    for (auto& v : q) v = angle(rng);
  return out;
}

Eigen::MatrixXd kernel_mass_matrix(const runtime::KernelTable& k, const std::vector<double>& q) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> H(k.dof, k.dof);
  k.mass_matrix(q.data(), H.data(), nullptr);
  return H;
}

// Largest change of H(q) when coordinate `k` alone moves by 1 rad, relative to |H|, over the samples.
double relative_change_along(const runtime::KernelTable& kernels, int k, const std::vector<std::vector<double>>& samples) {
  double worst = 0;
  for (auto q : samples) {
    Eigen::MatrixXd a = kernel_mass_matrix(kernels, q);
    q[k] += 1.0;
    Eigen::MatrixXd b = kernel_mass_matrix(kernels, q);
    worst = std::max(worst, (a - b).norm() / a.norm());
  }
  return worst;
}

std::set<std::string> ignorable_coordinates(const AnalysisReport& r) {
  std::set<std::string> out;
  for (const auto& s : r.survey)
    if (s.ignorable) out.insert(r.name(s.coordinate));
  return out;
}

void set_constant(Parameter& p, const GiNaC::ex& value) {
  p.value = value;
  p.expr = value;
  p.symbol.reset();
}

bool exact_method(const std::string& method) {
  return method == "canonical form" || method.rfind("exact torus evaluation", 0) == 0;
}

}  // namespace

TEST_CASE("UR5 on a free-floating spacecraft: ignorable joints are those of the mechanics' symmetries",
          "[analysis][ur5]") {
  RobotDescription robot = read_robot_description(robot_file("ur5_free_floating.yaml"));
  AnalysisReport report = analyze_failures(robot, {});
  REQUIRE(report.coordinates.size() == 6);
  REQUIRE(report.failures.size() == 6);
  CHECK(report.base_mode == "free-floating");
  CHECK(!report.actuated[2]);  // the overlay fails the elbow: it is passive in every analysis
  const runtime::KernelTable* kernels = generated::builtin_registry().find("ur5_free_floating");
  REQUIRE(kernels != nullptr);
  REQUIRE(kernels->dof == 6);
  const auto samples = random_configurations(12, 6, 5);

  // Joint 1's axis passes through the spacecraft CM (the overlay's base CM is the URDF base
  // inertial origin, on the z axis) and the spacecraft inertia diag(20, 20, 30) is symmetric
  // about it: turning the whole arm about axis 1 relative to the spacecraft is a symmetry of the
  // zero-momentum kinetic energy, so H* does not depend on q1 (eq. 14). Likewise the wrist-3
  // body has its CM on its own axis and ixx = iyy: spinning it changes no inertia. No other
  // joint has such a symmetry.
  CHECK(ignorable_coordinates(report) == std::set<std::string>{"shoulder_pan_joint", "wrist_3_joint"});
  for (const auto& s : report.survey) {
    INFO(report.name(s.coordinate) << ": " << s.method);
    CHECK(exact_method(s.method));
    const double change = relative_change_along(*kernels, s.coordinate, samples);
    if (s.ignorable) {
      CHECK(s.method.find("8 points") != std::string::npos);  // a zero needs every point
      CHECK(change < 1e-12);
    } else {
      CHECK(change > 1e-6);
    }
  }

  // Coupling: every verdict agrees with a direct exact evaluation of h_ij mod 2^61-1 at torus
  // points of another seed, and with the generated kernels' H* numerically. The smallest true
  // coupling is h*_56 ~ 1e-7: wrist 3's spin momentum izz6 qd6 (izz6 = 1.3e-4 kg m^2) turns the
  // 20-30 kg m^2 spacecraft, which moves wrist 2's axis; the rounding of an H* entry is ~1e-16.
  const AnalysisModel& m = report.model;
  for (const FailureAnalysis& f : report.failures) {
    for (const CouplingResult& c : f.couplings) {
      INFO("h_" << report.name(c.failed) << "," << report.name(c.working) << " [" << c.method << "]");
      CHECK(exact_method(c.method));
      auto direct = modular_torus_test({m.inertia(c.failed, c.working)}, m.coordinates, {}, 3, 0x2015);
      REQUIRE(direct);
      CHECK(direct->nonzero[0] == c.coupled);
      double largest = 0;
      for (const auto& q : samples) largest = std::max(largest, std::abs(kernel_mass_matrix(*kernels, q)(c.failed, c.working)));
      CAPTURE(largest);
      CHECK((largest > 1e-12) == c.coupled);
    }
    // The elbow is passive besides the failed joint: output controllability is the rank of the
    // failed row of H*^-1 on the working columns (generalised eq. 6); numerically nonzero.
    if (f.failed.front() != 2) {
      CHECK(f.passive == std::vector<int>{2});
      double largest = 0;
      for (const auto& q : samples) {
        Eigen::MatrixXd Hi = kernel_mass_matrix(*kernels, q).inverse();
        for (int j : f.working) largest = std::max(largest, std::abs(Hi(f.failed.front(), j)));
      }
      CHECK((f.controllability.rank_generic == 2) == (largest > 1e-6));
    }
    // Paper 1 eq. 16: coupled and ignorable -> stable recovery; coupled, not ignorable -> drift.
    if (f.controllability.rank_generic == f.controllability.rank_full)
      CHECK(f.verdict == (f.ignorable ? Verdict::recoverable_stable : Verdict::recoverable_drift));
  }
}

TEST_CASE("UR5 free-floating: breaking the spacecraft's symmetry about joint 1 makes q1 non-ignorable",
          "[analysis][ur5]") {
  const RobotDescription original = read_robot_description(robot_file("ur5_free_floating.yaml"));
  // (a) a spacecraft that is not axisymmetric about joint 1 (Iyy 20 -> 25 kg m^2);
  // (b) an axisymmetric spacecraft whose CM is 0.3 m off joint 1's axis.
  RobotDescription lopsided = original, offset = original;
  set_constant(lopsided.base.inertial.inertia[1], 25);
  set_constant(offset.mount.xyz[0], GiNaC::numeric(3, 10));
  for (const RobotDescription* robot : std::vector<const RobotDescription*>{&original, &lopsided, &offset}) {
    AnalysisModel model = build_analysis_model(*robot);
    ExactZeroTester tester(model.coordinates, {});
    IgnorabilityResult r = analyze_ignorability(model, tester, 0, false);
    INFO((robot == &original ? "original" : robot == &lopsided ? "lopsided" : "offset") << ": " << r.method);
    CHECK(r.ignorable == (robot == &original));
    // Independently, with the derivative of the model itself: dH*/dq1 at one exact torus point.
    std::vector<GiNaC::ex> derivatives;
    CoordinateDifferentiator d_dq1(model.coordinates[0]);
    for (unsigned a = 0; a < 6; ++a) derivatives.push_back(d_dq1(model.inertia(a, a)));
    auto direct = modular_torus_test(derivatives, model.coordinates, {}, 2, 0x2015);
    REQUIRE(direct);
    bool any = false;
    for (bool nz : direct->nonzero) any = any || nz;
    CHECK(any == (robot != &original));
  }
}

TEST_CASE("UR5 read from the URDF on a fixed base: wrist 2 and wrist 3 are decoupled, free-floating they are not",
          "[analysis][ur5]") {
  RobotDescription robot = read_robot_description(robot_file("ur5.urdf"));
  AnalysisReport report = analyze_failures(robot, {{"wrist_2_joint"}, {"shoulder_pan_joint"}});
  const FailureAnalysis& wrist2 = report.failures[0];
  // h_56 = z5 . I_6 z6 + m6 (z5 x r) . (z6 x r') with the wrist-3 CM on axis 6 (r' = 0) and I_6
  // symmetric about z6 (I_6 z6 = izz z6): h_56 = izz z5 . z6 = 0, since axes 5 and 6 are at
  // right angles. On a free-floating base the spacecraft's counter-rotation to the spin's
  // angular momentum izz z6 couples them again (first test case).
  for (const CouplingResult& c : wrist2.couplings) {
    INFO(report.name(c.working) << " [" << c.method << "]");
    CHECK(exact_method(c.method));
    CHECK(c.coupled == (report.name(c.working) != "wrist_3_joint"));
  }
  // Fixed base in space (the URDF has no gravity): joint 1's axis is the base's symmetry axis,
  // nothing depends on q1, and its failure is stable recoverable.
  const FailureAnalysis& pan = report.failures[1];
  CHECK(pan.ignorable);
  CHECK(pan.verdict == Verdict::recoverable_stable);
  const runtime::KernelTable* kernels = generated::builtin_registry().find("ur5");  // robots/ur5.yaml, the same arm
  REQUIRE(kernels != nullptr);
  const auto samples = random_configurations(12, 6, 7);
  CHECK(relative_change_along(*kernels, 0, samples) < 1e-12);
  double h56 = 0, h46 = 0;
  for (const auto& q : samples) {
    Eigen::MatrixXd H = kernel_mass_matrix(*kernels, q);
    h56 = std::max(h56, std::abs(H(4, 5)));
    h46 = std::max(h46, std::abs(H(3, 5)));
  }
  CHECK(h56 < 1e-14);
  CHECK(h46 > 1e-6);
}
