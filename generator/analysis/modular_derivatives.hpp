// Exact identity testing of expressions AND their first derivatives along the coordinates, in one
// pass over their straight-line program: forward-mode differentiation in the prime field F_p,
// p = 2^61 - 1, at random torus points (as modular_torus.hpp). Each slot carries its value and
// its derivative along every requested coordinate, with dc/dq = -s, ds/dq = c on the torus and
// dq/dq = 1 for a prismatic or translation coordinate; the chain rule of each operation is a
// ring identity, so the carried derivative is the reduction mod p of the exact derivative of the
// rational function at that point. dH/dq_k = 0 identically (paper 1 eq. 16, ignorability) is
// then decided for every k without building any derivative expression: the cost is
// (operations of H) x (coordinates) x (points), where the symbolic route differentiates and
// canonicalises the rational H* of a free-floating base (GCDs, exponential in practice).
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace recoverdyn::analysis {

struct ModularDerivativeResult {
  std::vector<bool> value_nonzero;                    // per expression: certified nonzero
  std::vector<std::vector<bool>> derivative_nonzero;  // [direction][expression]: certified nonzero
  std::vector<int> points;                            // per direction: points it was decided on
  int value_points = 0;                               // points the values were decided on
};

// directions: indices into `coordinates` (quasi-velocities have no coordinate: not allowed).
// Like the existing tests, one point first; only what is still zero everywhere is evaluated at
// `points` points (an identically zero result needs them all, for the Schwartz-Zippel bound).
// nullopt when a constant is not rational (no homomorphism to F_p).
std::optional<ModularDerivativeResult> modular_derivative_test(const std::vector<GiNaC::ex>& expressions,
                                                               const std::vector<Coordinate>& coordinates,
                                                               const std::vector<int>& directions, int points,
                                                               unsigned long long seed = 0x1991);

}  // namespace recoverdyn::analysis
