// Exact canonical forms for the expressions recoverdyn derives: polynomials in c_j, s_j
// (and prismatic q_j, rates, design symbols) reduced modulo s_j^2 + c_j^2 - 1, and rational
// functions of those as numerator/denominator after GiNaC's normal(). The reduction
// s_j^2 -> 1 - c_j^2 is a Groebner basis of the (prime) ideal of the torus, so the reduced
// numerator is zero exactly when the expression vanishes identically on every configuration.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace recoverdyn {

class TrigCanonicalizer {
 public:
  explicit TrigCanonicalizer(const std::vector<Coordinate>& coordinates);

  // Reduced, expanded polynomial form (requires a polynomial input: no division by c, s).
  GiNaC::ex reduce_polynomial(const GiNaC::ex& polynomial) const;
  // Canonical rational form: reduced numerator / reduced denominator (normal()ized).
  GiNaC::ex canonical(const GiNaC::ex& e) const;
  // Exact zero test through the canonical form.
  bool is_zero(const GiNaC::ex& e) const;
  // Numerator of the canonical form (zero set of e, where the denominator is nonzero).
  GiNaC::ex canonical_numerator(const GiNaC::ex& e) const;
  // Same with the GiNaC sin/cos functions of the q symbols, for display.
  GiNaC::ex to_trig_functions(const GiNaC::ex& e) const;

 private:
  std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> pairs_;  // (c, s)
  GiNaC::exmap to_functions_;
};

}  // namespace recoverdyn
