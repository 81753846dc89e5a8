// The exact closed-loop Jacobian (runtime/simulation/closed_loop_jacobian.cpp) against central
// differences of the right-hand side it differentiates, for every controller kind the scenarios
// use: the recovery law (12) on a fixed base and on a spatial free-floating base (quaternion
// rows), PD (23) on a planar free-floating base (theta0 row), the motor PID (34), with the
// reaction-wheel PID (41b), and the feedback linearization (45) with its path reference states;
// then the stiff integrators with the analytic and the differenced Jacobian: the same
// trajectories, and fewer right-hand sides with the analytic one on Examples 1 and 2.
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

using namespace recoverdyn;
using namespace recoverdyn::runtime;

namespace {

// df/dx and df/dt by central differences of closed_loop_derivative, step 1e-6 max(|x_k|, 1).
void differenced_jacobian(const Simulator& sim, const OdeState& x, double t, Matrix& J, Vector& ft) {
  const auto n = static_cast<Eigen::Index>(x.size());
  J.resize(n, n);
  OdeState probe = x, plus, minus;
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double h = 1e-6 * std::max(std::abs(x[kk]), 1.0);
    probe[kk] = x[kk] + h;
    sim.closed_loop_derivative(probe, plus, t);
    probe[kk] = x[kk] - h;
    sim.closed_loop_derivative(probe, minus, t);
    probe[kk] = x[kk];
    for (Eigen::Index r = 0; r < n; ++r)
      J(r, k) = (plus[static_cast<std::size_t>(r)] - minus[static_cast<std::size_t>(r)]) / (2 * h);
  }
  const double ht = 1e-6 * std::max(std::abs(t), 1.0);
  sim.closed_loop_derivative(x, plus, t + ht);
  sim.closed_loop_derivative(x, minus, t - ht);
  ft.resize(n);
  for (Eigen::Index r = 0; r < n; ++r)
    ft[r] = (plus[static_cast<std::size_t>(r)] - minus[static_cast<std::size_t>(r)]) / (2 * ht);
}

}  // namespace

TEST_CASE("closed-loop Jacobian equals central differences of the right-hand side", "[runtime][jacobian]") {
  for (const char* name : {"pd1991_fig2_recovery", "pd1991_fig4_drift", "iiwa7_failure", "np2015_ex1_pid",
                           "np2015_ex1_rw", "np2015_ex2_circle"}) {
    INFO(name);
    const Scenario s = load_scenario(test::scenario_path(name), test::generated_lookup());
    RobotModel model(*s.kernels);
    apply_parameters(s, model);
    const auto controller = make_controller(s, model);
    const Simulator sim(model, *controller, s.setup);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 3; ++trial) {
      OdeState x = sim.initial_state();
      const std::size_t n = static_cast<std::size_t>(model.dof());
      // Near the scenario's start (inside the laws' regular sets): coordinates +-0.05, rates
      // +-0.05, the other states (attitude, work, controller states) +-1e-3.
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += (i < 2 * n ? 0.05 : 1e-3) * u(rng);
      const double t = 0.3 * s.setup.duration * (0.5 + 0.5 * u(rng));
      CAPTURE(trial, t);
      Matrix exact, differenced;
      OdeState exact_t;
      Vector differenced_t;
      sim.closed_loop_jacobian(x, t, exact, exact_t);
      differenced_jacobian(sim, x, t, differenced, differenced_t);
      REQUIRE(exact.rows() == static_cast<Eigen::Index>(x.size()));
      for (Eigen::Index r = 0; r < exact.rows(); ++r) {
        // Per row: the differences' error is ~1e-8 of the row's largest entry (stiff rows reach
        // 1e5, the law's own differences add ~1e-9 relative).
        const double scale = std::max(1.0, differenced.row(r).cwiseAbs().maxCoeff());
        const double worst = (exact.row(r) - differenced.row(r)).cwiseAbs().maxCoeff();
        CAPTURE(r, scale, worst);
        CHECK(worst <= 2e-6 * scale);
        CHECK(std::abs(exact_t[static_cast<std::size_t>(r)] - differenced_t[r]) <= 2e-6 * std::max(1.0, scale));
      }
    }
  }
}

TEST_CASE("stiff integrators: exact and differenced Jacobians give the same run", "[runtime][jacobian][stiff]") {
  for (const char* name : {"np2015_ex2_circle", "np2015_ex1_pid"}) {
    for (StiffMethod method : {StiffMethod::cvode_bdf, StiffMethod::rosenbrock4}) {
      INFO(name << " " << to_string(method));
      auto run = [&](StiffJacobian jacobian) {
        return test::run_scenario(name, test::generated_lookup(), [&](Scenario& s) {
                 s.setup.duration = 3;
                 s.setup.stiff.method = method;
                 s.setup.stiff.jacobian = jacobian;
               }).result;
      };
      const SimulationResult exact = run(StiffJacobian::analytic), differenced = run(StiffJacobian::finite_difference);
      REQUIRE(exact.completed);
      REQUIRE(differenced.completed);
      CHECK(exact.analytic_jacobian);
      CHECK_FALSE(differenced.analytic_jacobian);
      REQUIRE(exact.rows.size() == differenced.rows.size());
      double worst = 0;
      for (const char* column : {"q1", "q2", "theta_m1", "theta_m2", "q1_dot", "q2_dot", "theta0"}) {
        const auto a = exact.series(column), b = differenced.series(column);
        for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
      }
      CAPTURE(exact.rhs_evaluations, differenced.rhs_evaluations, worst);
      CHECK(worst < 1e-6);
      // The exact Jacobian costs no right-hand sides: CVODE saves its difference quotients
      // (n per Jacobian), rosenbrock4 its 2 n + 2 per step attempt.
      CHECK(exact.rhs_evaluations < differenced.rhs_evaluations);
      if (method == StiffMethod::rosenbrock4) CHECK(2 * exact.rhs_evaluations < differenced.rhs_evaluations);
    }
  }
}

TEST_CASE("stiff integrators: the default Jacobian is the analytic one where it is exact", "[runtime][jacobian][stiff]") {
  // Motor PID (34): exact partials, so analytic by default; law (45) is differenced inside the
  // closed-loop Jacobian, so by default the solvers keep their own differences.
  for (const auto& [name, analytic] : {std::pair{"np2015_ex1_pid", true}, std::pair{"np2015_ex2_circle", false}}) {
    INFO(name);
    const SimulationResult r =
        test::run_scenario(name, test::generated_lookup(), [](Scenario& s) { s.setup.duration = 0.5; }).result;
    REQUIRE(r.completed);
    CHECK(r.analytic_jacobian == analytic);
  }
}

TEST_CASE("scenario: integrator.jacobian is read and checked at its line", "[runtime][jacobian][scenario]") {
  auto text_of = [](const std::string& name) {
    std::ifstream in(test::scenario_path(name));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  auto with_jacobian = [](std::string text, const std::string& method, const std::string& value) {
    const std::string key = "method: " + method;
    text.replace(text.find(key), key.size(), key + "\n  jacobian: " + value);
    return text;
  };
  const std::string ex1 = test::scenario_path("np2015_ex1_pid"), fig2 = test::scenario_path("pd1991_fig2_recovery");
  CHECK(parse_scenario(with_jacobian(text_of("np2015_ex1_pid"), "cvode_bdf", "finite_difference"), ex1,
                       test::generated_lookup()).setup.stiff.jacobian == StiffJacobian::finite_difference);
  CHECK(load_scenario(ex1, test::generated_lookup()).setup.stiff.jacobian == StiffJacobian::automatic);
  const std::pair<std::string, std::string> bad[] = {
      {with_jacobian(text_of("np2015_ex1_pid"), "cvode_bdf", "exact"),
       ":25: integrator.jacobian: unknown Jacobian 'exact' (expected analytic or finite_difference)"},
      {with_jacobian(text_of("pd1991_fig2_recovery"), "dopri5", "analytic"),
       ":24: integrator.jacobian: a Jacobian belongs to the stiff methods"},
  };
  for (const auto& [text, message] : bad) {
    INFO(message);
    try {
      parse_scenario(text, text.find("np2015") != std::string::npos ? ex1 : fig2, test::generated_lookup());
      FAIL("accepted");
    } catch (const ScenarioError& e) {
      CHECK_THAT(e.what(), Catch::Contains(message));
    }
  }
}
