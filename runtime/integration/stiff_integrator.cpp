#include "runtime/integration/stiff_integrator.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace recoverdyn::runtime {

namespace odeint = boost::numeric::odeint;
using UblasVector = boost::numeric::ublas::vector<double>;
using UblasMatrix = boost::numeric::ublas::matrix<double>;

StiffStatistics integrate_sampled_stiff(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                        const StiffIntegratorSettings& settings, const OdeObserver& observe) {
  StiffStatistics stats;
  if (times.empty()) return stats;
  if (times.size() == 1) {
    observe(x, times.front());
    return stats;
  }
  const std::size_t n = x.size();
  std::size_t since_sample = 0;
  OdeState in(n), out(n);
  auto f = [&](const UblasVector& state, UblasVector& dxdt, double t) {
    ++stats.rhs_evaluations;
    if (++since_sample > settings.max_evaluations_per_sample)
      throw IntegrationStalled("t = " + std::to_string(t) + " s: rosenbrock4 makes no progress (" +
                               std::to_string(since_sample) + " evaluations since the last sample): the motion diverges");
    std::copy(state.begin(), state.end(), in.begin());
    rhs(in, out, t);
    std::copy(out.begin(), out.end(), dxdt.begin());
  };
  auto system = [&](const UblasVector& state, UblasVector& dxdt, double t) { f(state, dxdt, t); };
  const double jacobian_step = 6e-6;
  auto jacobian = [&](const UblasVector& state, UblasMatrix& J, const double& t, UblasVector& dfdt) {
    ++stats.jacobian_evaluations;
    UblasVector probe = state, plus(n), minus(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double h = jacobian_step * std::max(std::abs(state[k]), 1e-2);
      probe[k] = state[k] + h;
      f(probe, plus, t);
      probe[k] = state[k] - h;
      f(probe, minus, t);
      probe[k] = state[k];
      for (std::size_t r = 0; r < n; ++r) J(r, k) = (plus[r] - minus[r]) / (2 * h);
    }
    const double ht = 6e-6 * std::max(std::abs(t), 1.0);
    f(state, plus, t + ht);
    f(state, minus, t - ht);
    for (std::size_t r = 0; r < n; ++r) dfdt[r] = (plus[r] - minus[r]) / (2 * ht);
  };
  auto observer = [&](const UblasVector& state, double t) {
    since_sample = 0;
    OdeState s(state.begin(), state.end());
    observe(s, t);
  };
  UblasVector state(n);
  std::copy(x.begin(), x.end(), state.begin());
  const double max_step = settings.max_step > 0 ? settings.max_step : times.back() - times.front();
  auto dense = odeint::make_dense_output(settings.abs_tol, settings.rel_tol, max_step, odeint::rosenbrock4<double>());
  try {
    odeint::integrate_times(dense, std::make_pair(system, jacobian), state, times.begin(), times.end(),
                            settings.initial_step, observer);
  } catch (...) {
    std::copy(state.begin(), state.end(), x.begin());
    throw;
  }
  std::copy(state.begin(), state.end(), x.begin());
  return stats;
}

}  // namespace recoverdyn::runtime
