#include "generator/dynamics/free_floating_reduction.hpp"

namespace recoverdyn {

using namespace GiNaC;

namespace {
matrix m_(const ex& e) { return ex_to<matrix>(e.evalm()); }

// Adjugate of a 3x3 (or 1x1) matrix, so that A^-1 = adj(A) / det(A) stays a shared DAG
// (GiNaC's inverse() would normal() every entry).
matrix adjugate(const matrix& a) {
  if (a.rows() == 1) return matrix{{1}};
  matrix r(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) {
      unsigned r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      r(i, j) = a(r0, c0) * a(r1, c1) - a(r0, c1) * a(r1, c0);
    }
  return r;
}
ex det(const matrix& a) {
  if (a.rows() == 1) return a(0, 0);
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}
}  // namespace

FreeFloatingReduction reduce_free_floating(const MassMatrixBlocks& blocks, const ex& total_mass) {
  const unsigned d = blocks.linear_dim, a = blocks.angular_dim;
  const unsigned n = blocks.full.rows() - d - a;
  const matrix& H = blocks.full;
  // H_bb = [[M 1, A], [A^T, B]], H_bq = [[Hv], [Hw]].
  matrix A = block(H, 0, d, d, a), B = block(H, d, d, a, a);
  matrix Hv = block(H, 0, d + a, d, n), Hw = block(H, d, d + a, a, n), Hqq = block(H, d + a, d + a, n, n);
  ex inv_mass = pow(total_mass, -1);
  // Linear momentum: M v0 + A w0 + Hv qdot = 0.
  matrix locked = m_(B.sub(A.transpose().mul(A).mul_scalar(inv_mass)));      // inertia about system CM
  matrix W = m_(Hw.sub(A.transpose().mul(Hv).mul_scalar(inv_mass)));
  matrix H1 = m_(Hqq.sub(Hv.transpose().mul(Hv).mul_scalar(inv_mass)));
  // Angular momentum: locked w0 + W qdot = 0.
  ex det_locked = det(locked);
  matrix adj = adjugate(locked);
  ex inv_det = pow(det_locked, -1);
  FreeFloatingReduction r;
  r.locked_inertia = locked;
  r.locked_inertia_determinant = det_locked;
  r.angular_momentum_map = W;
  r.joint_inertia_cm = H1;
  r.base_angular_map = m_(adj.mul(W).mul_scalar(-inv_det));
  matrix correction = m_(W.transpose().mul(adj).mul(W).mul_scalar(inv_det));
  r.reduced_inertia = matrix(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j) {
      ex hij = H1(i, j) - correction(i, j);
      r.reduced_inertia(i, j) = hij;
      r.reduced_inertia(j, i) = hij;
    }
  r.base_linear_map = m_(A.mul(r.base_angular_map).add(Hv).mul_scalar(-inv_mass));
  return r;
}

LinearMomentumReduction eliminate_linear_momentum(const MassMatrixBlocks& blocks, const ex& total_mass) {
  const unsigned d = blocks.linear_dim;
  const unsigned rest = blocks.full.rows() - d;
  const matrix& H = blocks.full;
  // H = [[M 1, X], [X^T, Y]]: M v0 + X (w0, qdot) = 0  =>  reduced Y - X^T X / M.
  matrix X = block(H, 0, d, d, rest), Y = block(H, d, d, rest, rest);
  ex inv_mass = pow(total_mass, -1);
  LinearMomentumReduction r;
  matrix correction = m_(X.transpose().mul(X).mul_scalar(inv_mass));
  r.inertia = matrix(rest, rest);
  for (unsigned i = 0; i < rest; ++i)
    for (unsigned j = i; j < rest; ++j) {
      ex v = Y(i, j) - correction(i, j);
      r.inertia(i, j) = v;
      r.inertia(j, i) = v;
    }
  r.base_linear_map = m_(X.mul_scalar(-inv_mass));
  return r;
}

}  // namespace recoverdyn
