// Christoffel symbols of the first kind, c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i),
// the Coriolis matrix C_ij = sum_k c_ijk qdot_k (so that Hdot - 2C is skew-symmetric) and the
// velocity-product vector C qdot (paper 1 eq. 1 and 8, where h_imk are these c_imk).
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace recoverdyn {

struct VelocityTerms {
  // christoffel[i][j][k]; symmetric in j, k.
  std::vector<std::vector<std::vector<GiNaC::ex>>> christoffel;
  GiNaC::matrix coriolis;  // n x n
  GiNaC::matrix bias;      // n x 1, C(q, qdot) qdot
  std::vector<GiNaC::matrix> inertia_derivative;  // dH/dq_k for each coordinate
};

// `coordinates` index the rows/columns of H; a coordinate on which nothing depends (a base
// translation) simply has zero derivatives.
VelocityTerms velocity_terms(const GiNaC::matrix& H, const std::vector<Coordinate>& coordinates);

}  // namespace recoverdyn
