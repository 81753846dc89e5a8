// L D L^T factorization of a symmetric n x n matrix A (row-major, lower triangle read), in place:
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
