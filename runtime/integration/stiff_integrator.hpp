// Stiff time integration, for the flexible-joint closed loops of paper 2 whose fast
// modes reach about -7e4 1/s (zero dynamics under law 45: the rotor on its spring and damper,
// H_qm theta_m_dd + B theta_m_dot + K theta_m ~ forcing, eq. 25a) or -1.7e5 1/s (the motor PID
// damping n^2 Kd / (n^2 I_m) under law 34), where an explicit stepper is limited by stability,
// not accuracy. Two methods:
//   rosenbrock4  Hairer & Wanner's RODAS 4(3) (L-stable, stiffly accurate) through odeint's
//                rosenbrock4 stepper, error controller and dense output, with the coefficient
//                odeint gets wrong corrected (gamma_4, see stiff_integrator.cpp). The Jacobian
//                df/dx and df/dt are central finite differences of the right-hand side
//                (2 n + 2 evaluations per step attempt, h = 6e-6 max(|x_k|, 1e-2): the spectra
//                agree to 6 digits with h = 1e-4 and 1e-7).
//   cvode_bdf    SUNDIALS CVODE, variable-order BDF (orders 1-5) with modified Newton and the
//                dense direct linear solver; the caller's exact OdeJacobian (CVodeSetJacFn) or
//                CVODE's own difference-quotient Jacobian (n right-hand sides), either re-used
//                over many steps (re-evaluated only when the Newton iteration slows down).
// Both see the same tolerances: per component, |local error| <= abs_tol + rel_tol |x| in the
// weighted RMS norm.
#pragma once

#include "runtime/integration/integrator.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace recoverdyn::runtime {

enum class StiffMethod { rosenbrock4, cvode_bdf };
// Where the methods' Jacobian comes from (the scenario key integrator.jacobian): the caller's
// analytic one (when it passes one) or finite differences of the right-hand side; automatic
// leaves the choice to the caller (the simulator: analytic where it is exact, see simulator.hpp).
enum class StiffJacobian { automatic, analytic, finite_difference };

std::string to_string(StiffMethod method);
std::string to_string(StiffJacobian jacobian);

// df/dx (n x n, row-major: entry (r, k) at r n + k) and df/dt at (x, t).
using OdeJacobian = std::function<void(const OdeState& x, double t, std::vector<double>& dfdx, OdeState& dfdt)>;

struct StiffIntegratorSettings {
  bool enabled = false;  // the simulator uses a stiff method instead of IntegratorSettings' method
  StiffMethod method = StiffMethod::rosenbrock4;
  StiffJacobian jacobian = StiffJacobian::automatic;
  double abs_tol = 1e-9;
  double rel_tol = 1e-9;
  double max_step = 0;        // 0: unlimited
  double initial_step = 1e-4;
  std::size_t max_evaluations_per_sample = 2'000'000;
};

struct StiffStatistics {
  std::size_t steps = 0;                 // accepted steps
  std::size_t rejected_steps = 0;        // error-test (and, CVODE, convergence) failures
  std::size_t rhs_evaluations = 0;       // all of them, including those of differenced Jacobians
  std::size_t jacobian_evaluations = 0;  // rosenbrock4: one per step attempt; CVODE: its Jacobian updates
  bool analytic_jacobian = false;        // the caller's OdeJacobian was used
};

// As integrate_sampled (observer at every time in `times`, exceptions end the run early, x holds
// the state reached). `jacobian` (may be empty) is used unless settings.jacobian is
// finite_difference.
StiffStatistics integrate_sampled_stiff(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                        const StiffIntegratorSettings& settings, const OdeObserver& observe,
                                        const OdeJacobian& jacobian = {});

}  // namespace recoverdyn::runtime
