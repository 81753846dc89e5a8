// Stiff time integration (issue 6): odeint's rosenbrock4 (Kaps-Rentrop 4(3), L-stable, with its
// error controller and dense output), for the flexible-joint closed loops of paper 2 whose
// fast modes reach about -2e5 1/s (zero dynamics under law 45; the motor-side PID damping
// n^2 Kd / (n^2 I_m) under law 34), where an explicit stepper is limited by stability, not
// accuracy. The Jacobian df/dx and df/dt are central finite differences of the right-hand side
// (2 n + 2 evaluations per step, truncation O(h^2) with h = 6e-6 max(|x_k|, 1e-2): relative
// Jacobian errors ~1e-10, far below what the Rosenbrock error estimate is sensitive to).
#pragma once

#include "runtime/integration/integrator.hpp"

#include <cstddef>

namespace recoverdyn::runtime {

struct StiffIntegratorSettings {
  bool enabled = false;  // the simulator uses rosenbrock4 instead of IntegratorSettings' method
  double abs_tol = 1e-9;
  double rel_tol = 1e-9;
  double max_step = 0;        // 0: unlimited
  double initial_step = 1e-4;
  std::size_t max_evaluations_per_sample = 2'000'000;
};

struct StiffStatistics {
  std::size_t rhs_evaluations = 0;       // including those of the finite-difference Jacobians
  std::size_t jacobian_evaluations = 0;  // one per step attempt (accepted or rejected)
};

// As integrate_sampled (observer at every time in `times`, exceptions end the run early).
StiffStatistics integrate_sampled_stiff(const OdeRhs& rhs, OdeState& x, const std::vector<double>& times,
                                        const StiffIntegratorSettings& settings, const OdeObserver& observe);

}  // namespace recoverdyn::runtime
