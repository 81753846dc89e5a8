// The one singular test of the failure-recovery law (paper 1 eqs. 9-12), which divides by the
// coupling h_ij of the failed joint i and the sacrificed joint j: the law is singular when
//     |h_ij| < threshold * sqrt(|h_ii h_jj|),
// a scale-free measure of the coupling (by Cauchy-Schwarz on the positive definite H,
// |h_ij| <= sqrt(h_ii h_jj), so the ratio lies in [0, 1]). The generated reduced_dynamics_* and
// failure_recovery_torque_* kernels emit the same comparison (generator/codegen/support/
// failure_recovery.inc); RecoveryController applies it when a table has no such kernel. A NaN
// or infinite coupling counts as singular.
#pragma once

#include <cmath>

namespace recoverdyn::runtime {

inline constexpr double default_recovery_singular_threshold = 1e-3;

inline bool recovery_law_singular(double h_ij, double h_ii, double h_jj, double threshold) {
  const double coupling = std::abs(h_ij);
  return !(coupling >= threshold * std::sqrt(std::abs(h_ii * h_jj))) || !(coupling <= 1e300);
}

}  // namespace recoverdyn::runtime
