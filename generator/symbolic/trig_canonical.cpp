#include "generator/symbolic/trig_canonical.hpp"

namespace recoverdyn {

using namespace GiNaC;

TrigCanonicalizer::TrigCanonicalizer(const std::vector<Coordinate>& coordinates) {
  for (const auto& c : coordinates) {
    if (!c.trigonometric()) continue;
    pairs_.emplace_back(c.c, c.s);
    to_functions_[c.c] = cos(c.q);
    to_functions_[c.s] = sin(c.q);
  }
}

ex TrigCanonicalizer::reduce_polynomial(const ex& polynomial) const {
  ex p = polynomial.expand();
  for (const auto& [c, s] : pairs_) {
    int degree = p.degree(s);
    if (degree < 2) continue;
    ex reduced = 0;
    ex one_minus_c2 = 1 - c * c;
    for (int k = 0; k <= degree; ++k) {
      ex coefficient = p.coeff(s, k);
      if (coefficient.is_zero()) continue;
      reduced += coefficient * pow(s, k % 2) * pow(one_minus_c2, k / 2);
    }
    p = reduced.expand();
  }
  return p;
}

ex TrigCanonicalizer::canonical(const ex& e) const {
  ex nd = e.normal().numer_denom();
  ex num = reduce_polynomial(nd.op(0));
  if (num.is_zero()) return 0;
  ex den = reduce_polynomial(nd.op(1));
  return (num / den).normal();
}

ex TrigCanonicalizer::canonical_numerator(const ex& e) const {
  ex nd = e.normal().numer_denom();
  return reduce_polynomial(nd.op(0));
}

bool TrigCanonicalizer::is_zero(const ex& e) const { return canonical_numerator(e).is_zero(); }

ex TrigCanonicalizer::to_trig_functions(const ex& e) const { return e.subs(to_functions_); }

}  // namespace recoverdyn
