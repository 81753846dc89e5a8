// Probabilistic-but-exact identity testing for expressions too large to canonicalise:
// evaluate in exact rationals at random rational points of the torus
// (c = (1-t^2)/(1+t^2), s = 2t/(1+t^2)). A nonzero value is a certificate that the expression
// is not identically zero; k zero values leave an error probability below (D/|S|)^k
// (Schwartz-Zippel, D the degree of the cleared numerator, |S| ~ 2^31 the sample range).
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <vector>

namespace recoverdyn {

struct TorusIdentityResult {
  bool identically_zero = true;  // false: certified nonzero
  int points = 0;                // points evaluated
  std::vector<bool> nonzero;     // per expression: certified nonzero
  std::string method() const;
};

// `symbols_to_sample`: extra free symbols (rates, design parameters) drawn at random too.
TorusIdentityResult torus_identity_test(const std::vector<GiNaC::ex>& expressions,
                                        const std::vector<Coordinate>& coordinates,
                                        const std::vector<GiNaC::symbol>& symbols_to_sample,
                                        int points = 8, std::uint64_t seed = 0x5eed);

}  // namespace recoverdyn
