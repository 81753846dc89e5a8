// Paper 1 eqs. (8)-(11). With the failed joint's torque tau_i = 0, row i of H qdd + h = tau
// (eq. 8) gives qdd_j = -(sum_{m != j} h_im qdd_m + h_i) / h_ij (eq. 9); substituted into the
// rows r != i it leaves H~ zdd + C~ = tau~ (eq. 10) over z = q without q_j (eq. 11):
//   H~_rm = h_rm - h_rj h_im / h_ij,   C~_r = h_r - h_rj h_i / h_ij   (r != i, m != j).
// Singular (zeros written, no division) when |h_ij| < threshold sqrt(|h_ii h_jj|) or h_ij is not
// finite: the coupling relative to the diagonal it couples (dimensionless, so one threshold fits
// any units and any robot; the runtime's RecoveryController applies the same test).
Status reduce_failed_joint(int failed, int sacrificed, const double* H, const double* h, double threshold,
                           double* H_reduced, double* C_reduced) {
  const double coupling = H[failed * dof + sacrificed];
  const double scale = std::sqrt(std::fabs(H[failed * dof + failed] * H[sacrificed * dof + sacrificed]));
  if (!(std::fabs(coupling) >= threshold * scale) || !(std::fabs(coupling) <= 1e300)) {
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
