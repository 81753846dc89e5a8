#include "generator/description/dh_parameters.hpp"

#include "generator/description/exact_text.hpp"
#include "generator/symbolic/rotation.hpp"

#include <cmath>

namespace recoverdyn {

namespace {

using GiNaC::ex;
using GiNaC::matrix;

Parameter constant(const ex& v) { return Parameter{v, std::nullopt, v}; }

// A parameter that is an expression of symbols (symbol empty; value = its default value).
Parameter combined(const ex& value, const ex& expr) {
  if (GiNaC::is_a<GiNaC::numeric>(expr)) return constant(expr);
  return Parameter{value, std::nullopt, expr};
}

bool same_matrix(const matrix& a, const matrix& b) {
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      if (!GiNaC::normal(a(i, j) - b(i, j)).is_zero()) return false;
  return true;
}

double to_double(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

// Nearest multiple of pi/4 when within 1e-12 rad, else nullopt.
std::optional<ex> quarter_turn(double angle) {
  double k = std::round(angle / (M_PI / 4));
  if (std::abs(angle - k * (M_PI / 4)) > 1e-12) return std::nullopt;
  return ex(GiNaC::numeric(static_cast<long>(k), 4) * GiNaC::Pi);
}

// The joint frame's rotation Rx(alpha) Rz(theta0): rpy angles for printing, and the exact
// product of the two circle-point rotations whenever those angles do not give it exactly.
void place_rx_rz(JointPlacement& p, const ex& alpha, const ex& theta) {
  p.rpy = rpy_of_rx_rz(alpha, theta);
  const matrix exact = rx_rz_rotation(alpha, theta);
  if (!same_matrix(placement_rotation(p), exact)) p.rotation = exact;
}

}  // namespace

ex dh_angle(const ex& angle) {
  if (GiNaC::is_a<GiNaC::numeric>(angle)) return angle;
  ex k = GiNaC::normal(angle / (GiNaC::Pi / 4));
  if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) return angle;
  // The shortest decimal of the double (|error| < 1e-16 rad).
  return *exact_decimal_of_double(to_double(angle));
}

Vector3P rpy_of_rx_rz(const ex& alpha, const ex& theta) {
  if (theta.is_zero()) return {constant(alpha), constant(0), constant(0)};
  if (alpha.is_zero()) return {constant(0), constant(0), constant(theta)};
  matrix target = rx_rz_rotation(alpha, theta);
  // ZYX angles of the target: pitch = atan2(-R20, |(R00, R10)|) (accurate also near +-pi/2,
  // where asin(R20) loses half the digits), roll = atan2(R21, R22), yaw = atan2(R10, R00).
  const double r00 = to_double(target(0, 0)), r10 = to_double(target(1, 0)), r20 = to_double(target(2, 0));
  double roll, pitch = std::atan2(-r20, std::hypot(r00, r10)), yaw;
  if (std::hypot(r00, r10) < 1e-15) {  // gimbal lock: only roll -/+ yaw is defined
    yaw = 0;
    roll = std::atan2(-to_double(target(1, 2)), to_double(target(1, 1)));
  } else {
    roll = std::atan2(to_double(target(2, 1)), to_double(target(2, 2)));
    yaw = std::atan2(r10, r00);
  }
  auto r = quarter_turn(roll), p = quarter_turn(pitch), y = quarter_turn(yaw);
  if (r && p && y && same_matrix(rpy_rotation(*r, *p, *y), target)) return {constant(*r), constant(*p), constant(*y)};
  // Not a composition of quarter turns: the angles as 15-decimal rationals, for printing and
  // export only (the placement keeps the exact rotation, place_rx_rz).
  auto decimal = [](double v) { return constant(GiNaC::numeric(static_cast<long>(std::llround(v * 1e15)), 1000000000000000L)); };
  return {decimal(roll), decimal(pitch), decimal(yaw)};
}

matrix rx_rz_rotation(const ex& alpha, const ex& theta) {
  return rpy_rotation(alpha, 0, 0).mul(rpy_rotation(0, 0, theta));
}

JointPlacement modified_dh_placement(const DhRow& row) {
  matrix rx = rpy_rotation(row.alpha.expr, 0, 0);
  ex sin_alpha = rx(2, 1), cos_alpha = rx(1, 1);
  JointPlacement p;
  // A component that is the length itself (factor 1) keeps its design symbol.
  auto scaled = [&](const ex& factor) {
    if (factor == 1) return row.along_z;
    return combined(row.along_z.value * factor, row.along_z.expr * factor);
  };
  p.xyz = {row.along_x, scaled(-sin_alpha), scaled(cos_alpha)};
  place_rx_rz(p, row.alpha.expr, row.theta.expr);
  p.axis = {0, 0, 1};
  return p;
}

JointPlacement standard_dh_placement(const DhRow* previous, const DhRow& row) {
  JointPlacement p;
  p.axis = {0, 0, 1};
  if (!previous) {
    p.xyz = {constant(0), constant(0), constant(0)};
    place_rx_rz(p, 0, row.theta.expr);
    return p;
  }
  // E_{i-1} = Tz(d) Tx(a) Rx(alpha): translation (a, 0, d), rotation Rx(alpha); then Rz(theta0_i).
  p.xyz = {previous->along_x, constant(0), previous->along_z};
  place_rx_rz(p, previous->alpha.expr, row.theta.expr);
  return p;
}

FrameOffset standard_dh_frame_offset(const DhRow& row) {
  FrameOffset f;
  f.rotation = rpy_rotation(row.alpha.expr, 0, 0);
  f.translation = matrix{{row.along_x.expr}, {0}, {row.along_z.expr}};
  return f;
}

Vector3P point_to_link_frame(const Vector3P& in_dh_frame, const FrameOffset& offset, const GiNaC::exmap& defaults) {
  Vector3P out;
  matrix p{{in_dh_frame[0].expr}, {in_dh_frame[1].expr}, {in_dh_frame[2].expr}};
  matrix moved = offset.rotation.mul(p).add(offset.translation);
  for (unsigned i = 0; i < 3; ++i) {
    ex e = GiNaC::normal(moved(i, 0));
    out[i] = combined(GiNaC::normal(e.subs(defaults)), e);
  }
  return out;
}

InertialData inertial_to_link_frame(const InertialData& in, const FrameOffset& offset, const GiNaC::exmap& defaults) {
  InertialData out;
  out.mass = in.mass;
  out.com = point_to_link_frame(in.com, offset, defaults);
  const auto& t = in.inertia;  // [ixx, iyy, izz, ixy, ixz, iyz]
  matrix ie{{t[0].expr, t[3].expr, t[4].expr}, {t[3].expr, t[1].expr, t[5].expr}, {t[4].expr, t[5].expr, t[2].expr}};
  matrix rt = offset.rotation.transpose();
  matrix le = offset.rotation.mul(ie).mul(rt);
  const unsigned index[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 6; ++k) {
    auto [i, j] = index[k];
    ex e = GiNaC::normal(le(i, j));
    out.inertia[k] = combined(GiNaC::normal(e.subs(defaults)), e);
  }
  return out;
}

InertialData inertial_from_link_origin(const std::array<Parameter, 6>& at_origin, const Vector3P& first_moments,
                                       const Parameter& mass, const GiNaC::exmap& defaults) {
  // at_origin = [XX, XY, XZ, YY, YZ, ZZ] (Khalil's order).
  InertialData out;
  out.mass = mass;
  ex m = mass.expr;
  ex c[3];
  for (int i = 0; i < 3; ++i) c[i] = GiNaC::normal(first_moments[i].expr / m);
  ex c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  auto value_of = [&](const ex& e) { return GiNaC::normal(e.subs(defaults)); };
  for (int i = 0; i < 3; ++i) out.com[i] = combined(value_of(c[i]), c[i]);
  // I_cm(i, j) = I_O(i, j) - M (|c|^2 delta_ij - c_i c_j)
  auto shifted = [&](const Parameter& io, int i, int j) {
    ex e = GiNaC::normal(io.expr - m * ((i == j ? c2 : ex(0)) - c[i] * c[j]));
    return combined(value_of(e), e);
  };
  const auto& XX = at_origin[0];
  const auto& XY = at_origin[1];
  const auto& XZ = at_origin[2];
  const auto& YY = at_origin[3];
  const auto& YZ = at_origin[4];
  const auto& ZZ = at_origin[5];
  out.inertia = {shifted(XX, 0, 0), shifted(YY, 1, 1), shifted(ZZ, 2, 2),
                 shifted(XY, 0, 1), shifted(XZ, 0, 2), shifted(YZ, 1, 2)};
  return out;
}

}  // namespace recoverdyn
