#include "generator/codegen/numeric_blocks.hpp"

namespace recoverdyn::codegen {

std::string ldlt_source() {
  return R"(// L D L^T factorization of a symmetric n x n matrix A (row-major, lower triangle read), in place:
// D on the diagonal, the unit lower factor L below it. No pivoting (A is an inertia matrix).
// False when a pivot is not positive relative to the largest diagonal entry, i.e. A is not
// positive definite numerically; nothing is divided by such a pivot.
template <int n>
bool ldlt_factor(double* A) {
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = A[i * n + i] > scale ? A[i * n + i] : scale;
  for (int j = 0; j < n; ++j) {
    double v[n] = {};
    double d = A[j * n + j];
    for (int k = 0; k < j; ++k) {
      v[k] = A[j * n + k] * A[k * n + k];
      d -= A[j * n + k] * v[k];
    }
    if (!(d > 1e-14 * scale)) return false;
    A[j * n + j] = d;
    const double inverse_pivot = 1.0 / d;
    for (int i = j + 1; i < n; ++i) {
      double a = A[i * n + j];
      for (int k = 0; k < j; ++k) a -= A[i * n + k] * v[k];
      A[i * n + j] = a * inverse_pivot;
    }
  }
  return true;
}

// Solves (L D L^T) x = b in place; x holds b on entry.
template <int n>
void ldlt_solve(const double* LD, double* x) {
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < i; ++k) x[i] -= LD[i * n + k] * x[k];
  for (int i = 0; i < n; ++i) x[i] /= LD[i * n + i];
  for (int i = n - 1; i >= 0; --i)
    for (int k = i + 1; k < n; ++k) x[i] -= LD[k * n + i] * x[k];
}
)";
}

std::string base_definite_source() {
  return R"(// H_bb positive definite numerically, from the closed-form elimination's by-products (see
// SpatialRecursions::reduced_dynamics): the system mass M and the pivots D_k of the L D L^T of the
// rotational inertia about the system CM are positive relative to the largest diagonal entry of
// H_bb. d = (M, A_xx, A_yy, A_zz, D_0, D_1, D_2) (spatial) or (M, A_zz, I_cm,zz) (planar); NaN fails.
[[maybe_unused]] bool base_definite(const double* d) {
  if constexpr (base_dim == 6) {
    double scale = d[0];
    for (int r = 1; r < 4; ++r) scale = d[r] > scale ? d[r] : scale;
    return d[0] > 1e-14 * scale && d[4] > 1e-14 * scale && d[5] > 1e-14 * scale && d[6] > 1e-14 * scale;
  } else {
    const double scale = d[1] > d[0] ? d[1] : d[0];
    return d[0] > 1e-14 * scale && d[2] > 1e-14 * scale;
  }
}
)";
}

std::string free_floating_source() {
  return R"(// Momentum elimination of the free-floating base (paper 1 eqs. A2-A4, zero momentum): the base
// twist is nu_b = -H_bb^-1 H_bq qd and the joint-space inertia is the Schur complement
// H* = H_qq - H_bq^T H_bb^-1 H_bq. Hf is the full floating-base inertia (base twist first,
// full_dim square). Writes X = H_bb^-1 H_bq (base_dim x dof) and H* (dof x dof); zeros and false
// when H_bb is not positive definite numerically (a massless base).
// H_bb is the composite inertia of the whole system about the base-frame origin, which is
// inverted in closed form through the system CM c = h / M (h = M c read off H_bb): with base
// twist (v, w), H_bb = [M 1, -M [c]x; M [c]x, A], and H_bb (x_v, x_w) = (f, n) gives
//   x_w = I_cm^-1 (n - c x f),   x_v = f / M + c x x_w,   I_cm = A - M (|c|^2 1 - c c^T)
// (I_cm: the rotational inertia about the system CM). Planar (vx, vy, w): the same with
// scalar w-components.
bool eliminate_base(const double* Hf, double* X, double* H_reduced) {
  auto fail = [&] {
    for (int i = 0; i < base_dim * dof; ++i) X[i] = 0.0;
    for (int i = 0; i < dof * dof; ++i) H_reduced[i] = 0.0;
    return false;
  };
  double scale = 0.0;
  for (int r = 0; r < base_dim; ++r) scale = Hf[r * full_dim + r] > scale ? Hf[r * full_dim + r] : scale;
  const double M = Hf[0];
  if (!(M > 1e-14 * scale)) return fail();
  const double inverse_mass = 1.0 / M;
  if constexpr (base_dim == 6) {
    const double c[3] = {Hf[5 * full_dim + 1] * inverse_mass, -Hf[5 * full_dim + 0] * inverse_mass,
                         Hf[4 * full_dim + 0] * inverse_mass};
    // I_cm = A - M (|c|^2 1 - c c^T) = A + M [c]x [c]x, symmetric: xx, yy, zz, xy, xz, yz.
    const double mx = M * c[0], my = M * c[1], mz = M * c[2];
    const double Ixx = Hf[3 * full_dim + 3] - my * c[1] - mz * c[2];
    const double Iyy = Hf[4 * full_dim + 4] - mx * c[0] - mz * c[2];
    const double Izz = Hf[5 * full_dim + 5] - mx * c[0] - my * c[1];
    const double Ixy = Hf[3 * full_dim + 4] + mx * c[1];
    const double Ixz = Hf[3 * full_dim + 5] + mx * c[2];
    const double Iyz = Hf[4 * full_dim + 5] + my * c[2];
    // Inverse by cofactors; the leading minors decide definiteness.
    const double k00 = Iyy * Izz - Iyz * Iyz, k01 = Ixz * Iyz - Ixy * Izz, k02 = Ixy * Iyz - Ixz * Iyy;
    const double k11 = Ixx * Izz - Ixz * Ixz, k12 = Ixy * Ixz - Ixx * Iyz, k22 = Ixx * Iyy - Ixy * Ixy;
    const double det = Ixx * k00 + Ixy * k01 + Ixz * k02;
    if (!(Ixx > 1e-14 * scale) || !(k22 > 1e-28 * scale * scale) || !(det > 1e-42 * scale * scale * scale)) return fail();
    const double inverse_det = 1.0 / det;
    const double J00 = k00 * inverse_det, J01 = k01 * inverse_det, J02 = k02 * inverse_det;
    const double J11 = k11 * inverse_det, J12 = k12 * inverse_det, J22 = k22 * inverse_det;
    for (int j = 0; j < dof; ++j) {
      const double f0 = Hf[0 * full_dim + base_dim + j], f1 = Hf[1 * full_dim + base_dim + j], f2 = Hf[2 * full_dim + base_dim + j];
      const double n0 = Hf[3 * full_dim + base_dim + j] - (c[1] * f2 - c[2] * f1);
      const double n1 = Hf[4 * full_dim + base_dim + j] - (c[2] * f0 - c[0] * f2);
      const double n2 = Hf[5 * full_dim + base_dim + j] - (c[0] * f1 - c[1] * f0);
      const double w0 = J00 * n0 + J01 * n1 + J02 * n2;
      const double w1 = J01 * n0 + J11 * n1 + J12 * n2;
      const double w2 = J02 * n0 + J12 * n1 + J22 * n2;
      X[0 * dof + j] = f0 * inverse_mass + (c[1] * w2 - c[2] * w1);
      X[1 * dof + j] = f1 * inverse_mass + (c[2] * w0 - c[0] * w2);
      X[2 * dof + j] = f2 * inverse_mass + (c[0] * w1 - c[1] * w0);
      X[3 * dof + j] = w0;
      X[4 * dof + j] = w1;
      X[5 * dof + j] = w2;
    }
  } else {
    // Planar: H_bb = [M, 0, -M c_y; 0, M, M c_x; -M c_y, M c_x, A_zz].
    const double cx = Hf[2 * full_dim + 1] * inverse_mass, cy = -Hf[2 * full_dim + 0] * inverse_mass;
    const double Izz = Hf[2 * full_dim + 2] - M * (cx * cx + cy * cy);
    if (!(Izz > 1e-14 * scale)) return fail();
    const double inverse_inertia = 1.0 / Izz;
    for (int j = 0; j < dof; ++j) {
      const double f0 = Hf[0 * full_dim + base_dim + j], f1 = Hf[1 * full_dim + base_dim + j];
      const double w = (Hf[2 * full_dim + base_dim + j] - (cx * f1 - cy * f0)) * inverse_inertia;
      X[0 * dof + j] = f0 * inverse_mass + cy * w;
      X[1 * dof + j] = f1 * inverse_mass - cx * w;
      X[2 * dof + j] = w;
    }
  }
  for (int i = 0; i < dof; ++i)
    for (int j = i; j < dof; ++j) {
      double h = Hf[(base_dim + i) * full_dim + base_dim + j];
      for (int r = 0; r < base_dim; ++r) h -= Hf[r * full_dim + base_dim + i] * X[r * dof + j];
      H_reduced[i * dof + j] = h;
      H_reduced[j * dof + i] = h;
    }
  return true;
}

)" + base_definite_source() + "\n" + R"(// The same closed-form inverse of H_bb for repeated solves H_bb x = (f, n).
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
)";
}

std::string christoffel_source() {
  return R"(// Christoffel symbols of the first kind from the inertia derivatives dH[k] = dH/dq_k (paper 1
// eq. 8, h_imk): c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i), stored at (i * dof + j) * dof + k.
void christoffel_from_derivatives(const double* dH, double* gamma) {
  for (int i = 0; i < dof; ++i)
    for (int j = 0; j < dof; ++j)
      for (int k = 0; k < dof; ++k)
        gamma[(i * dof + j) * dof + k] =
            0.5 * (dH[k * dof * dof + i * dof + j] + dH[j * dof * dof + i * dof + k] - dH[i * dof * dof + j * dof + k]);
}
)";
}

std::string failure_recovery_source() {
  return R"(// Paper 1 eqs. (8)-(11). With the failed joint's torque tau_i = 0, row i of H qdd + h = tau
// (eq. 8) gives qdd_j = -(sum_{m != j} h_im qdd_m + h_i) / h_ij (eq. 9); substituted into the
// rows r != i it leaves H~ zdd + C~ = tau~ (eq. 10) over z = q without q_j (eq. 11):
//   H~_rm = h_rm - h_rj h_im / h_ij,   C~_r = h_r - h_rj h_i / h_ij   (r != i, m != j).
// Singular (zeros written, no division) when |h_ij| < threshold or h_ij is not finite.
Status reduce_failed_joint(int failed, int sacrificed, const double* H, const double* h, double threshold,
                           double* H_reduced, double* C_reduced) {
  const double coupling = H[failed * dof + sacrificed];
  if (!(std::fabs(coupling) >= threshold) || !(std::fabs(coupling) <= 1e300)) {
    for (int k = 0; k < (dof - 1) * (dof - 1); ++k) H_reduced[k] = 0.0;
    for (int k = 0; k < dof - 1; ++k) C_reduced[k] = 0.0;
    return Status::singular;
  }
  int row = 0;
  for (int r = 0; r < dof; ++r) {
    if (r == failed) continue;
    const double ratio = H[r * dof + sacrificed] / coupling;
    int column = 0;
    for (int m = 0; m < dof; ++m) {
      if (m == sacrificed) continue;
      H_reduced[row * (dof - 1) + column] = H[r * dof + m] - ratio * H[failed * dof + m];
      ++column;
    }
    C_reduced[row] = h[r] - ratio * h[failed];
    ++row;
  }
  return Status::ok;
}

// Paper 1 eq. (12): tau~ = C~ + H~ (Kp (z_des - z) - Kd zdot), so that the reduced dynamics (10)
// become zdd = Kp (z_des - z) - Kd zdot. tau gets tau~ in the working rows and 0 at the failed
// joint; all zeros when singular.
Status failure_recovery_law(int failed, int sacrificed, const double* q, const double* qd, const double* H,
                            const double* h, const double* z_des, const double* kp, const double* kd,
                            double threshold, double* tau) {
  double H_reduced[(dof - 1) * (dof - 1)] = {};
  double C_reduced[dof - 1] = {};
  for (int r = 0; r < dof; ++r) tau[r] = 0.0;
  if (reduce_failed_joint(failed, sacrificed, H, h, threshold, H_reduced, C_reduced) != Status::ok)
    return Status::singular;
  double commanded[dof - 1] = {};
  int k = 0;
  for (int m = 0; m < dof; ++m) {
    if (m == sacrificed) continue;
    commanded[k] = kp[k] * (z_des[k] - q[m]) - kd[k] * qd[m];
    ++k;
  }
  int row = 0;
  for (int r = 0; r < dof; ++r) {
    if (r == failed) continue;
    double t = C_reduced[row];
    for (int c = 0; c < dof - 1; ++c) t += H_reduced[row * (dof - 1) + c] * commanded[c];
    tau[r] = t;
    ++row;
  }
  return Status::ok;
}
)";
}

OperationCount ldlt_factor_count(int n) {
  OperationCount c;
  for (int j = 0; j < n; ++j) {
    c.multiplications += 2 * j + (n - 1 - j) * (j + 1);
    c.additions += j + (n - 1 - j) * j;
    c.divisions += 1;
  }
  return c;
}

OperationCount ldlt_solve_count(int n) {
  OperationCount c;
  c.multiplications = static_cast<long>(n) * (n - 1);
  c.additions = static_cast<long>(n) * (n - 1);
  c.divisions = n;
  return c;
}

OperationCount eliminate_base_count(int base_dim, int dof) {
  OperationCount c;
  c.divisions = base_dim == 6 ? 2 : 2;
  if (base_dim == 6) {
    c.multiplications = 3 + 9 + 18 + 3 + 6 + static_cast<long>(dof) * (6 + 9 + 3 + 6);
    c.additions = 6 + 9 + 4 + static_cast<long>(dof) * (9 + 6 + 9);
  } else {
    c.multiplications = 2 + 3 + static_cast<long>(dof) * (3 + 2 + 2);
    c.additions = 2 + static_cast<long>(dof) * (4);
  }
  long pairs = static_cast<long>(dof) * (dof + 1) / 2;
  c.multiplications += pairs * base_dim;
  c.additions += pairs * base_dim;
  return c;
}

OperationCount base_inverse_count(int base_dim) {
  OperationCount c;
  c.divisions = 2;
  c.multiplications = base_dim == 6 ? 3 + 9 + 18 + 3 + 6 : 3 + 2;
  c.additions = base_dim == 6 ? 6 + 9 + 2 : 2;
  return c;
}

OperationCount base_definite_count(int base_dim) {
  OperationCount c;
  c.multiplications = base_dim == 6 ? 4 : 2;
  return c;
}

OperationCount base_solve_count(int base_dim) {
  OperationCount c;
  c.multiplications = base_dim == 6 ? 6 + 9 + 3 + 6 : 5;
  c.additions = base_dim == 6 ? 9 + 6 + 9 : 4;
  return c;
}

OperationCount reduced_inertia_derivative_count(int base_dim, int dof) {
  OperationCount c;
  c.multiplications = static_cast<long>(base_dim) * dof * base_dim;
  c.additions = static_cast<long>(base_dim) * dof * base_dim;
  long pairs = static_cast<long>(dof) * (dof + 1) / 2;
  c.multiplications += pairs * 2 * base_dim;
  c.additions += pairs * 2 * base_dim;
  return c;
}

OperationCount christoffel_from_derivatives_count(int dof) {
  OperationCount c;
  long n3 = static_cast<long>(dof) * dof * dof;
  c.multiplications = n3;
  c.additions = 2 * n3;
  return c;
}

OperationCount coriolis_from_christoffel_count(int dof) { return matrix_vector_count(dof * dof, dof); }

OperationCount failure_recovery_law_count(int dof) {
  OperationCount c;
  long m = dof - 1;
  c.divisions = m;
  c.multiplications = m * m + m + 2 * m + m * m;
  c.additions = m * m + m + 2 * m + m * m;
  return c;
}

OperationCount matrix_vector_count(int rows, int cols) {
  OperationCount c;
  c.multiplications = static_cast<long>(rows) * cols;
  c.additions = static_cast<long>(rows) * cols;
  return c;
}

}  // namespace recoverdyn::codegen
