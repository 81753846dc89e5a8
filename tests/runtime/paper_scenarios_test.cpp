// The shipped scenarios of paper 1 (Figs. 2, 4, 6) against the physics the paper predicts.
// Each check runs on the hand-written closed-form models, and again on the generated kernels
// once those are linked into the binary.
#include "tests/runtime/runtime_test_support.hpp"
#include "generated/registry.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace recoverdyn;
using runtime::Vector;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<std::pair<std::string, runtime::KernelLookup>> kernel_sources(const std::string& robot) {
  std::vector<std::pair<std::string, runtime::KernelLookup>> out{{"hand-written", test::hand_lookup()}};
  if (generated::builtin_registry().find(robot)) out.emplace_back("generated", test::generated_lookup());
  return out;
}

void check_common_invariants(const test::ScenarioRun& run) {
  const auto& r = run.result;
  REQUIRE(r.completed);
  REQUIRE(!r.rows.empty());
  // The failed joint's torque is exactly zero in every row (not merely small).
  for (const std::string& joint : run.scenario.failed_joints) {
    const std::size_t c = r.column("tau_" + joint);
    for (const auto& row : r.rows) REQUIRE(row[c] == 0.0);
  }
  // Power balance: dT/dt - tau.qd vanishes up to the central-difference error of dT/dt
  // (~1e-10 relative, see simulator.cpp); the integrated energy balance T - T0 - W stays at the
  // integrator's tolerance (1e-10 per unit step) times the energy scale.
  double max_power = 0, max_energy = 0;
  const std::size_t T = r.column("kinetic_energy");
  for (const auto& row : r.rows) max_energy = std::max(max_energy, row[T]);
  const auto& names = r.columns;
  for (const auto& row : r.rows) {
    double power = 0;
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c].rfind("tau_", 0) == 0) power += std::abs(row[c] * row[r.column(names[c].substr(4) + "_dot")]);
    max_power = std::max(max_power, power);
  }
  CHECK(test::max_abs_after(r, "power_balance", 0) <= 1e-7 * max_power + 1e-12);
  CHECK(test::max_abs_after(r, "energy_balance", 0) <= 1e-6 * max_energy + 1e-12);
}

}  // namespace

TEST_CASE("Fig. 6: with l2 = 0 the PD law (23) drives q2 to 0 and the arm comes to rest") {
  for (const auto& [source, lookup] : kernel_sources("pd1991_free_floating_l2zero")) {
    INFO("kernels: " << source);
    test::ScenarioRun run = test::run_scenario("pd1991_fig6_stable", lookup);
    check_common_invariants(run);
    const auto& r = run.result;
    const auto& last = r.rows.back();
    // The closed loop is linear in q2 once the coupling is constant (q2 ignorable): the slowest
    // mode decays like exp(-t / 1.2 s), so after 20 s every error is below 1e-6 of its start.
    CHECK(std::abs(last[r.column("q2")]) < 1e-6 * 134.4 * kDeg);
    CHECK(std::abs(last[r.column("q1_dot")]) < 1e-6);
    CHECK(std::abs(last[r.column("q2_dot")]) < 1e-6);
    CHECK(std::abs(last[r.column("theta0_dot")]) < 1e-6);
    // Link 2's CM is on joint 2's axis: no torque about it, so its inertial orientation
    // theta0 + q1 + q2 never changes (paper 1, discussion of Fig. 7). This checks the attitude
    // integration against the joint motion.
    const double phi2_0 = r.rows.front()[r.column("theta0")] + r.rows.front()[r.column("q1")] + r.rows.front()[r.column("q2")];
    double drift = 0;
    for (const auto& row : r.rows)
      drift = std::max(drift, std::abs(row[r.column("theta0")] + row[r.column("q1")] + row[r.column("q2")] - phi2_0));
    CHECK(drift < 1e-7);
  }
}

TEST_CASE("Fig. 4: with l2 = 0.5 q2 approaches its set point but q1 keeps drifting") {
  for (const auto& [source, lookup] : kernel_sources("pd1991_free_floating")) {
    INFO("kernels: " << source);
    test::ScenarioRun run = test::run_scenario("pd1991_fig4_drift", lookup);
    check_common_invariants(run);
    const auto& r = run.result;
    // q2 comes from 134 deg to within 0.1 rad (6 deg) of 0 and stays there over the second half
    // of the run, while q1 (not ignorable: H depends on q2, eq. 16 has a nonzero integrand)
    // keeps turning: at the end its rate is far from zero (more than 1 rad/s).
    CHECK(test::max_abs_after(r, "q2", 10.0) < 0.1);
    CHECK(std::abs(r.rows.back()[r.column("q1_dot")]) > 1.0);
    double min_rate = 1e300;
    for (const auto& row : r.rows)
      if (row[r.column("t")] >= 10.0) min_rate = std::min(min_rate, std::abs(row[r.column("q1_dot")]));
    CHECK(min_rate > 1.0);
  }
}

TEST_CASE("Fig. 2: the recovery law (20) drives the failed joint 1 and h11 q1d + h12 q2d stays 0 (eq. 22)") {
  for (const auto& [source, lookup] : kernel_sources("pd1991_fixed_2link")) {
    INFO("kernels: " << source);
    test::ScenarioRun run = test::run_scenario("pd1991_fig2_recovery", lookup);
    check_common_invariants(run);
    const auto& r = run.result;
    runtime::RobotModel model(*run.scenario.kernels);
    double worst = 0, scale = 0;
    for (const auto& row : r.rows) {
      Vector q(2), qd(2);
      q << row[r.column("q1")], row[r.column("q2")];
      qd << row[r.column("q1_dot")], row[r.column("q2_dot")];
      const auto H = model.mass_matrix(q);
      // q1 is ignorable (eqs. A1 depend on q2 only) and tau_1 = 0: its momentum is conserved.
      worst = std::max(worst, std::abs(H(0, 0) * qd[0] + H(0, 1) * qd[1]));
      scale = std::max(scale, std::abs(H(0, 0) * qd[0]));
    }
    CHECK(worst <= 1e-8 * scale);
    // Critically damped z dynamics (kp = kd = 4: double pole at -2): |e| ~ (1 + 2t) e^{-2t} of
    // 20 deg is ~1.5e-7 rad at t = 10 s; q2_dot = -h11/h12 q1_dot follows it to 0.
    const auto& last = r.rows.back();
    CHECK(std::abs(last[r.column("q1")] - 20 * kDeg) < 1e-5);
    CHECK(std::abs(last[r.column("q1_dot")]) < 1e-5);
    CHECK(std::abs(last[r.column("q2_dot")]) < 1e-5);
  }
}

TEST_CASE("free-floating angular momentum stays 0 relative to the largest body momentum") {
  // Independent of the runtime's monitor: the angular momentum about the system CM summed body
  // by body from the hand-written body kinematics, at every logged state.
  for (bool l2_zero : {false, true}) {
    test::ScenarioRun run = test::run_scenario(l2_zero ? "pd1991_fig6_stable" : "pd1991_fig4_drift", test::hand_lookup());
    const auto& r = run.result;
    REQUIRE(r.completed);
    const test::PlanarParameters p = test::free_floating_parameters(l2_zero);
    runtime::RobotModel model(*run.scenario.kernels);
    double worst_relative = 0;
    for (const auto& row : r.rows) {
      Vector q(2), qd(2);
      q << row[r.column("q1")], row[r.column("q2")];
      qd << row[r.column("q1_dot")], row[r.column("q2_dot")];
      const double w = row[r.column("theta0_dot")];
      const runtime::BaseVelocity base = model.base_velocity(q, qd);
      const Eigen::Vector3d offset = model.base_cm_from_system_cm(q);
      double total = 0, largest = 0;
      for (int k = 0; k <= 2; ++k) {
        test::PlanarBody b = test::planar_body(p, k, q[0], q[1]);
        const Eigen::Vector2d rk = b.com + offset.head<2>();  // from the system CM, base axes
        const Eigen::Vector2d vk = base.linear.head<2>() + w * Eigen::Vector2d(-b.com.y(), b.com.x()) + b.jacobian * qd;
        const double Lk = b.mass * (rk.x() * vk.y() - rk.y() * vk.x()) + b.inertia * (w + b.angular * qd);
        total += Lk;
        largest = std::max(largest, std::abs(Lk));
      }
      if (largest > 1e-6) worst_relative = std::max(worst_relative, std::abs(total) / largest);
      // The runtime's own monitor (full floating-base model) agrees.
      CHECK(std::abs(row[r.column("angular_momentum")]) <= 1e-9 * std::max(row[r.column("momentum_scale")], 1e-300) + 1e-14);
    }
    CHECK(worst_relative <= 1e-9);
  }
}

TEST_CASE("adaptive Dormand-Prince and fixed-step RK4 agree within their tolerances") {
  // Fig. 6 over its fast first 3 s (torques up to 117 N m). RK4 is 4th order: halving the step
  // divides its error by ~16, and its error at h = 1e-3 s is far below the comparison bound.
  auto with = [](runtime::IntegratorMethod method, double step) {
    return [=](runtime::Scenario& s) {
      s.setup.duration = 3;
      s.setup.integrator.method = method;
      s.setup.integrator.fixed_step = step;
      s.setup.integrator.abs_tol = s.setup.integrator.rel_tol = 1e-12;
    };
  };
  auto adaptive = test::run_scenario("pd1991_fig6_stable", test::hand_lookup(), with(runtime::IntegratorMethod::dormand_prince_5_4, 0));
  auto rk4 = test::run_scenario("pd1991_fig6_stable", test::hand_lookup(), with(runtime::IntegratorMethod::rk4_fixed, 2e-3));
  auto rk4_half = test::run_scenario("pd1991_fig6_stable", test::hand_lookup(), with(runtime::IntegratorMethod::rk4_fixed, 1e-3));
  REQUIRE(adaptive.result.rows.size() == rk4.result.rows.size());
  REQUIRE(adaptive.result.rows.size() == rk4_half.result.rows.size());
  double err = 0, err_half = 0;
  for (const char* c : {"q1", "q2", "theta0", "q1_dot", "q2_dot"}) {
    const std::size_t k = adaptive.result.column(c);
    for (std::size_t i = 0; i < adaptive.result.rows.size(); ++i) {
      err = std::max(err, std::abs(rk4.result.rows[i][k] - adaptive.result.rows[i][k]));
      err_half = std::max(err_half, std::abs(rk4_half.result.rows[i][k] - adaptive.result.rows[i][k]));
    }
  }
  CHECK(err_half < 1e-6);
  CHECK(err / err_half > 8.0);   // 4th order: ratio 16 (8 allows for the last-step truncation)
  CHECK(err / err_half < 32.0);
}

TEST_CASE("eq. (23) with the printed sign is positive feedback for this arm in our angle convention") {
  // (H^-1)_21 < 0 at the paper's initial state: tau_1 > 0 accelerates q2 negatively, so
  // tau_1 = Kp (0 - q2) - Kd q2_dot (q2 > 0) pushes q2 further up. The shipped scenarios use
  // sign: -1 (docs/scenario_format.md).
  runtime::RobotModel model(test::free_floating_l2zero_table());
  Vector q(2);
  q << -134.2 * kDeg, 134.4 * kDeg;
  // Not `auto`: the Eigen Inverse expression would reference the destroyed temporary H (ASan).
  const runtime::Matrix Hinv = model.mass_matrix(q).inverse();
  CHECK(Hinv(1, 0) < 0);
  auto printed = test::run_scenario("pd1991_fig6_stable", test::hand_lookup(), [](runtime::Scenario& s) {
    s.setup.duration = 0.2;
    s.pd_terms[0].sign = 1;
  });
  const auto& r = printed.result;
  CHECK(r.rows.back()[r.column("q2")] > r.rows.front()[r.column("q2")]);
}

TEST_CASE("a singular recovery law stops the run with a message and keeps the data so far") {
  // Driving q1 by 90 deg forces q2 through h12 = 1 + 1.5 cos q2 = 0 (eq. 22: dq2/dq1 = -h11/h12).
  auto run = test::run_scenario("pd1991_fig2_recovery", test::hand_lookup(), [](runtime::Scenario& s) {
    s.recovery.z_set_point[0] = 90 * kDeg;
    s.recovery.singular_threshold = 1e-2;
  });
  const auto& r = run.result;
  CHECK_FALSE(r.completed);
  CHECK_THAT(r.stop_reason, Catch::Contains("singular"));
  REQUIRE(r.rows.size() > 2);
  CHECK(r.rows.back()[r.column("t")] < run.scenario.setup.duration);
  // Every kept row is a valid state.
  for (const auto& row : r.rows)
    for (double v : row) REQUIRE(std::isfinite(v));
}
