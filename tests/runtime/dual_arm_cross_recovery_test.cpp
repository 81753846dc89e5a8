// robots/scenarios/dual_arm_cross_recovery.yaml on the committed generated/dual_arm_free_floating
// kernels: arm A's failed shoulder qa1 (tau = 0) is driven to 20 deg by paper 1's recovery law
// (12) through arm B's sacrificed shoulder qb1, the two arms coupled only through the
// free-floating spacecraft. The checks are the paper's predictions, not recorded values: the
// exact closed loop on z, zero system momentum, and the sacrificed joint's motion of eq. (13)
// once z has settled (qa1 is not ignorable: qb1 keeps moving, eq. 16).
#include "tests/runtime/runtime_test_support.hpp"
#include "generated/registry.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace recoverdyn;
using runtime::Vector;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const char* const kJoints[6] = {"qa1", "qa2", "qa3", "qb1", "qb2", "qb3"};
constexpr int kFailed = 0, kSacrificed = 3;  // qa1, qb1

void state_of(const runtime::SimulationResult& r, const std::vector<double>& row, Vector& q, Vector& qd) {
  q.resize(6);
  qd.resize(6);
  for (int k = 0; k < 6; ++k) {
    q[k] = row[r.column(kJoints[k])];
    qd[k] = row[r.column(std::string(kJoints[k]) + "_dot")];
  }
}

// Eq. (13) with z frozen: h_ij(q) qdd_j = -h_ijj(q) qd_j^2, where h_ijj qd_j^2 is row i of the
// bias C(q, qd) qd at qd = qd_j e_j (the Christoffel term of eq. 8 with every other rate zero).
double eq13_acceleration(const runtime::RobotModel& model, const Vector& q, double qd_j) {
  Vector qd = Vector::Zero(6);
  qd[kSacrificed] = qd_j;
  return -model.bias(q, qd)[kFailed] / model.mass_matrix(q)(kFailed, kSacrificed);
}

// Eq. (13) integrated alone (classical RK4) from (q, qd_j) over `duration`: the predicted motion.
std::pair<double, double> integrate_eq13(const runtime::RobotModel& model, Vector q, double qd_j, double duration) {
  const int steps = 2000;
  const double h = duration / steps;
  for (int s = 0; s < steps; ++s) {
    auto f = [&](double angle, double rate) {
      Vector at = q;
      at[kSacrificed] = angle;
      return eq13_acceleration(model, at, rate);
    };
    const double x = q[kSacrificed], v = qd_j;
    const double k1x = v, k1v = f(x, v);
    const double k2x = v + h / 2 * k1v, k2v = f(x + h / 2 * k1x, v + h / 2 * k1v);
    const double k3x = v + h / 2 * k2v, k3v = f(x + h / 2 * k2x, v + h / 2 * k2v);
    const double k4x = v + h * k3v, k4v = f(x + h * k3x, v + h * k3v);
    q[kSacrificed] = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    qd_j = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {q[kSacrificed], qd_j};
}
}  // namespace

TEST_CASE("dual arm: arm A's failed qa1 reaches its set point through arm B's qb1, tau_qa1 = 0, zero momentum") {
  REQUIRE(generated::builtin_registry().find("dual_arm_free_floating") != nullptr);
  test::ScenarioRun run = test::run_scenario("dual_arm_cross_recovery", test::generated_lookup());
  const auto& r = run.result;
  REQUIRE(r.completed);
  REQUIRE(r.rows.size() > 100);
  runtime::RobotModel model(*run.scenario.kernels);
  REQUIRE(model.has_momentum());
  const std::size_t t = r.column("t");
  const double goal = 20 * kDeg;
  double worst_closed_loop = 0, worst_held = 0, worst_momentum = 0, largest_scale = 0;
  for (const auto& row : r.rows) {
    REQUIRE(row[r.column("tau_qa1")] == 0.0);  // the failed joint: exactly zero torque
    // Eq. (12) makes zdd = Kp (z_des - z) - Kd zd exactly; kp = kd = 4 from rest is
    // qa1 - goal = -goal (1 + 2t) e^{-2t}.
    const double time = row[t];
    const double predicted = goal - goal * (1 + 2 * time) * std::exp(-2 * time);
    worst_closed_loop = std::max(worst_closed_loop, std::abs(row[r.column("qa1")] - predicted));
    for (const char* held : {"qa2", "qa3", "qb2", "qb3"})
      worst_held = std::max(worst_held, std::abs(row[r.column(held)] - r.rows.front()[r.column(held)]));
    // Started at rest: the system's linear and angular momentum (the base rows of the full H,
    // independent of the reduced model the simulation integrates) stay zero.
    Vector q, qd;
    state_of(r, row, q, qd);
    const auto p = model.momentum(q, qd);
    worst_momentum = std::max({worst_momentum, p.linear.norm(), p.angular.norm()});
    largest_scale = std::max(largest_scale, p.scale);
  }
  CHECK(worst_closed_loop < 1e-7);
  CHECK(worst_held < 1e-8);
  REQUIRE(largest_scale > 1.0);  // the arms really moved
  CHECK(worst_momentum <= 1e-9 * largest_scale);
  const auto& last = r.rows.back();
  CHECK(std::abs(last[t] - 10.0) < 1e-12);
  CHECK(std::abs(last[r.column("qa1")] - goal) < 1e-7);
  CHECK(std::abs(last[r.column("qa1_dot")]) < 1e-6);
  // The motion came from the other arm: qb1 turned by tens of degrees.
  CHECK(std::abs(last[r.column("qb1")] - r.rows.front()[r.column("qb1")]) > 20 * kDeg);
}

TEST_CASE("dual arm: with z settled, the sacrificed qb1 moves as eq. (13) predicts and does not come to rest") {
  test::ScenarioRun run = test::run_scenario("dual_arm_cross_recovery", test::generated_lookup());
  const auto& r = run.result;
  REQUIRE(r.completed);
  runtime::RobotModel model(*run.scenario.kernels);
  // (a) qa1 is not ignorable (eq. 16): as z settles, qb1 keeps a nonzero rate instead of coming
  // to rest (the z transient, of order e^{-2t}, still dominates its small eq. (13) acceleration).
  const double residual_rate = r.rows.back()[r.column("qb1_dot")];
  CHECK(std::abs(residual_rate) > 1e-4);  // drift, not rest: recoverable_drift

  // (b) Continued from the settled state with z exactly at its set point and at rest and a
  // visible sacrificed rate, the law holds z exactly and qb1 follows eq. (13) integrated alone.
  Vector q0, qd_last;
  state_of(r, r.rows.back(), q0, qd_last);
  const double rate0 = 0.2;  // rad/s
  auto continued = test::run_scenario("dual_arm_cross_recovery", test::generated_lookup(), [&](runtime::Scenario& s) {
    s.setup.q0 = q0;
    s.setup.q0[kFailed] = 20 * kDeg;
    s.setup.qd0 = Vector::Zero(6);
    s.setup.qd0[kSacrificed] = rate0;
    s.setup.duration = 3;
    for (int k = 0, z = 0; k < 6; ++k)
      if (k != kSacrificed) s.recovery.z_set_point[z++] = s.setup.q0[k];
  });
  REQUIRE(continued.result.completed);
  const auto& c = continued.result;
  const auto& end = c.rows.back();
  Vector start_q = continued.scenario.setup.q0;
  auto [angle, rate] = integrate_eq13(model, start_q, rate0, end[c.column("t")]);
  INFO("qb1: simulated " << end[c.column("qb1")] << " eq. (13) " << angle << "; rate simulated " << end[c.column("qb1_dot")]
                         << " eq. (13) " << rate);
  CHECK(std::abs(end[c.column("qb1")] - angle) < 1e-8);
  CHECK(std::abs(end[c.column("qb1_dot")] - rate) < 1e-8);
  CHECK(std::abs(rate - rate0) > 1e-3);  // eq. (13)'s h_ijj term changed the rate visibly
  for (const char* held : {"qa1", "qa2", "qa3", "qb2", "qb3"}) CHECK(std::abs(end[c.column(held)] - start_q[model.index_of(held)]) < 1e-10);
}
