// The linearization of x = (q, qd), xdot = f(x, u) = (qd, FD(q, qd, tau)) at one state, for
// `recoverdyn linearize`:
//   A = [0, 1; dqdd/dq, dqdd/dqd],   B = [0; the columns of dqdd/dtau = H^-1 of the inputs],
// from the exact partials of dynamics_derivatives.hpp; the eigenvalues of A and the numeric
// controllability of (A, B) by the Kalman test: the singular values of [B, SB, ..., S^(2n-1) B]
// with S = A / rho, rho = max(1, |A|_inf) (a time scale: the same rank as A's Kalman matrix),
// and their count above max(rows, cols) eps sigma_max. A margin at one state only: the exact
// generic verdict is `analyze`'s. A linearization can lose rank where the nonlinear system is
// controllable: at rest in zero gravity A = [0, 1; 0, 0] and the rank is twice the number of
// inputs, since an unactuated joint is reached there only through the second-order (velocity)
// coupling of paper 1 eq. (8).
#pragma once

#include "generator/cli/dynamics_derivatives.hpp"

#include <Eigen/Dense>

#include <vector>

namespace recoverdyn {

struct Linearization {
  Eigen::MatrixXd A, B;
  std::vector<double> qdd;                       // FD(q, qd, tau)
  std::vector<std::vector<double>> eigenvalues;  // (re, im), ascending
  std::vector<double> controllability_singular_values;  // descending
  double time_scale = 1;  // rho
  int rank = 0;
  double rank_tolerance = 0;
};

// inputs: indices of the coordinates whose generalized force is an input (the actuated ones less
// the failed joints, which swing freely). Throws std::domain_error where H is singular.
Linearization linearize(const DynamicsDerivatives& derivatives, const std::vector<double>& q,
                        const std::vector<double>& qd, const std::vector<double>& tau,
                        const std::vector<std::size_t>& inputs);

}  // namespace recoverdyn
