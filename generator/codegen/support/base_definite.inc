// H_bb positive definite numerically, from the closed-form elimination's by-products (see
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
