// Exact cosine and sine of a numeric angle, as a point of the unit circle with small rational
// coordinates, so that every rotation built from them is exactly orthogonal and its
// coefficients stay short (docs/description_format.md, "Angles and exact rotations").
#pragma once

#include <ginac/ginac.h>

#include <utility>

namespace recoverdyn {

// Largest difference between an angle and the angle of its circle point, in radians.
constexpr double circle_point_angle_error = 1e-12;

// (cos a, sin a) for an exact numeric angle a (a rational, or a rational multiple of pi):
// multiples of pi/2 exactly (0, 1, -1); any other angle as the rational point
// ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2)) of the remainder r = a - k pi/2 (|r| <= pi/4), turned
// by the k quarter turns, where t is the first continued-fraction convergent of tan(r / 2)
// within 5e-13 of it, so |angle error| <= circle_point_angle_error. Throws std::invalid_argument
// for an angle that is not a number (a symbol).
std::pair<GiNaC::ex, GiNaC::ex> circle_point(const GiNaC::ex& angle);

}  // namespace recoverdyn
