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
