// Time integration with Boost.Odeint: the adaptive Dormand-Prince 5(4) pair with dense output
// (error-controlled steps, output interpolated at the sample times) and the classical fixed-step
// RK4 for real-time use (same cost every step, steps shortened only to land on sample times).
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace recoverdyn::runtime {

enum class IntegratorMethod { dormand_prince_5_4, rk4_fixed };

struct IntegratorSettings {
  IntegratorMethod method = IntegratorMethod::dormand_prince_5_4;
  double abs_tol = 1e-9;    // Dormand-Prince: per-step absolute error bound
  double rel_tol = 1e-9;    //                 and relative error bound
  double max_step = 0;      // Dormand-Prince: largest step (0: unlimited)
  double initial_step = 1e-4;
  double fixed_step = 1e-3;  // RK4 step
  // A run that needs more right-hand-side evaluations than this between two samples is
  // diverging or stiff: integrate_sampled throws IntegrationStalled.
  std::size_t max_evaluations_per_sample = 2'000'000;
};

struct IntegrationStalled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string to_string(IntegratorMethod method);

using OdeState = std::vector<double>;
using OdeRhs = std::function<void(const OdeState& x, OdeState& dxdt, double t)>;
using OdeObserver = std::function<void(const OdeState& x, double t)>;

// The sample times t0, t0 + period, ... up to t_end (t_end included, within 1e-9 period).
std::vector<double> sample_times(double t0, double t_end, double period);

// Integrates x from times.front() to times.back(), calling observe at each time (the state at
// that exact time). The rhs or the observer may throw to end the run early; x then holds the
// state odeint reached. Returns the number of right-hand-side evaluations; *steps (when given)
// receives the number of steps taken.
std::size_t integrate_sampled(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                              const IntegratorSettings& settings, const OdeObserver& observe,
                              std::size_t* steps = nullptr);

}  // namespace recoverdyn::runtime
