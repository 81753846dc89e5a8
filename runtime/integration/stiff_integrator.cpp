#include "runtime/integration/stiff_integrator.hpp"

#include <boost/numeric/odeint.hpp>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace recoverdyn::runtime {

namespace odeint = boost::numeric::odeint;
using UblasVector = boost::numeric::ublas::vector<double>;
using UblasMatrix = boost::numeric::ublas::matrix<double>;

std::string to_string(StiffMethod method) {
  switch (method) {
    case StiffMethod::rosenbrock4: return "rosenbrock4";
    case StiffMethod::cvode_bdf: return "cvode_bdf";
  }
  return "?";
}

std::string to_string(StiffJacobian jacobian) {
  switch (jacobian) {
    case StiffJacobian::automatic: return "automatic";
    case StiffJacobian::analytic: return "analytic";
    case StiffJacobian::finite_difference: return "finite_difference";
  }
  return "?";
}

namespace {

// Hairer & Wanner's RODAS (Solving ODEs II, Sec. IV.7; rodas.f) as odeint tabulates it, with the
// time-derivative weight of the fourth stage corrected: gamma_4 = sum_j gamma_4j = -0.0362
// (rodas.f: D4 = -0.03620000000000023). Boost.Odeint (checked: 1.74) has d4 = +0.0362, which
// breaks every order condition that carries df/dt: on a non-autonomous right-hand side the local
// error is O(h^2 f_t), i.e. first order (even x' = e^t is integrated to first order), and the
// error controller shrinks the steps as f_t grows. That was the whole of the slow Example 2 runs
// (paper 2's examples): their path reference depends on t. All other coefficients agree with rodas.f.
template <class Value>
struct RodasCoefficients : odeint::default_rosenbrock_coefficients<Value> {
  RodasCoefficients() : d4(static_cast<Value>(-0.3620000000000023e-01)) {}
  const Value d4;  // hides the base's d4, which rosenbrock4 reads as m_coef.d4
};

using RodasStepper = odeint::rosenbrock4<double, RodasCoefficients<double>>;

IntegrationStalled stalled(double t, std::size_t evaluations, const std::string& method) {
  return IntegrationStalled("t = " + std::to_string(t) + " s: " + method + " makes no progress (" +
                            std::to_string(evaluations) + " evaluations since the last sample): the motion diverges");
}

StiffStatistics integrate_rosenbrock(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                     const StiffIntegratorSettings& settings, const OdeObserver& observe,
                                     const OdeJacobian& exact) {
  StiffStatistics stats;
  stats.analytic_jacobian = static_cast<bool>(exact);
  std::vector<double> dfdx;
  OdeState dfdt_exact;
  const std::size_t n = x.size();
  std::size_t since_sample = 0;
  OdeState in(n), out(n);
  auto f = [&](const UblasVector& state, UblasVector& dxdt, double t) {
    ++stats.rhs_evaluations;
    if (++since_sample > settings.max_evaluations_per_sample) throw stalled(t, since_sample, "rosenbrock4");
    std::copy(state.begin(), state.end(), in.begin());
    rhs(in, out, t);
    std::copy(out.begin(), out.end(), dxdt.begin());
  };
  auto system = [&](const UblasVector& state, UblasVector& dxdt, double t) { f(state, dxdt, t); };
  const double jacobian_step = 6e-6;
  auto jacobian = [&](const UblasVector& state, UblasMatrix& J, const double& t, UblasVector& dfdt) {
    ++stats.jacobian_evaluations;
    if (exact) {
      std::copy(state.begin(), state.end(), in.begin());
      exact(in, t, dfdx, dfdt_exact);
      for (std::size_t r = 0; r < n; ++r)
        for (std::size_t k = 0; k < n; ++k) J(r, k) = dfdx[r * n + k];
      std::copy(dfdt_exact.begin(), dfdt_exact.end(), dfdt.begin());
      return;
    }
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
  auto dense = odeint::make_dense_output(settings.abs_tol, settings.rel_tol, max_step, RodasStepper());
  try {
    stats.steps = odeint::integrate_times(dense, std::make_pair(system, jacobian), state, times.begin(), times.end(),
                                          settings.initial_step, observer);
  } catch (...) {
    std::copy(state.begin(), state.end(), x.begin());
    throw;
  }
  std::copy(state.begin(), state.end(), x.begin());
  stats.rejected_steps = stats.jacobian_evaluations > stats.steps ? stats.jacobian_evaluations - stats.steps : 0;
  return stats;
}

// ---- SUNDIALS CVODE (BDF, dense direct solver)

struct CvodeRun {
  const OdeRhs* rhs = nullptr;
  const OdeJacobian* jacobian = nullptr;  // the caller's exact Jacobian, if used
  std::vector<double> dfdx;
  OdeState dfdt;
  const StiffIntegratorSettings* settings = nullptr;
  OdeState in, out;
  std::size_t evaluations = 0, since_sample = 0;
  std::exception_ptr failure;  // an exception from the right-hand side: rethrown after CVode returns
  std::string message;         // CVODE's own error message
};

int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& run = *static_cast<CvodeRun*>(user_data);
  try {
    ++run.evaluations;
    if (++run.since_sample > run.settings->max_evaluations_per_sample) throw stalled(t, run.since_sample, "CVODE");
    const sunrealtype* yv = N_VGetArrayPointer(y);
    std::copy(yv, yv + run.in.size(), run.in.begin());
    (*run.rhs)(run.in, run.out, t);
    std::copy(run.out.begin(), run.out.end(), N_VGetArrayPointer(ydot));
    return 0;
  } catch (...) {
    run.failure = std::current_exception();
    return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL
  }
}

// CVLsJacFn: the caller's df/dx into CVODE's dense (column-major) matrix.
int cvode_jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector, N_Vector) {
  auto& run = *static_cast<CvodeRun*>(user_data);
  try {
    const std::size_t n = run.in.size();
    const sunrealtype* yv = N_VGetArrayPointer(y);
    std::copy(yv, yv + n, run.in.begin());
    (*run.jacobian)(run.in, t, run.dfdx, run.dfdt);
    for (std::size_t k = 0; k < n; ++k) {
      sunrealtype* column = SUNDenseMatrix_Column(J, static_cast<sunindextype>(k));
      for (std::size_t r = 0; r < n; ++r) column[r] = run.dfdx[r * n + k];
    }
    return 0;
  } catch (...) {
    run.failure = std::current_exception();
    return -1;  // unrecoverable: CVode returns CV_LSETUP_FAIL
  }
}

void cvode_error_handler(int, const char*, const char*, char* message, void* user_data) {
  static_cast<CvodeRun*>(user_data)->message = message;
}

struct CvodeHandles {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~CvodeHandles() {
    if (memory) CVodeFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + call + " failed (flag " + std::to_string(flag) + ")");
}

StiffStatistics integrate_cvode(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                const StiffIntegratorSettings& settings, const OdeObserver& observe,
                                const OdeJacobian& exact) {
  const auto n = static_cast<sunindextype>(x.size());
  CvodeRun run;
  run.rhs = &rhs;
  if (exact) run.jacobian = &exact;
  run.settings = &settings;
  run.in.resize(x.size());
  run.out.resize(x.size());
  CvodeHandles h;
  check(SUNContext_Create(nullptr, &h.context), "SUNContext_Create");
  h.y = N_VNew_Serial(n, h.context);
  if (!h.y) throw std::runtime_error("CVODE: N_VNew_Serial failed");
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(h.y));
  h.memory = CVodeCreate(CV_BDF, h.context);
  if (!h.memory) throw std::runtime_error("CVODE: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(h.memory, cvode_error_handler, &run), "CVodeSetErrHandlerFn");
  check(CVodeInit(h.memory, cvode_rhs, times.front(), h.y), "CVodeInit");
  check(CVodeSetUserData(h.memory, &run), "CVodeSetUserData");
  check(CVodeSStolerances(h.memory, settings.rel_tol, settings.abs_tol), "CVodeSStolerances");
  h.matrix = SUNDenseMatrix(n, n, h.context);
  h.solver = SUNLinSol_Dense(h.y, h.matrix, h.context);
  if (!h.matrix || !h.solver) throw std::runtime_error("CVODE: dense matrix / linear solver creation failed");
  check(CVodeSetLinearSolver(h.memory, h.solver, h.matrix), "CVodeSetLinearSolver");
  if (run.jacobian) check(CVodeSetJacFn(h.memory, cvode_jacobian), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(h.memory, -1), "CVodeSetMaxNumSteps");  // no limit; the evaluation guard stops runaways
  check(CVodeSetInitStep(h.memory, settings.initial_step), "CVodeSetInitStep");
  if (settings.max_step > 0) check(CVodeSetMaxStep(h.memory, settings.max_step), "CVodeSetMaxStep");
  check(CVodeSetStopTime(h.memory, times.back()), "CVodeSetStopTime");  // never evaluate past the end

  StiffStatistics stats;
  stats.analytic_jacobian = run.jacobian != nullptr;
  auto collect = [&] {
    long steps = 0, rhs_evals = 0, lin_rhs_evals = 0, jacobians = 0, error_fails = 0, convergence_fails = 0;
    CVodeGetNumSteps(h.memory, &steps);
    CVodeGetNumRhsEvals(h.memory, &rhs_evals);
    CVodeGetNumLinRhsEvals(h.memory, &lin_rhs_evals);
    CVodeGetNumJacEvals(h.memory, &jacobians);
    CVodeGetNumErrTestFails(h.memory, &error_fails);
    CVodeGetNumNonlinSolvConvFails(h.memory, &convergence_fails);
    stats.steps = static_cast<std::size_t>(steps);
    stats.rhs_evaluations = static_cast<std::size_t>(rhs_evals + lin_rhs_evals);
    stats.jacobian_evaluations = static_cast<std::size_t>(jacobians);
    stats.rejected_steps = static_cast<std::size_t>(error_fails + convergence_fails);
  };
  auto current_state = [&] {
    const sunrealtype* yv = N_VGetArrayPointer(h.y);
    std::copy(yv, yv + x.size(), x.begin());
  };
  observe(x, times.front());
  for (std::size_t k = 1; k < times.size(); ++k) {
    sunrealtype reached = times[k - 1];
    const int flag = CVode(h.memory, times[k], h.y, &reached, CV_NORMAL);
    if (flag < 0) {
      current_state();
      collect();
      if (run.failure) std::rethrow_exception(run.failure);
      throw IntegrationStalled("t = " + std::to_string(reached) + " s: CVODE failed (flag " + std::to_string(flag) +
                               "): " + run.message);
    }
    current_state();
    run.since_sample = 0;
    observe(x, times[k]);
  }
  collect();
  return stats;
}

}  // namespace

StiffStatistics integrate_sampled_stiff(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                        const StiffIntegratorSettings& settings, const OdeObserver& observe,
                                        const OdeJacobian& jacobian) {
  const OdeJacobian none;
  const OdeJacobian& exact = settings.jacobian == StiffJacobian::finite_difference ? none : jacobian;
  if (times.empty()) return {};
  if (times.size() == 1) {
    observe(x, times.front());
    return {};
  }
  switch (settings.method) {
    case StiffMethod::rosenbrock4: return integrate_rosenbrock(rhs, x, times, settings, observe, exact);
    case StiffMethod::cvode_bdf: return integrate_cvode(rhs, x, times, settings, observe, exact);
  }
  return {};
}

}  // namespace recoverdyn::runtime
