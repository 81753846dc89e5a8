// Simulator mechanics: quaternion attitude of a spatial free-floating base against a closed
// form, exactness of the recovery law's closed loop, and sampling.
#include "tests/runtime/runtime_test_support.hpp"

#include "runtime/control/pd_controller.hpp"
#include "runtime/control/recovery_controller.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace recoverdyn;
using runtime::Vector;

TEST_CASE("spatial free-floating attitude: unit quaternion matches the closed-form rotation") {
  // A symmetric rotor about the skew axis a through the CM of an isotropic spacecraft: zero
  // angular momentum gives w0 = -k q1_dot a (body frame, constant direction), hence
  // R0(t) = R0(0) Rot(a, -k (q1(t) - q1(0))) exactly.
  const test::RotorParameters rotor;
  runtime::RobotModel model(test::spatial_rotor_table());
  runtime::PdController pd(model, {runtime::PdTerm{0, 0, 4.0, 4.0, 12.0, 1.0}});
  runtime::SimulationSetup setup;
  setup.q0 = Vector::Zero(1);
  setup.qd0 = Vector::Zero(1);
  setup.base_attitude0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()));
  setup.duration = 10;
  setup.output_period = 0.05;
  setup.integrator.abs_tol = setup.integrator.rel_tol = 1e-11;
  runtime::Simulator sim(model, pd, setup);
  runtime::SimulationResult r = sim.run();
  REQUIRE(r.completed);
  double worst_angle = 0, worst_norm = 0, worst_momentum = 0;
  for (const auto& row : r.rows) {
    const double q1 = row[r.column("q1")];
    Eigen::Quaterniond expected = setup.base_attitude0 * Eigen::Quaterniond(Eigen::AngleAxisd(-rotor.ratio() * q1, rotor.axis));
    Eigen::Quaterniond got(row[r.column("base_qw")], row[r.column("base_qx")], row[r.column("base_qy")], row[r.column("base_qz")]);
    worst_angle = std::max(worst_angle, expected.angularDistance(got));
    worst_norm = std::max(worst_norm, std::abs(row[r.column("quaternion_norm_error")]));
    Eigen::Vector3d L(row[r.column("angular_momentum_x")], row[r.column("angular_momentum_y")], row[r.column("angular_momentum_z")]);
    worst_momentum = std::max(worst_momentum, L.norm() / std::max(row[r.column("momentum_scale")], 1e-300));
  }
  // q1 turns 12 rad: the base turns 12 k = 1.2 rad; tolerance 1e-11 per unit step.
  CHECK(std::abs(r.rows.back()[r.column("q1")] - 12.0) < 1e-3);
  CHECK(worst_angle < 1e-8);
  CHECK(worst_norm < 1e-9);     // the raw integrated quaternion stays on the unit sphere
  CHECK(worst_momentum < 1e-9);
  // The marker on the rotor is reported in inertial axes: R0 R(a, q1) e, with |e| = 0.3 m.
  for (const auto& row : r.rows) {
    Eigen::Vector3d ee(row[r.column("ee_x")], row[r.column("ee_y")], row[r.column("ee_z")]);
    REQUIRE(std::abs(ee.norm() - 0.3) < 1e-12);
  }
}

TEST_CASE("recovery law (12): the closed loop is exactly zdd = Kp (z_des - z) - Kd zd with tau_i = 0") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const runtime::KernelTable* table : {&test::fixed_2link_table(), &test::free_floating_table()}) {
    runtime::RobotModel model(*table);
    for (int failed = 0; failed < 2; ++failed) {
      runtime::RecoveryGains g;
      g.failed_joint = failed;
      g.sacrificed_joint = 1 - failed;
      g.kp = Vector::Constant(1, 9.0);
      g.kd = Vector::Constant(1, 5.0);
      g.z_set_point = Vector::Constant(1, 0.4);
      runtime::RecoveryController law(model, g);
      for (int trial = 0; trial < 10; ++trial) {
        Vector q(2), qd(2), tau;
        q << u(rng), u(rng);
        qd << u(rng), u(rng);
        runtime::ControlResult status = law.compute(0, q, qd, tau);
        if (!status.ok) continue;
        REQUIRE(tau[failed] == 0.0);
        Vector qdd = *model.forward_dynamics(q, qd, tau);
        const int z = failed;  // z = all but the sacrificed joint = the failed one
        const double commanded = 9.0 * (0.4 - q[z]) - 5.0 * qd[z];
        CHECK(std::abs(qdd[z] - commanded) <= 1e-9 * (1 + std::abs(commanded)));
      }
    }
  }
}

TEST_CASE("samples land on the output period and the run ends exactly at the duration") {
  auto run = test::run_scenario("pd1991_fig2_recovery", test::hand_lookup(), [](runtime::Scenario& s) {
    s.setup.duration = 1.005;
    s.setup.output_period = 0.1;
  });
  const auto t = run.result.series("t");
  REQUIRE(t.size() == 12);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) CHECK(t[k] == Approx(0.1 * static_cast<double>(k)).margin(1e-12));
  CHECK(t.back() == 1.005);
}
