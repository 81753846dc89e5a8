// The failure-recovery law (paper 1 eq. 12) has one singular test (runtime/control/
// recovery_singularity.hpp): RecoveryController gives the same torques and stops at the same
// configuration whether it calls the robot's generated failure_recovery_torque_* kernel or
// evaluates the law from H and b itself (a table without the kernel).
#include "runtime/control/recovery_controller.hpp"
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace recoverdyn;

namespace {

// The Fig. 2 robot's table with its recovery kernels removed: the controller's own law.
runtime::KernelTable without_recovery_kernels(const runtime::KernelTable& table) {
  runtime::KernelTable copy = table;
  copy.recovery_count = 0;
  copy.recovery = nullptr;
  return copy;
}

runtime::RecoveryGains fig2_gains() {
  runtime::RecoveryGains g;
  g.failed_joint = 0;
  g.sacrificed_joint = 1;
  g.kp = runtime::Vector::Constant(1, 4.0);
  g.kd = runtime::Vector::Constant(1, 4.0);
  g.z_set_point = runtime::Vector::Constant(1, 20.0 * M_PI / 180.0);
  return g;
}

}  // namespace

TEST_CASE("eq. (12) from the generated kernel equals the runtime's law, singular set included", "[runtime][recovery]") {
  const runtime::KernelTable* table = generated::builtin_registry().find("pd1991_fixed_2link");
  REQUIRE(table != nullptr);
  const runtime::KernelTable plain = without_recovery_kernels(*table);
  runtime::RobotModel with_kernel(*table), without_kernel(plain);
  runtime::RecoveryController generated_law(with_kernel, fig2_gains()), runtime_law(without_kernel, fig2_gains());
  REQUIRE(generated_law.uses_generated_kernel());
  REQUIRE_FALSE(runtime_law.uses_generated_kernel());
  // Table I: h12 = 1 + 1.5 cos q2 vanishes at q2 = acos(-2/3) = 131.81 deg. Sweep q2 across it
  // finely enough that some points fall inside the threshold band |h12| < 1e-3 sqrt(h11 h22).
  const double q2_zero = std::acos(-2.0 / 3.0);
  int singular = 0, regular = 0;
  for (int k = -400; k <= 400; ++k) {
    const double q2 = q2_zero + k * 1e-5;
    runtime::Vector q(2), qd(2), tau_a, tau_b;
    q << 0.3, q2;
    qd << 0.2, -0.4;
    const auto a = generated_law.compute(0, q, qd, tau_a), b = runtime_law.compute(0, q, qd, tau_b);
    INFO("q2 = " << q2);
    REQUIRE(a.ok == b.ok);
    if (!a.ok) {
      ++singular;
      CHECK(a.message == b.message);
      continue;
    }
    ++regular;
    for (int r = 0; r < 2; ++r) CHECK(tau_a[r] == Approx(tau_b[r]).epsilon(1e-9).margin(1e-12));
    CHECK(tau_a[0] == 0.0);  // the failed joint gets no torque
  }
  CHECK(singular > 0);
  CHECK(regular > 0);
}

TEST_CASE("a run that reaches the recovery law's singular set stops at the same time either way", "[runtime][recovery]") {
  const runtime::KernelTable* table = generated::builtin_registry().find("pd1991_fixed_2link");
  REQUIRE(table != nullptr);
  const runtime::KernelTable plain = without_recovery_kernels(*table);
  auto run = [](const runtime::KernelTable& t) {
    runtime::Scenario s = runtime::load_scenario(test::scenario_path("pd1991_fig2_recovery"),
                                                 [&](const std::string&) { return &t; });
    // Driving q1 far (to 120 deg) swings q2 through h12 = 0 (q2 = 131.81 deg).
    s.recovery.z_set_point[0] = 120.0 * M_PI / 180.0;
    runtime::RobotModel model(t);
    auto controller = runtime::make_controller(s, model);
    runtime::Simulator simulator(model, *controller, s.setup);
    return simulator.run();
  };
  const runtime::SimulationResult a = run(*table), b = run(plain);
  REQUIRE_FALSE(a.completed);
  REQUIRE_FALSE(b.completed);
  CHECK(a.stop_reason == b.stop_reason);
  REQUIRE(a.rows.size() == b.rows.size());
  CHECK(a.rows.back()[0] == Approx(b.rows.back()[0]).epsilon(1e-9));
}
