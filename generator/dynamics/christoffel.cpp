#include "generator/dynamics/christoffel.hpp"

namespace recoverdyn {

using namespace GiNaC;

VelocityTerms velocity_terms(const matrix& H, const std::vector<Coordinate>& coordinates) {
  const unsigned n = H.rows();
  VelocityTerms t;
  t.inertia_derivative.reserve(n);
  for (unsigned k = 0; k < n; ++k) {
    CoordinateDifferentiator d(coordinates[k]);
    matrix dH(n, n);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = i; j < n; ++j) {
        ex v = d(H(i, j));
        dH(i, j) = v;
        dH(j, i) = v;
      }
    t.inertia_derivative.push_back(dH);
  }
  t.christoffel.assign(n, std::vector<std::vector<ex>>(n, std::vector<ex>(n, ex(0))));
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j)
      for (unsigned k = j; k < n; ++k) {
        ex c = (t.inertia_derivative[k](i, j) + t.inertia_derivative[j](i, k) - t.inertia_derivative[i](j, k)) / 2;
        t.christoffel[i][j][k] = c;
        t.christoffel[i][k][j] = c;
      }
  t.coriolis = matrix(n, n);
  t.bias = matrix(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    ex b = 0;
    for (unsigned j = 0; j < n; ++j) {
      ex cij = 0;
      for (unsigned k = 0; k < n; ++k) cij += t.christoffel[i][j][k] * coordinates[k].qd;
      t.coriolis(i, j) = cij;
    }
    // sum_jk c_ijk qd_j qd_k, using the j,k symmetry (diagonal once, off-diagonal twice)
    for (unsigned j = 0; j < n; ++j) {
      b += t.christoffel[i][j][j] * coordinates[j].qd * coordinates[j].qd;
      for (unsigned k = j + 1; k < n; ++k) b += 2 * t.christoffel[i][j][k] * coordinates[j].qd * coordinates[k].qd;
    }
    t.bias(i, 0) = b;
  }
  return t;
}

}  // namespace recoverdyn
