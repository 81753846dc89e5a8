// Christoffel symbols of the first kind from the inertia derivatives dH[k] = dH/dq_k (paper 1
// eq. 8, h_imk): c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i), stored at (i * dof + j) * dof + k.
void christoffel_from_derivatives(const double* dH, double* gamma) {
  for (int i = 0; i < dof; ++i)
    for (int j = 0; j < dof; ++j)
      for (int k = 0; k < dof; ++k)
        gamma[(i * dof + j) * dof + k] =
            0.5 * (dH[k * dof * dof + i * dof + j] + dH[j * dof * dof + i * dof + k] - dH[i * dof * dof + j * dof + k]);
}
