#include "runtime/integration/integrator.hpp"

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace recoverdyn::runtime {

namespace odeint = boost::numeric::odeint;

std::string to_string(IntegratorMethod method) {
  switch (method) {
    case IntegratorMethod::dormand_prince_5_4: return "dopri5";
    case IntegratorMethod::rk4_fixed: return "rk4";
  }
  return "?";
}

std::vector<double> sample_times(double t0, double t_end, double period) {
  if (!(period > 0)) throw std::invalid_argument("sample period must be positive");
  std::vector<double> times;
  for (long k = 0;; ++k) {
    double t = t0 + static_cast<double>(k) * period;  // no accumulated round-off
    if (t > t_end - 1e-9 * period) break;
    times.push_back(t);
  }
  times.push_back(t_end);
  return times;
}

namespace {

// Step-size underflow: an adaptive method whose step has shrunk below what the time variable can
// resolve keeps evaluating the right-hand side at the same t (each dopri5 step evaluates 6 stages
// spread over the step). Many evaluations in a row within a few ulps of one time are that.
class StepUnderflowGuard {
 public:
  void check(double t) {
    const double resolution = 16 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t));
    if (std::abs(t - anchor_) <= resolution) {
      if (++count_ > kLimit)
        throw IntegrationStalled("t = " + std::to_string(t) +
                                 " s: step size underflow (the adaptive step fell below the resolution of t, " +
                                 std::to_string(count_) + " evaluations at the same time): the motion is singular or diverges");
    } else {
      anchor_ = t;
      count_ = 0;
    }
  }

 private:
  static constexpr std::size_t kLimit = 120;
  double anchor_ = std::numeric_limits<double>::quiet_NaN();
  std::size_t count_ = 0;
};

}  // namespace

std::size_t integrate_sampled(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                              const IntegratorSettings& settings, const OdeObserver& observe, std::size_t* steps) {
  if (times.empty()) return 0;
  std::size_t evaluations = 0, since_sample = 0;
  StepUnderflowGuard underflow;
  auto system = [&](const OdeState& state, OdeState& dxdt, double t) {
    ++evaluations;
    if (++since_sample > settings.max_evaluations_per_sample)
      throw IntegrationStalled("t = " + std::to_string(t) + " s: the integrator makes no progress (" +
                               std::to_string(since_sample) + " evaluations since the last sample): the motion diverges or is stiff");
    underflow.check(t);
    rhs(state, dxdt, t);
  };
  auto observer = [&](const OdeState& state, double t) {
    since_sample = 0;
    observe(state, t);
  };
  if (times.size() == 1) {
    observe(x, times.front());
    return 0;
  }
  std::size_t taken = 0;
  try {
    switch (settings.method) {
      case IntegratorMethod::dormand_prince_5_4: {
        using Stepper = odeint::runge_kutta_dopri5<OdeState>;
        if (settings.max_step > 0) {
          auto dense = odeint::make_dense_output(settings.abs_tol, settings.rel_tol, settings.max_step, Stepper());
          taken = odeint::integrate_times(dense, system, x, times.begin(), times.end(), settings.initial_step, observer);
        } else {
          auto dense = odeint::make_dense_output(settings.abs_tol, settings.rel_tol, Stepper());
          taken = odeint::integrate_times(dense, system, x, times.begin(), times.end(), settings.initial_step, observer);
        }
        break;
      }
      case IntegratorMethod::rk4_fixed: {
        odeint::runge_kutta4<OdeState> stepper;
        taken = odeint::integrate_times(stepper, system, x, times.begin(), times.end(), settings.fixed_step, observer);
        break;
      }
    }
  } catch (const odeint::odeint_error& e) {
    // odeint's own give-ups (no step size found, no progress): a run-time fault of the motion,
    // reported like the others, never an internal error.
    throw IntegrationStalled(std::string("the integrator gave up: ") + e.what());
  }
  if (steps) *steps = taken;
  return evaluations;
}

}  // namespace recoverdyn::runtime
