#include "generator/symbolic/rotation.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace recoverdyn {

using namespace GiNaC;

namespace {

matrix column(const ex& x, const ex& y, const ex& z) { return matrix{{x}, {y}, {z}}; }

// Exact (cos, sin) of an exact angle.
std::pair<ex, ex> exact_cos_sin(const ex& angle) {
  // GiNaC evaluates cos/sin of rational multiples of pi exactly where a closed form exists
  // (quarter turns, pi/3, pi/6, ...); keep those when they come out as algebraic numbers.
  ex q = angle / Pi;
  if (is_a<numeric>(q) && ex_to<numeric>(q).is_rational()) {
    ex c = cos(angle), s = sin(angle);
    if (!c.has(cos(wild())) && !s.has(sin(wild()))) return {c, s};
  }
  if (!is_a<numeric>(angle.evalf())) throw std::invalid_argument("rotation angles must be numbers");
  // Rational point of the unit circle closest to the angle: t = tan(angle/2) as a rational.
  long double a = ex_to<numeric>(angle.evalf()).to_double();
  long double t = std::tan(a / 2);
  const numeric scale("1000000000000000000");
  numeric tq = numeric(static_cast<long>(std::llround(t * 1e9L))) / numeric(1000000000L);
  // refine with a second 1e9 digit group for ~1e-18 precision
  long double residual = (t - static_cast<long double>(std::llround(t * 1e9L)) / 1e9L) * 1e18L;
  tq += numeric(static_cast<long>(std::llround(residual))) / scale;
  numeric d = 1 + tq * tq;
  return {(1 - tq * tq) / d, 2 * tq / d};
}

}  // namespace

matrix axis_rotation(const std::array<ex, 3>& axis, const ex& c, const ex& s) {
  // Rodrigues: R = I + s [a]x + (1 - c) [a]x^2, written out for coordinate axes.
  const ex &x = axis[0], &y = axis[1], &z = axis[2];
  if (x.is_zero() && y.is_zero()) {
    ex sz = z * s;
    return matrix{{c, -sz, 0}, {sz, c, 0}, {0, 0, 1}};
  }
  if (x.is_zero() && z.is_zero()) {
    ex sy = y * s;
    return matrix{{c, 0, sy}, {0, 1, 0}, {-sy, 0, c}};
  }
  if (y.is_zero() && z.is_zero()) {
    ex sx = x * s;
    return matrix{{1, 0, 0}, {0, c, -sx}, {0, sx, c}};
  }
  ex v = 1 - c;
  return matrix{{c + x * x * v, x * y * v - z * s, x * z * v + y * s},
                {y * x * v + z * s, c + y * y * v, y * z * v - x * s},
                {z * x * v - y * s, z * y * v + x * s, c + z * z * v}};
}

matrix skew(const matrix& v) {
  return matrix{{0, -v(2, 0), v(1, 0)}, {v(2, 0), 0, -v(0, 0)}, {-v(1, 0), v(0, 0), 0}};
}

matrix cross(const matrix& a, const matrix& b) {
  return column(a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
                a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0));
}

matrix rpy_rotation(const ex& roll, const ex& pitch, const ex& yaw) {
  auto [cr, sr] = exact_cos_sin(roll);
  auto [cp, sp] = exact_cos_sin(pitch);
  auto [cy, sy] = exact_cos_sin(yaw);
  matrix rx = axis_rotation({1, 0, 0}, cr, sr);
  matrix ry = axis_rotation({0, 1, 0}, cp, sp);
  matrix rz = axis_rotation({0, 0, 1}, cy, sy);
  return rz.mul(ry).mul(rx);
}

}  // namespace recoverdyn
