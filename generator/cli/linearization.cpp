#include "generator/cli/linearization.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace recoverdyn {

Linearization linearize(const DynamicsDerivatives& derivatives, const std::vector<double>& q,
                        const std::vector<double>& qd, const std::vector<double>& tau,
                        const std::vector<std::size_t>& inputs) {
  const ForwardDynamicsDerivatives fd = derivatives.forward(q, qd, tau);
  const Eigen::Index n = static_cast<Eigen::Index>(derivatives.dof()), m = static_cast<Eigen::Index>(inputs.size());
  Linearization r;
  r.qdd = fd.qdd;
  r.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  r.B = Eigen::MatrixXd::Zero(2 * n, m);
  r.A.topRightCorner(n, n).setIdentity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t row = static_cast<std::size_t>(i);
    for (Eigen::Index j = 0; j < n; ++j) {
      r.A(n + i, j) = fd.dqdd_dq[row][static_cast<std::size_t>(j)];
      r.A(n + i, n + j) = fd.dqdd_dqd[row][static_cast<std::size_t>(j)];
    }
    for (Eigen::Index k = 0; k < m; ++k) r.B(n + i, k) = fd.dqdd_dtau[row][inputs[static_cast<std::size_t>(k)]];
  }
  if (!r.A.allFinite() || !r.B.allFinite()) throw std::domain_error("the linearization is not finite at this state");

  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(2 * n);
  Eigen::Index columns = 2 * n;
  if (m > 0) {
    // (A / rho, B) has the Kalman matrix of (A, B) with its blocks scaled by rho^-p: the same
    // rank, but without the rho^(2n-1) spread that stiff springs (|lambda| ~ 1e2) would put
    // between the first and the last block.
    r.time_scale = std::max(1.0, r.A.cwiseAbs().rowwise().sum().maxCoeff());
    const Eigen::MatrixXd scaled = r.A / r.time_scale;
    Eigen::MatrixXd kalman(2 * n, 2 * n * m), block = r.B;
    for (Eigen::Index p = 0; p < 2 * n; ++p) {
      kalman.middleCols(p * m, m) = block;
      block = scaled * block;
    }
    sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(kalman).singularValues();
    columns = kalman.cols();
  }
  r.controllability_singular_values.assign(sigma.data(), sigma.data() + sigma.size());
  r.rank_tolerance = (sigma.size() ? sigma(0) : 0.0) * static_cast<double>(std::max(2 * n, columns)) *
                     std::numeric_limits<double>::epsilon();
  for (double s : r.controllability_singular_values) r.rank += s > r.rank_tolerance ? 1 : 0;

  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(r.A, false).eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i) r.eigenvalues.push_back({lambda(i).real(), lambda(i).imag()});
  std::sort(r.eigenvalues.begin(), r.eigenvalues.end());
  return r;
}

}  // namespace recoverdyn
