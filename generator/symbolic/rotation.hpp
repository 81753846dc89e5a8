// Exact 3-D rotations and vector products on GiNaC matrices. They sit below the description
// layer: the readers compose URDF and DH frames with them, the kinematic model builds the chain.
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace recoverdyn {

// Rotation by the angle whose cosine and sine are (c, s) about a unit axis (Rodrigues' formula,
// written out without trigonometric noise for the coordinate axes).
GiNaC::matrix axis_rotation(const std::array<GiNaC::ex, 3>& axis, const GiNaC::ex& c, const GiNaC::ex& s);

// Exact rotation matrix Rz(yaw) Ry(pitch) Rx(roll) of numeric angles. Multiples of pi/2 are
// exact; other angles are replaced by a rational point of the circle with small coefficients
// (circle_point.hpp, |error| <= 1e-12 rad), which keeps the matrix exactly orthogonal. An angle
// that is not a number (a symbol) is a caller's error (std::invalid_argument): descriptions give rotations as numbers.
GiNaC::matrix rpy_rotation(const GiNaC::ex& roll, const GiNaC::ex& pitch, const GiNaC::ex& yaw);

GiNaC::matrix skew(const GiNaC::matrix& v);                           // [v]x, v a 3 x 1 column
GiNaC::matrix cross(const GiNaC::matrix& a, const GiNaC::matrix& b);  // a x b, 3 x 1 columns

}  // namespace recoverdyn
