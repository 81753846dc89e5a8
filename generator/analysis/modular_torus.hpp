// Identity testing by exact evaluation in the prime field F_p, p = 2^61 - 1, at random points of
// the torus c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2) (which satisfy c^2 + s^2 = 1 in F_p too).
// Reduction mod p is a ring homomorphism on the rationals with denominators prime to p, so an
// expression identically zero on the torus over Q evaluates to 0 at every F_p torus point where
// its divisions are defined: a nonzero value certifies "not identically zero". k zero values
// leave an error probability below (D/p)^k (Schwartz-Zippel, D the degree). Exact integer
// arithmetic of fixed size - unlike rational evaluation, whose numbers grow along deep chains
// (spatial free-floating models) - so it stays fast. Used where canonical forms are too large.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace recoverdyn::analysis {

struct ModularTorusResult {
  std::vector<bool> nonzero;  // per expression: certified nonzero
  int points = 0;
};

// nullopt when a constant of the expressions is not rational (then no homomorphism to F_p).
std::optional<ModularTorusResult> modular_torus_test(const std::vector<GiNaC::ex>& expressions,
                                                     const std::vector<Coordinate>& coordinates,
                                                     const std::vector<GiNaC::symbol>& parameters, int points,
                                                     unsigned long long seed = 0x1991);

}  // namespace recoverdyn::analysis
