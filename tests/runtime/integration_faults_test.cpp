// Run-time faults of the integration are reported, never looped on or divided by:
// a finite-time blow-up x' = x^2, x(0) = 1 (x = 1/(1 - t), singular at t = 1) drives dopri5's
// adaptive step below the resolution of t; integrate_sampled reports that (IntegrationStalled,
// naming the time) before the sample at t = 2, with x still finite or the report about it, and the
// samples before the singularity stay exact.
#include "runtime/integration/integrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace recoverdyn::runtime;

TEST_CASE("integration: a finite-time singularity is reported as a step-size underflow", "[runtime][faults]") {
  const OdeRhs rhs = [](const OdeState& x, OdeState& dxdt, double) { dxdt[0] = x[0] * x[0]; };
  const std::vector<double> times = sample_times(0.0, 2.0, 0.1);
  IntegratorSettings settings;
  settings.abs_tol = settings.rel_tol = 1e-10;
  OdeState x{1.0};
  double last_sample = -1;
  std::string report;
  try {
    integrate_sampled(rhs, x, times, settings, [&](const OdeState& s, double t) {
      if (t < 0.95) CHECK(s[0] == Approx(1 / (1 - t)).epsilon(1e-7));
      last_sample = t;
    });
  } catch (const IntegrationStalled& e) {
    report = e.what();
  }
  CAPTURE(report, last_sample);
  CHECK_THAT(report, Catch::Contains("step size underflow") || Catch::Contains("gave up") || Catch::Contains("no progress"));
  CHECK(last_sample < 1.0);  // nothing sampled past the singularity
  CHECK(last_sample >= 0.9);
}
