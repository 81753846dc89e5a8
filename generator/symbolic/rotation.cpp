#include "generator/symbolic/rotation.hpp"

#include "generator/symbolic/circle_point.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace recoverdyn {

using namespace GiNaC;

namespace {

matrix column(const ex& x, const ex& y, const ex& z) { return matrix{{x}, {y}, {z}}; }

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
  auto [cr, sr] = circle_point(roll);
  auto [cp, sp] = circle_point(pitch);
  auto [cy, sy] = circle_point(yaw);
  matrix rx = axis_rotation({1, 0, 0}, cr, sr);
  matrix ry = axis_rotation({0, 1, 0}, cp, sp);
  matrix rz = axis_rotation({0, 0, 1}, cy, sy);
  return rz.mul(ry).mul(rx);
}

}  // namespace recoverdyn
