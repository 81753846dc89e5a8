// Featherstone's L^T D L factorization of a kinematic tree's joint-space inertia (Rigid Body
// Dynamics Algorithms, sec. 6.5): with the rows numbered parents first (lambda[i] < i), H =
// L^T D L with L unit lower and nonzero only at (k, i) for i an ancestor of k, so there is no
// fill-in and nothing between branches is touched. lambda[k] is row k's parent row (-1 at a
// root). In place: D on the diagonal, L below it. False when a pivot is not positive relative
// to the largest diagonal entry (nothing is divided by such a pivot).
template <int n>
bool tree_ltdl_factor(double* A, const int* lambda) {
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = A[i * n + i] > scale ? A[i * n + i] : scale;
  for (int k = n - 1; k >= 0; --k) {
    const double d = A[k * n + k];
    if (!(d > 1e-14 * scale)) return false;
    const double inverse_pivot = 1.0 / d;
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      const double a = A[k * n + i] * inverse_pivot;
      for (int j = i; j >= 0; j = lambda[j]) A[i * n + j] -= a * A[k * n + j];
      A[k * n + i] = a;
    }
  }
  return true;
}

// Solves (L^T D L) x = b in place (x holds b on entry): L^T y = b from the leaves, y / D, then
// L x = z from the roots.
template <int n>
void tree_ltdl_solve(const double* LD, const int* lambda, double* x) {
  for (int k = n - 1; k >= 0; --k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[i] -= LD[k * n + i] * x[k];
  for (int k = 0; k < n; ++k) x[k] /= LD[k * n + k];
  for (int k = 0; k < n; ++k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[k] -= LD[k * n + i] * x[i];
}
