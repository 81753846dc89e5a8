// The same closed-form inverse of H_bb for repeated solves H_bb x = (f, n).
struct BaseInverse {
  double inverse_mass = 0.0;
  double c[3] = {0.0, 0.0, 0.0};                   // system CM, base frame
  double J[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};    // I_cm^-1: xx, yy, zz, xy, xz, yz (planar: J[2])
};
[[maybe_unused]] bool base_inverse(const double* Hf, BaseInverse& inverse) {
  double scale = 0.0;
  for (int r = 0; r < base_dim; ++r) scale = Hf[r * full_dim + r] > scale ? Hf[r * full_dim + r] : scale;
  const double M = Hf[0];
  if (!(M > 1e-14 * scale)) return false;
  inverse.inverse_mass = 1.0 / M;
  if constexpr (base_dim == 6) {
    double* c = inverse.c;
    c[0] = Hf[5 * full_dim + 1] * inverse.inverse_mass;
    c[1] = -Hf[5 * full_dim + 0] * inverse.inverse_mass;
    c[2] = Hf[4 * full_dim + 0] * inverse.inverse_mass;
    const double mx = M * c[0], my = M * c[1], mz = M * c[2];
    const double Ixx = Hf[3 * full_dim + 3] - my * c[1] - mz * c[2];
    const double Iyy = Hf[4 * full_dim + 4] - mx * c[0] - mz * c[2];
    const double Izz = Hf[5 * full_dim + 5] - mx * c[0] - my * c[1];
    const double Ixy = Hf[3 * full_dim + 4] + mx * c[1];
    const double Ixz = Hf[3 * full_dim + 5] + mx * c[2];
    const double Iyz = Hf[4 * full_dim + 5] + my * c[2];
    const double k00 = Iyy * Izz - Iyz * Iyz, k01 = Ixz * Iyz - Ixy * Izz, k02 = Ixy * Iyz - Ixz * Iyy;
    const double k11 = Ixx * Izz - Ixz * Ixz, k12 = Ixy * Ixz - Ixx * Iyz, k22 = Ixx * Iyy - Ixy * Ixy;
    const double det = Ixx * k00 + Ixy * k01 + Ixz * k02;
    if (!(Ixx > 1e-14 * scale) || !(k22 > 1e-28 * scale * scale) || !(det > 1e-42 * scale * scale * scale)) return false;
    const double inverse_det = 1.0 / det;
    const double J[6] = {k00 * inverse_det, k11 * inverse_det, k22 * inverse_det,
                         k01 * inverse_det, k02 * inverse_det, k12 * inverse_det};
    for (int i = 0; i < 6; ++i) inverse.J[i] = J[i];
  } else {
    inverse.c[0] = Hf[2 * full_dim + 1] * inverse.inverse_mass;
    inverse.c[1] = -Hf[2 * full_dim + 0] * inverse.inverse_mass;
    const double Izz = Hf[2 * full_dim + 2] - M * (inverse.c[0] * inverse.c[0] + inverse.c[1] * inverse.c[1]);
    if (!(Izz > 1e-14 * scale)) return false;
    inverse.J[2] = 1.0 / Izz;
  }
  return true;
}
// x = H_bb^-1 rhs, rhs = (f, n) in the base twist's order.
[[maybe_unused]] void base_solve(const BaseInverse& inverse, const double* rhs, double* x) {
  const double* c = inverse.c;
  const double* J = inverse.J;
  if constexpr (base_dim == 6) {
    const double f0 = rhs[0], f1 = rhs[1], f2 = rhs[2];
    const double n0 = rhs[3] - (c[1] * f2 - c[2] * f1);
    const double n1 = rhs[4] - (c[2] * f0 - c[0] * f2);
    const double n2 = rhs[5] - (c[0] * f1 - c[1] * f0);
    const double w0 = J[0] * n0 + J[3] * n1 + J[4] * n2;
    const double w1 = J[3] * n0 + J[1] * n1 + J[5] * n2;
    const double w2 = J[4] * n0 + J[5] * n1 + J[2] * n2;
    x[0] = f0 * inverse.inverse_mass + (c[1] * w2 - c[2] * w1);
    x[1] = f1 * inverse.inverse_mass + (c[2] * w0 - c[0] * w2);
    x[2] = f2 * inverse.inverse_mass + (c[0] * w1 - c[1] * w0);
    x[3] = w0;
    x[4] = w1;
    x[5] = w2;
  } else {
    const double w = (rhs[2] - (c[0] * rhs[1] - c[1] * rhs[0])) * J[2];
    x[0] = rhs[0] * inverse.inverse_mass + c[1] * w;
    x[1] = rhs[1] * inverse.inverse_mass - c[0] * w;
    x[2] = w;
  }
}

// dH*/dq_k from dHf = dHf/dq_k: differentiating the Schur complement with
// d(H_bb^-1) = -H_bb^-1 dH_bb H_bb^-1 gives
//   dH* = dH_qq - dH_bq^T X - X^T dH_bq + X^T dH_bb X = dH_qq - dH_bq^T X + X^T W,
// with W = dH_bb X - dH_bq.
void reduced_inertia_derivative(const double* dHf, const double* X, double* dH_reduced) {
  double W[base_dim * dof];
  for (int r = 0; r < base_dim; ++r)
    for (int j = 0; j < dof; ++j) {
      double w = -dHf[r * full_dim + base_dim + j];
      for (int s = 0; s < base_dim; ++s) w += dHf[r * full_dim + s] * X[s * dof + j];
      W[r * dof + j] = w;
    }
  for (int i = 0; i < dof; ++i)
    for (int j = i; j < dof; ++j) {
      double h = dHf[(base_dim + i) * full_dim + base_dim + j];
      for (int r = 0; r < base_dim; ++r)
        h += X[r * dof + i] * W[r * dof + j] - dHf[r * full_dim + base_dim + i] * X[r * dof + j];
      dH_reduced[i * dof + j] = h;
      dH_reduced[j * dof + i] = h;
    }
}
