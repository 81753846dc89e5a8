#include "generator/symbolic/circle_point.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// The exact rational value of a finite double.
numeric rational_of(double x) {
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // x = mantissa 2^exponent, 0.5 <= |mantissa| < 1
  numeric m(static_cast<long>(std::ldexp(mantissa, 53)));
  numeric scale = numeric(2).power(numeric(std::abs(exponent - 53)));
  return exponent >= 53 ? m * scale : m / scale;
}

// The first continued-fraction convergent p/q of x with |x - p/q| <= tolerance. Convergents are
// the best approximations for their denominators, so q stays near 1/sqrt(tolerance) for a
// typical x (and below 1/tolerance always).
numeric convergent_within(const numeric& x, const numeric& tolerance) {
  numeric n = x.numer(), d = x.denom();  // x = n/d, d > 0
  numeric p_prev = 0, q_prev = 1, p = 1, q = 0;  // h(-2)/k(-2) and h(-1)/k(-1)
  for (int step = 0; step < 200 && !d.is_zero(); ++step) {
    numeric a = GiNaC::iquo(n, d);
    if (a * d > n) a = a - 1;  // floor for negative n
    numeric p_next = a * p + p_prev, q_next = a * q + q_prev;
    p_prev = p; q_prev = q; p = p_next; q = q_next;
    if (GiNaC::abs(x - p / q) <= tolerance) break;
    numeric r = n - a * d;
    n = d;
    d = r;
  }
  return p / q;
}

}  // namespace

std::pair<ex, ex> circle_point(const ex& angle) {
  ex value = GiNaC::evalf(angle);
  if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_real())
    throw std::invalid_argument("rotation angles must be numbers");
  // Quarter turns k, exactly (GiNaC integer arithmetic), and the remainder r = angle - k pi/2.
  numeric turns = GiNaC::ex_to<numeric>(GiNaC::evalf(2 * angle / GiNaC::Pi));
  double turns_d = turns.to_double();
  // Beyond 1e12 rad a double angle has no digits left below a quarter turn.
  if (!(std::abs(turns_d) <= 1e12)) throw std::invalid_argument("rotation angle out of range (|angle| > 1e12 rad)");
  long k = std::lround(turns_d);
  long quarter = ((k % 4) + 4) % 4;
  ex remainder = angle - numeric(k) * GiNaC::Pi / 2;
  double r = GiNaC::ex_to<numeric>(GiNaC::evalf(remainder)).to_double();
  numeric c = 1, s = 0;
  if (r != 0) {
    long double t = std::tan(static_cast<long double>(r) / 2);
    if (!std::isfinite(static_cast<double>(t))) throw std::invalid_argument("rotation angle out of range");
    // |d angle| = 2 |d t| / (1 + t^2) <= 2 |d t|: a convergent within 5e-13 keeps the angle
    // within 1e-12 (and tan's rounding adds ~1e-19).
    numeric tq = convergent_within(rational_of(static_cast<double>(t)), numeric(1, 2000000000000L));
    numeric den = 1 + tq * tq;
    c = (1 - tq * tq) / den;
    s = 2 * tq / den;
  }
  switch (quarter) {
    case 1: return {-s, c};
    case 2: return {-c, -s};
    case 3: return {s, -c};
    default: return {c, s};
  }
}

}  // namespace recoverdyn
