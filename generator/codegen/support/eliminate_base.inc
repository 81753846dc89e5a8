// Momentum elimination of the free-floating base (paper 1 eqs. A2-A4, zero momentum): the base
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

