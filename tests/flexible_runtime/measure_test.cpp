// Hidden measurement runs ([.measure]): steps and wall time of the stiff methods against dopri5
// (MEASURE_ONLY=scenario, MEASURE_T=seconds, MEASURE_METHOD=dopri5|rosenbrock4|cvode_bdf), and the
// diagnosis of the slow rosenbrock4 runs ([.diagnose], [.diagnose_reference]).
#include "tests/flexible_runtime/support.hpp"
#include "generated/registry.hpp"

#include <catch2/catch.hpp>

#include <boost/numeric/odeint.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>

using namespace recoverdyn;
using namespace recoverdyn::runtime;

TEST_CASE("measure: scenario runs", "[.measure]") {
  std::vector<std::string> names{"np2015_ex1_pid", "np2015_ex1_rw", "np2015_ex2_circle"};
  if (std::getenv("MEASURE_ONLY")) names = {std::getenv("MEASURE_ONLY")};
  for (const std::string& name : names) {
    Scenario s = testing::load_flexible_scenario(name);
    s.setup.duration = std::getenv("MEASURE_T") ? std::atof(std::getenv("MEASURE_T")) : s.setup.duration;
    // MEASURE_METHOD: dopri5 | rosenbrock4 | cvode_bdf at the scenario's tolerances.
    const std::string method = std::getenv("MEASURE_METHOD") ? std::getenv("MEASURE_METHOD") : "";
    if (method == "dopri5") {
      s.setup.integrator.method = IntegratorMethod::dormand_prince_5_4;
      s.setup.integrator.abs_tol = s.setup.stiff.abs_tol;
      s.setup.integrator.rel_tol = s.setup.stiff.rel_tol;
      s.setup.integrator.max_evaluations_per_sample = 1'000'000'000;
      s.setup.stiff.enabled = false;
    } else if (method == "rosenbrock4" || method == "cvode_bdf") {
      s.setup.stiff.enabled = true;
      s.setup.stiff.method = method == "rosenbrock4" ? StiffMethod::rosenbrock4 : StiffMethod::cvode_bdf;
    }
    RobotModel model(*s.kernels);
    auto controller = make_controller(s, model);
    Simulator sim(model, *controller, s.setup);
    SimulationResult r = sim.run();
    std::cout << name << " (" << s.kernels->name << (s.kernels == generated::builtin_registry().find(s.robot_name) ? ", generated" : ", symbolic")
              << "): completed " << r.completed << " " << r.stop_reason << " rows " << r.rows.size() << " rhs "
              << r.rhs_evaluations << " jac " << r.jacobian_evaluations << " steps " << r.steps << " rejected "
              << r.rejected_steps << " wall " << r.wall_seconds << " s ("
              << (s.setup.stiff.enabled ? to_string(s.setup.stiff.method) : to_string(s.setup.integrator.method)) << ", T = "
              << s.setup.duration << " s)\n";
    auto col = [&](const std::string& c) { return r.series(c); };
    if (r.has_column("ee_x_des")) {
      auto ex = col("ee_x"), ey = col("ee_y"), dx = col("ee_x_des"), dy = col("ee_y_des");
      double worst = 0;
      for (std::size_t i = 0; i < ex.size(); ++i) worst = std::max(worst, std::hypot(ex[i] - dx[i], ey[i] - dy[i]));
      std::cout << "  max ee error " << worst << " m\n";
    }
    auto th = col("theta0_dot");
    int extrema = 0;
    for (std::size_t i = 1; i + 1 < th.size(); ++i)
      if ((th[i] - th[i - 1]) * (th[i + 1] - th[i]) < 0) ++extrema;
    std::cout << "  theta0_dot extrema " << extrema << " final q1 " << col("q1").back() << " q2 " << col("q2").back()
              << " theta0 " << (r.has_column("theta0") ? col("theta0").back() : 0.0) << "\n";
    if (r.has_column("angular_momentum")) {
      auto L = col("angular_momentum"), sc = col("momentum_scale");
      double worst = 0;
      for (std::size_t i = 0; i < L.size(); ++i) worst = std::max(worst, std::abs(L[i]) / (sc[i] + 1e-300));
      std::cout << "  max |L|/scale " << worst << "\n";
    }
    auto eb = col("energy_balance");
    double worst = 0;
    for (double v : eb) worst = std::max(worst, std::abs(v));
    std::cout << "  max |energy balance| " << worst << "\n";
  }
}

TEST_CASE("measure: circle reference scan", "[.scan]") {
  Scenario s = testing::load_flexible_scenario("np2015_ex2_circle");
  RobotModel model(*s.kernels);
  for (double start : {-90.0, 0.0, 90.0, 180.0})
    for (double elbow : {30.0, -30.0, 90.0, -90.0})
      for (double dir : {1.0, -1.0}) {
        CirclePath path = s.reference.circle;
        path.start_angle = start * M_PI / 180;
        path.revolutions = dir;
        FreeFloatingPathReference ref(model, path, 0.0, 0.0, 1e-9);
        Vector guess = s.setup.q0;
        guess[1] = guess[3] = elbow * M_PI / 180;
        Vector q0;
        try {
          q0 = ref.start_configuration(guess);
        } catch (const std::exception& e) {
          continue;
        }
        Vector z = ref.initial_state(q0);
        double worst = 1;
        bool ok = true;
        LinkReferenceSample out;
        const double dt = 0.05;
        for (double t = 0; t < 100 && ok; t += dt) {
          Vector k1, k2, k3, k4;
          ref.state_derivative(t, z, k1);
          ref.state_derivative(t + dt / 2, z + dt / 2 * k1, k2);
          ref.state_derivative(t + dt / 2, z + dt / 2 * k2, k3);
          ref.state_derivative(t + dt, z + dt * k3, k4);
          z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
          if (!ref.sample(t, z, out).ok) ok = false;
          // distance from the dynamic singularity
          const Matrix J = model.generalized_jacobian(ref.rigid_configuration(z.head(2)));
          Eigen::Matrix2d Jr;
          Jr << J(0, 0) + J(0, 2), J(0, 1) + J(0, 3), J(1, 0) + J(1, 2), J(1, 1) + J(1, 3);
          worst = std::min(worst, std::abs(Jr.determinant()) / (Jr.row(0).norm() * Jr.row(1).norm()));
        }
        std::cout << "start " << start << " elbow " << elbow << " dir " << dir << " q0 " << q0.head(2).transpose() * 180 / M_PI
                  << " ok " << ok << " min measure " << worst << "\n";
      }
}

namespace {

// Central-difference Jacobian of the closed-loop right-hand side with per-component steps
// h_k = step * max(|x_k|, floor).
Eigen::MatrixXd closed_loop_jacobian(const Simulator& sim, const OdeState& x, double t, double step, double floor) {
  const std::size_t n = x.size();
  Eigen::MatrixXd J(n, n);
  OdeState probe = x, plus(n), minus(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = step * std::max(std::abs(x[k]), floor);
    probe[k] = x[k] + h;
    sim.closed_loop_derivative(probe, plus, t);
    probe[k] = x[k] - h;
    sim.closed_loop_derivative(probe, minus, t);
    probe[k] = x[k];
    for (std::size_t r = 0; r < n; ++r) J(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = (plus[r] - minus[r]) / (2 * h);
  }
  return J;
}

}  // namespace

// Diagnosis of the slow rosenbrock4 runs (paper 2 numerics): step sizes along the run, the
// component that dominates the error estimate, and the spectrum of the closed-loop Jacobian.
TEST_CASE("measure: stiff diagnosis", "[.diagnose]") {
  const std::string name = std::getenv("MEASURE_ONLY") ? std::getenv("MEASURE_ONLY") : "np2015_ex2_circle";
  Scenario s = testing::load_flexible_scenario(name);
  RobotModel model(*s.kernels);
  auto controller = make_controller(s, model);
  Simulator sim(model, *controller, s.setup);
  std::vector<std::string> state_names;
  for (const auto& c : model.coordinate_names()) state_names.push_back(c);
  for (const auto& c : model.coordinate_names()) state_names.push_back(c + "_dot");
  OdeState x = sim.initial_state();
  while (state_names.size() < x.size()) state_names.push_back("x" + std::to_string(state_names.size()));
  namespace odeint = boost::numeric::odeint;
  using UV = boost::numeric::ublas::vector<double>;
  using UM = boost::numeric::ublas::matrix<double>;
  const std::size_t n = x.size();
  OdeState in(n), out(n);
  auto f = [&](const UV& state, UV& dxdt, double t) {
    std::copy(state.begin(), state.end(), in.begin());
    sim.closed_loop_derivative(in, out, t);
    std::copy(out.begin(), out.end(), dxdt.begin());
  };
  const bool exact_step = std::getenv("DIAG_STEP") != nullptr;
  const double jstep = exact_step ? std::atof(std::getenv("DIAG_STEP")) : 6e-6;
  auto jac = [&](const UV& state, UM& J, const double& t, UV& dfdt) {
    OdeState xs(state.begin(), state.end());
    Eigen::MatrixXd E = closed_loop_jacobian(sim, xs, t, jstep, 1e-2);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c) J(r, c) = E(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
    UV p(n), m(n);
    const double ht = std::getenv("DIAG_HT") ? std::atof(std::getenv("DIAG_HT")) : 6e-6 * std::max(std::abs(t), 1.0);
    f(state, p, t + ht);
    f(state, m, t - ht);
    for (std::size_t r = 0; r < n; ++r) dfdt[r] = (p[r] - m[r]) / (2 * ht);
  };
  const double atol = s.setup.stiff.abs_tol, rtol = s.setup.stiff.rel_tol;
  odeint::rosenbrock4<double> stepper;
  UV state(n), xout(n), xerr(n);
  std::copy(x.begin(), x.end(), state.begin());
  double t = 0, dt = 1e-4;
  const double t_end = std::getenv("MEASURE_T") ? std::atof(std::getenv("MEASURE_T")) : 30.0;
  std::vector<double> spectra{1.0, 10.0, 30.0};
  std::size_t next_spectrum = 0, steps = 0, rejected = 0;
  double next_report = 0;
  std::vector<std::size_t> dominant(n, 0);
  while (t < t_end) {
    if (next_spectrum < spectra.size() && t >= spectra[next_spectrum]) {
      OdeState xs(state.begin(), state.end());
      for (double h : {1e-4, 6e-6, 1e-7}) {
        Eigen::MatrixXd J = closed_loop_jacobian(sim, xs, t, h, 1e-2);
        Eigen::EigenSolver<Eigen::MatrixXd> es(J);
        std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + n);
        std::sort(ev.begin(), ev.end(), [](auto a, auto b) { return a.real() < b.real(); });
        std::cout << "t = " << t << " s, FD step " << h << ": eigenvalues";
        for (auto e : ev) std::cout << " " << e;
        std::cout << "\n";
      }
      ++next_spectrum;
    }
    if (std::getenv("DIAG_SCALING") && t >= std::atof(std::getenv("DIAG_SCALING"))) {
      // Local error against a tight dopri5 solution, and rosenbrock4's estimate, per step size.
      for (double h : {1e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
        stepper.do_step(std::make_pair(f, jac), state, t, xout, h, xerr);
        OdeState reference(state.begin(), state.end());
        IntegratorSettings tight;
        tight.abs_tol = tight.rel_tol = 1e-14;
        integrate_sampled([&](const OdeState& a, OdeState& b, double tt) { sim.closed_loop_derivative(a, b, tt); },
                          reference, {t, t + h}, tight, [](const OdeState&, double) {});
        std::cout << "h " << h;
        for (std::size_t i = 0; i < n; ++i) {
          const double sk = atol + rtol * std::abs(state[i]);
          std::cout << " | " << state_names[i] << " est " << xerr[i] / sk << " true " << (xout[i] - reference[i]) / sk;
        }
        std::cout << "\n";
      }
      return;
    }
    double step = std::min(dt, t_end - t);
    stepper.do_step(std::make_pair(f, jac), state, t, xout, step, xerr);
    double err = 0;
    std::size_t worst = 0;
    double worst_value = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const double sk = atol + rtol * std::max(std::abs(state[i]), std::abs(xout[i]));
      const double e = xerr[i] / sk;
      err += e * e;
      if (std::abs(e) > worst_value) { worst_value = std::abs(e); worst = i; }
    }
    err = std::sqrt(err / static_cast<double>(n));
    const double fac = std::max(1.0 / 6, std::min(5.0, std::pow(err, 0.25) / 0.9));
    if (err <= 1) {
      t += step;
      state = xout;
      ++steps;
      ++dominant[worst];
      if (t >= next_report) {
        std::cout << "t " << t << " dt " << step << " err " << err << " dominant " << state_names[worst] << " |x| "
                  << state[worst] << " xerr/sk " << worst_value << "\n";
        next_report += t_end / 30;
      }
    } else {
      ++rejected;
    }
    dt = step / fac;
  }
  std::cout << "steps " << steps << " rejected " << rejected << "\n";
  for (std::size_t i = 0; i < n; ++i)
    if (dominant[i]) std::cout << "  dominant " << state_names[i] << ": " << dominant[i] << " steps\n";
}

// Order of rosenbrock4 on the reference ODE alone (z' = r(t, z), non-stiff, smooth).
TEST_CASE("measure: reference ODE order", "[.diagnose_reference]") {
  Scenario s = testing::load_flexible_scenario("np2015_ex2_circle");
  RobotModel model(*s.kernels);
  FreeFloatingPathReference ref(model, s.reference.circle, s.reference.theta0, s.reference.path_gain, 1e-9);
  namespace odeint = boost::numeric::odeint;
  using UV = boost::numeric::ublas::vector<double>;
  using UM = boost::numeric::ublas::matrix<double>;
  Vector z0 = ref.initial_state(s.setup.q0);
  const std::size_t n = static_cast<std::size_t>(z0.size());
  auto f = [&](const UV& x, UV& dx, double t) {
    Vector z(n), dz;
    for (std::size_t i = 0; i < n; ++i) z[static_cast<Eigen::Index>(i)] = x[i];
    ref.state_derivative(t, z, dz);
    for (std::size_t i = 0; i < n; ++i) dx[i] = dz[static_cast<Eigen::Index>(i)];
  };
  auto jac = [&](const UV& x, UM& J, const double& t, UV& dfdt) {
    UV p(n), m(n), probe = x;
    for (std::size_t k = 0; k < n; ++k) {
      const double h = 1e-6 * std::max(std::abs(x[k]), 1e-2);
      probe[k] = x[k] + h;
      f(probe, p, t);
      probe[k] = x[k] - h;
      f(probe, m, t);
      probe[k] = x[k];
      for (std::size_t r = 0; r < n; ++r) J(r, k) = (p[r] - m[r]) / (2 * h);
    }
    f(x, p, t + 1e-5);
    f(x, m, t - 1e-5);
    for (std::size_t r = 0; r < n; ++r) dfdt[r] = (p[r] - m[r]) / 2e-5;
  };
  const double t0 = 3;
  UV x0(n);
  {
    // z(3) by fine RK4
    Vector z = z0;
    const double dt = 1e-3;
    for (double t = 0; t < t0 - 1e-12; t += dt) {
      Vector k1, k2, k3, k4;
      ref.state_derivative(t, z, k1);
      ref.state_derivative(t + dt / 2, z + dt / 2 * k1, k2);
      ref.state_derivative(t + dt / 2, z + dt / 2 * k2, k3);
      ref.state_derivative(t + dt, z + dt * k3, k4);
      z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    for (std::size_t i = 0; i < n; ++i) x0[i] = z[static_cast<Eigen::Index>(i)];
  }
  odeint::rosenbrock4<double> stepper;
  for (double h : {1e-4, 1e-3, 1e-2, 1e-1}) {
    UV out(n), err(n);
    stepper.do_step(std::make_pair(f, jac), x0, t0, out, h, err);
    // reference: RK4 with 1000 substeps
    UV z = x0, k1(n), k2(n), k3(n), k4(n), tmp(n);
    const int m = 1000;
    const double dt = h / m;
    for (int i = 0; i < m; ++i) {
      const double t = t0 + i * dt;
      f(z, k1, t);
      tmp = z + dt / 2 * k1; f(tmp, k2, t + dt / 2);
      tmp = z + dt / 2 * k2; f(tmp, k3, t + dt / 2);
      tmp = z + dt * k3; f(tmp, k4, t + dt);
      z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    std::cout << "h " << h;
    for (std::size_t i = 0; i < n; ++i) std::cout << "  err " << out[i] - z[i] << " est " << err[i];
    std::cout << "\n";
  }
}
