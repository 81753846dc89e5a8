// The stiff integrators on a problem with a known solution that is both stiff and explicitly
// time dependent, like the paper 2 closed loops (fast rotor modes, time-varying references):
// Prothero-Robinson x' = -L (x - cos t) - sin t, exact x = cos t for x(0) = 1, L = 1e5.
// A 4th-order L-stable method needs a few hundred steps at tolerance 1e-8 over 10 s; a method
// that drops to first order on df/dt (odeint's rosenbrock4 with its gamma_4 sign error, see
// stiff_integrator.cpp) needs ~10^5 and fails the step bound, an explicit method ~10^6.
#include "runtime/integration/stiff_integrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace recoverdyn::runtime;

TEST_CASE("stiff integrators: order and accuracy on a stiff non-autonomous problem", "[runtime][stiff]") {
  const double lambda = 1e5;
  const OdeRhs rhs = [&](const OdeState& x, OdeState& dxdt, double t) {
    dxdt[0] = -lambda * (x[0] - std::cos(t)) - std::sin(t);
    dxdt[1] = x[0];  // integral of x: exact sin t, checks the quadrature of the stiff component
  };
  std::vector<double> times;
  for (int k = 0; k <= 100; ++k) times.push_back(0.1 * k);
  for (StiffMethod method : {StiffMethod::rosenbrock4, StiffMethod::cvode_bdf}) {
    StiffIntegratorSettings settings;
    settings.enabled = true;
    settings.method = method;
    settings.abs_tol = settings.rel_tol = 1e-8;
    OdeState x{1.0, 0.0};
    double worst = 0, worst_integral = 0;
    const StiffStatistics stats = integrate_sampled_stiff(rhs, x, times, settings, [&](const OdeState& s, double t) {
      worst = std::max(worst, std::abs(s[0] - std::cos(t)));
      worst_integral = std::max(worst_integral, std::abs(s[1] - std::sin(t)));
    });
    CAPTURE(to_string(method), stats.steps, stats.rejected_steps, stats.rhs_evaluations);
    CHECK(worst < 1e-6);
    CHECK(worst_integral < 1e-6);
    CHECK(x[0] == Approx(std::cos(10.0)).margin(1e-6));
    CHECK(stats.steps > 0);
    CHECK(stats.steps < 3000);
  }
}
