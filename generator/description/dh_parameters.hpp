// Denavit-Hartenberg tables -> this project's joint placements (xyz, rpy, then motion about /
// along z of the joint frame, see robot_description.hpp).
//
// Two conventions:
//  * standard (Denavit & Hartenberg 1955, e.g. Spong): frame i is fixed to link i at joint i+1,
//      T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
//    the joint variable (theta_i or d_i) comes first, about / along z_{i-1}. The project's link
//    frame L_i = D_{i-1} Rz(theta_i) sits on joint i's axis, so D_i = L_i E_i with the constant
//    E_i = Tz(d_i) Tx(a_i) Rx(alpha_i), and joint i's placement in L_{i-1} is E_{i-1} Rz(theta0_i)
//    (E_0 = identity: D_0 is the parent frame of joint 1). Inertial data and the end-effector
//    point of a standard table are written in the DH frame D_i and moved to L_i here.
//  * modified (Khalil & Kleinfinger 1986): frame j sits on joint j's axis,
//      T_{j-1,j} = Rx(alpha_j) Tx(d_j) Rz(theta_j) Tz(r_j),
//    i.e. xyz = (d_j, -r_j sin alpha_j, r_j cos alpha_j), rotation Rx(alpha_j) Rz(theta0_j), then
//    the joint turns theta about (or slides r along) z. Link frames are the DH frames.
// theta0 / r0 / d0 denote the constant part of the joint variable's column (an offset).
#pragma once

#include "generator/description/robot_description.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace recoverdyn {

enum class DhConvention { standard, modified };

// One row of a DH table. `along_x` is a (standard) or d (modified); `along_z` is d (standard) or
// r (modified); for a prismatic joint along_z is the constant offset added to q, for a revolute
// joint `theta` is the constant offset added to q. Angles must be numbers (not symbols).
struct DhRow {
  JointType type = JointType::revolute;
  Parameter alpha;
  Parameter along_x;
  Parameter theta;
  Parameter along_z;
};

// An exact DH angle as the model's rotations take it: rationals and multiples of pi/4 stay;
// other multiples of pi (pi/3) become a rational within 1e-16 rad.
GiNaC::ex dh_angle(const GiNaC::ex& angle);

// The exact rotation Rx(alpha) Rz(theta) of two numeric angles: each factor is an rpy_rotation
// (generator/symbolic/circle_point.hpp: quarter turns exactly, any other angle as a rational
// point of the circle within 1e-12 rad), so the product is exactly orthogonal and within
// 2e-12 rad of the true rotation (the angle of R_exact^T R).
GiNaC::matrix rx_rz_rotation(const GiNaC::ex& alpha, const GiNaC::ex& theta);

// The rotation Rx(alpha) Rz(theta) as roll/pitch/yaw (R = Rz(yaw) Ry(pitch) Rx(roll)): exact when
// the product is a composition of quarter turns (and trivially whenever alpha or theta is 0),
// else 15-decimal rationals of the angles for printing and export (the DH placements then carry
// rx_rz_rotation itself in JointPlacement::rotation).
Vector3P rpy_of_rx_rz(const GiNaC::ex& alpha, const GiNaC::ex& theta);

// Placement of the joint of a modified-DH row in the previous link frame.
JointPlacement modified_dh_placement(const DhRow& row);
// Placement of joint i of a standard table from row i-1 (nullptr for joint 1) and row i.
JointPlacement standard_dh_placement(const DhRow* previous, const DhRow& row);

// The rigid transform E_i = Tz(d_i) Tx(a_i) Rx(alpha_i) of a standard row: D_i = L_i E_i.
struct FrameOffset {
  GiNaC::matrix rotation{3, 3};     // D_i axes in L_i
  GiNaC::matrix translation{3, 1};  // D_i origin in L_i
};
FrameOffset standard_dh_frame_offset(const DhRow& row);

// Moves inertial data written in D_i to L_i: com_L = t + R com_D, I_L = R I_D R^T.
// `defaults` is RobotDescription::default_substitution(), for the new parameters' values.
InertialData inertial_to_link_frame(const InertialData& in_dh_frame, const FrameOffset& offset,
                                    const GiNaC::exmap& defaults);
Vector3P point_to_link_frame(const Vector3P& in_dh_frame, const FrameOffset& offset, const GiNaC::exmap& defaults);

// Khalil's link-origin ("standard inertial") parameters: the inertia tensor about the link frame
// origin [XX, XY, XZ, YY, YZ, ZZ] (matrix entries, XY = -int xy dm), first moments
// [MX, MY, MZ] = M c and mass M. Returns mass, CM c = (MX, MY, MZ)/M and the tensor about the
// CM, I_cm = I_O - M (|c|^2 1 - c c^T) (parallel-axis theorem), as rational expressions of the
// symbols (Parameter::symbol empty, value the default-substituted value).
InertialData inertial_from_link_origin(const std::array<Parameter, 6>& inertia_at_origin,
                                       const Vector3P& first_moments, const Parameter& mass,
                                       const GiNaC::exmap& defaults);

}  // namespace recoverdyn
