// Exact frames of a URDF: rigid transforms composed exactly, URDF rotations (quaternions of
// doubles) as exact rotations with rpy angles, and the mass properties of merged bodies
// (urdf_chain.hpp).
#pragma once

#include "generator/description/urdf_chain.hpp"

#include <urdf_model/pose.h>

namespace recoverdyn::urdf_chain {

// a then b: x_a = a.rotation (b.rotation x + b.translation) + a.translation, entries normalized.
Transform compose(const Transform& a, const Transform& b);

// A URDF rotation: quarter turns exactly (within 1e-9 rad of a multiple of pi/4 and
// reproducing the rotation), else the rpy angles as shortest decimals of doubles and the
// rotation of their circle points (generator/symbolic/rotation.hpp).
ExactRotation rotation_from_quaternion(const urdf::Rotation& q);

// rpy of an exact rotation (a product of URDF rotations): exact when it is a composition of
// quarter turns, checked exactly; otherwise the rotation itself is kept, the angles for printing.
ExactRotation rotation_from_exact(const GiNaC::matrix& rotation);

}  // namespace recoverdyn::urdf_chain
