// robots/scenarios/ur5_failure.yaml on the committed generated/ur5 kernels: the real arm's failed
// shoulder pan joint q1 (tau_1 = 0) is driven to -20 deg through its coupling to the sacrificed
// elbow q3 by paper 1's recovery law (12). The checks are the paper's predictions, not recorded
// values: the exact closed loop on z, the conserved momentum of the ignorable q1 (eqs. 14-15),
// and the sacrificed joint coming to rest (eq. 16: recoverable_stable).
#include "tests/runtime/runtime_test_support.hpp"
#include "generated/registry.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace recoverdyn;
using runtime::Vector;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("UR5 shoulder pan failure: the recovery law (12) drives q1 to its set point through the elbow") {
  REQUIRE(generated::builtin_registry().find("ur5") != nullptr);
  test::ScenarioRun run = test::run_scenario("ur5_failure", test::generated_lookup());
  const auto& r = run.result;
  REQUIRE(r.completed);
  REQUIRE(r.rows.size() > 100);
  runtime::RobotModel model(*run.scenario.kernels);
  const std::size_t t = r.column("t");
  const double q1_start = r.rows.front()[r.column("q1")], q1_goal = -20 * kDeg;
  REQUIRE(std::abs(q1_start) < 1e-15);

  double worst_closed_loop = 0, worst_held = 0, worst_momentum = 0, momentum_scale = 0, largest_torque[6] = {0};
  for (const auto& row : r.rows) {
    // tau_1 is exactly zero: the joint has failed.
    REQUIRE(row[r.column("tau_q1")] == 0.0);
    // Eq. (12) makes zdd = Kp (z_des - z) - Kd zd exactly; kp = kd = 4 is a double pole at -2, so
    // from rest q1 - q1_goal = (q1_start - q1_goal) (1 + 2t) e^{-2t}.
    const double time = row[t];
    const double predicted = q1_goal + (q1_start - q1_goal) * (1 + 2 * time) * std::exp(-2 * time);
    worst_closed_loop = std::max(worst_closed_loop, std::abs(row[r.column("q1")] - predicted));
    // The other z coordinates start at their set points at rest: they never move.
    for (const char* held : {"q2", "q4", "q5", "q6"})
      worst_held = std::max(worst_held, std::abs(row[r.column(held)] - r.rows.front()[r.column(held)]));
    // q1 is ignorable (H and the potential do not depend on it: vertical axis of symmetry) and
    // unactuated, so its momentum p1 = sum_m h_1m qd_m is an integral of motion (eq. 15): 0.
    Vector q(6), qd(6);
    for (int k = 0; k < 6; ++k) {
      q[k] = row[r.column("q" + std::to_string(k + 1))];
      qd[k] = row[r.column("q" + std::to_string(k + 1) + "_dot")];
    }
    const auto H = model.mass_matrix(q);
    const double p1 = H.row(0).dot(qd);
    worst_momentum = std::max(worst_momentum, std::abs(p1));
    momentum_scale = std::max(momentum_scale, std::abs(H(0, 0) * qd[0]));
    for (int k = 0; k < 6; ++k)
      largest_torque[k] = std::max(largest_torque[k], std::abs(row[r.column("tau_q" + std::to_string(k + 1))]));
  }
  CHECK(worst_closed_loop < 1e-7);
  CHECK(worst_held < 1e-8);
  REQUIRE(momentum_scale > 0.01);  // q1 really moved
  CHECK(worst_momentum <= 1e-8 * momentum_scale);

  // The failed joint reaches its target: (1 + 20) e^{-20} of 20 deg is 1.5e-8 rad at t = 10 s.
  const auto& last = r.rows.back();
  CHECK(std::abs(last[t] - 10.0) < 1e-12);
  CHECK(std::abs(last[r.column("q1")] - q1_goal) < 1e-7);
  CHECK(std::abs(last[r.column("q1_dot")]) < 1e-6);
  // Eq. 16: with p1 = 0 and the other z at rest, h13 qd3 = -h11 qd1 -> 0, so the sacrificed elbow
  // stops too (h13 stays away from 0: the run was never singular) and settles at some angle.
  CHECK(std::abs(last[r.column("q3_dot")]) < 1e-6);
  double q3_late_motion = 0;
  for (const auto& row : r.rows)
    if (row[t] >= 8.0) q3_late_motion = std::max(q3_late_motion, std::abs(row[r.column("q3")] - last[r.column("q3")]));
  CHECK(q3_late_motion < 1e-5);
  CHECK(std::abs(last[r.column("q3")] - r.rows.front()[r.column("q3")]) > 10 * kDeg);  // the elbow gave the motion

  // Within the UR5's rated joint torques (150 N m shoulder and elbow, 28 N m wrists), with
  // gravity held by the law: the scenario is one the real arm could run.
  for (int k = 0; k < 3; ++k) CHECK(largest_torque[k] < 150);
  for (int k = 3; k < 6; ++k) CHECK(largest_torque[k] < 28);
  // Energy: T + V - T0 - V0 equals the work of the torques, at the integrator's tolerance.
  CHECK(test::max_abs_after(r, "energy_balance", 0) < 1e-8);
}
