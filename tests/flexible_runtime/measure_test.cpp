// Hidden measurement runs ([.measure]): steps and wall time of rosenbrock4 against dopri5.
#include "tests/flexible_runtime/support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace recoverdyn;
using namespace recoverdyn::runtime;

TEST_CASE("measure: scenario runs", "[.measure]") {
  std::vector<std::string> names{"np2015_ex1_pid", "np2015_ex1_rw", "np2015_ex2_circle"};
  if (std::getenv("MEASURE_ONLY")) names = {std::getenv("MEASURE_ONLY")};
  for (const std::string& name : names) {
    Scenario s = testing::load_flexible_scenario(name);
    s.setup.duration = std::getenv("MEASURE_T") ? std::atof(std::getenv("MEASURE_T")) : 10.0;
    RobotModel model(*s.kernels);
    auto controller = make_controller(s, model);
    Simulator sim(model, *controller, s.setup);
    SimulationResult r = sim.run();
    std::cout << name << " (" << s.kernels->name << (s.kernels == find_kernels(s.robot_name) ? ", generated" : ", symbolic")
              << "): completed " << r.completed << " " << r.stop_reason << " rows " << r.rows.size() << " rhs "
              << r.rhs_evaluations << " jac " << r.jacobian_evaluations << " wall " << r.wall_seconds << " s\n";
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
