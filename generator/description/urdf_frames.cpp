#include "generator/description/urdf_frames.hpp"

#include "generator/description/exact_text.hpp"
#include "generator/symbolic/rotation.hpp"

#include <cmath>
#include <optional>

namespace recoverdyn::urdf_chain {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;

namespace {

double to_double(const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double(); }

std::optional<ex> quarter_turn(double angle) {
  double k = std::round(angle / (M_PI / 4));
  if (!std::isfinite(angle) || std::abs(angle - k * (M_PI / 4)) > 1e-9 || std::abs(k) > 8) return std::nullopt;
  return ex(numeric(static_cast<long>(k), 4) * GiNaC::Pi);
}

// ZYX angles (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation given as doubles, accurate to
// rounding at every pitch. Yaw first; then pitch and roll from M = Rz(yaw)^T R = Ry(pitch)
// Rx(roll), whose row 1 is (0, cos roll, -sin roll): whatever rounding yaw carries next to
// pitch = +-pi/2 (where it is ill-conditioned), roll absorbs it and the three angles reproduce
// R. (asin(-R20) would lose half the digits there, 1e-11 rad at 1.5708, and a gimbal-lock
// test on |R20| near 1 snapped pitches up to 1e-6 rad away from +-pi/2.) Where cos(pitch)
// vanishes to rounding, only roll -/+ yaw is defined and yaw = 0 is chosen.
std::array<double, 3> rpy_of(const double r[3][3]) {
  const double yaw = std::hypot(r[0][0], r[1][0]) < 1e-14 ? 0.0 : std::atan2(r[1][0], r[0][0]);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double pitch = std::atan2(-r[2][0], cy * r[0][0] + sy * r[1][0]);
  const double roll = std::atan2(sy * r[0][2] - cy * r[1][2], cy * r[1][1] - sy * r[0][1]);
  return {roll, pitch, yaw};
}

ExactRotation rotation_from_doubles(const double r[3][3]) {
  std::array<double, 3> angles = rpy_of(r);
  ExactRotation out;
  for (int k = 0; k < 3; ++k) {
    if (auto q = quarter_turn(angles[k])) {
      out.rpy[k] = *q;
    } else {
      out.rpy[k] = *exact_decimal_of_double(angles[k]);
      out.exact = false;
    }
  }
  out.rotation = rpy_rotation(out.rpy[0], out.rpy[1], out.rpy[2]);
  if (out.exact) {  // the snapped angles must reproduce the rotation
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (std::abs(to_double(out.rotation(i, j)) - r[i][j]) > 1e-9) out.exact = false;
  }
  return out;
}

}  // namespace

Transform compose(const Transform& a, const Transform& b) {
  Transform t;
  t.rotation = a.rotation.mul(b.rotation);
  t.translation = a.rotation.mul(b.translation).add(a.translation);
  for (unsigned i = 0; i < 3; ++i) {
    t.translation(i, 0) = GiNaC::normal(t.translation(i, 0));
    for (unsigned j = 0; j < 3; ++j) t.rotation(i, j) = GiNaC::normal(t.rotation(i, j));
  }
  return t;
}

ExactRotation rotation_from_quaternion(const urdf::Rotation& q) {
  double x = q.x, y = q.y, z = q.z, w = q.w;
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(n > 0) || !std::isfinite(n)) { x = y = z = 0; w = 1; n = 1; }
  x /= n; y /= n; z /= n; w /= n;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  return rotation_from_doubles(r);
}

ExactRotation rotation_from_exact(const matrix& rotation) {
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = to_double(rotation(i, j));
  ExactRotation out = rotation_from_doubles(r);
  if (out.exact) {
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        if (!GiNaC::normal(out.rotation(i, j) - rotation(i, j)).is_zero()) out.exact = false;
  }
  if (!out.exact) out.rotation = rotation;
  return out;
}

void MassProperties::add(const ex& m, const matrix& com, const matrix& inertia_cm) {
  any = true;
  mass += m;
  ex c2 = com(0, 0) * com(0, 0) + com(1, 0) * com(1, 0) + com(2, 0) * com(2, 0);
  for (unsigned i = 0; i < 3; ++i) {
    first_moment(i, 0) += m * com(i, 0);
    for (unsigned j = 0; j < 3; ++j)
      inertia_at_origin(i, j) += inertia_cm(i, j) + m * ((i == j ? c2 : ex(0)) - com(i, 0) * com(j, 0));
  }
}

matrix MassProperties::com() const {
  matrix c(3, 1);
  if (!mass.is_zero())
    for (unsigned i = 0; i < 3; ++i) c(i, 0) = GiNaC::normal(first_moment(i, 0) / mass);
  return c;
}

matrix MassProperties::inertia_about_com() const {
  matrix c = com();
  ex c2 = c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0) + c(2, 0) * c(2, 0);
  matrix out(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      out(i, j) = GiNaC::normal(inertia_at_origin(i, j) - mass * ((i == j ? c2 : ex(0)) - c(i, 0) * c(j, 0)));
  return out;
}

}  // namespace recoverdyn::urdf_chain
