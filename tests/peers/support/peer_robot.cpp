#include "tests/peers/support/peer_robot.hpp"

#include <ginac/ginac.h>

#include <stdexcept>

namespace recoverdyn::peers {

namespace {

// Exact parameter -> double at the description's symbol defaults.
double value(const Parameter& p, const GiNaC::exmap& defaults) {
  GiNaC::ex v = p.expr.subs(defaults).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::invalid_argument("parameter does not evaluate to a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

double value(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

Eigen::Vector3d vector3(const Vector3P& v, const GiNaC::exmap& defaults) {
  return {value(v[0], defaults), value(v[1], defaults), value(v[2], defaults)};
}

Eigen::Isometry3d transform(const JointPlacement& p, const GiNaC::exmap& defaults) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = vector3(p.xyz, defaults);
  // The angles as the description gives them (a composed URDF origin or a DH row carries its
  // exact rotation besides, and its angles within 1e-15 rad of it): the peer is built from the
  // file's numbers, so the agreement also bounds recoverdyn's exact circle-point rotations.
  t.linear() = rpy_matrix(value(p.rpy[0], defaults), value(p.rpy[1], defaults), value(p.rpy[2], defaults));
  return t;
}

PeerBody body(const InertialData& in, bool planar, const GiNaC::exmap& defaults) {
  PeerBody b;
  b.mass = value(in.mass, defaults);
  b.com = vector3(in.com, defaults);
  double i[6];
  for (int k = 0; k < 6; ++k) i[k] = value(in.inertia[k], defaults);
  if (planar) {
    i[0] = i[1] = planar_inplane_inertia_fraction * i[2];
    i[3] = i[4] = i[5] = 0;
  }
  // [ixx, iyy, izz, ixy, ixz, iyz]
  b.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  return b;
}

}  // namespace

Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

PeerRobot peer_robot_from_description(const RobotDescription& robot) {
  const GiNaC::exmap defaults = robot.default_substitution();
  PeerRobot r;
  r.name = robot.name;
  r.base_mode = robot.base.mode;
  r.planar = robot.geometry == Geometry::planar;
  if (r.moving_base()) {
    r.base = body(robot.base.inertial, r.planar, defaults);
    if (!r.base.com.isZero()) throw std::invalid_argument("peer models put the base frame origin at the base CM");
  }
  if (robot.gravity) r.gravity = vector3(*robot.gravity, defaults);
  const Eigen::Isometry3d mount = transform(robot.mount, defaults);
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    const LinkDescription& link = robot.links[k];
    // Flexible joints (paper 2: motor rotors and joint springs) have no counterpart in these
    // rigid peer models; refuse rather than compare a different system.
    if (link.motor)
      throw std::invalid_argument("peer models: link '" + link.name + "' has a flexible-joint motor; only rigid chains are built");
    PeerLink p;
    p.body_name = link.name;
    p.joint_name = link.joint_name;
    p.parent = robot.parent(k);
    p.placement = transform(link.placement, defaults);
    if (*p.parent < 0) p.placement = (link.mount ? transform(*link.mount, defaults) : mount) * p.placement;
    p.axis = {value(link.placement.axis[0]), value(link.placement.axis[1]), value(link.placement.axis[2])};
    p.prismatic = link.joint_type == JointType::prismatic;
    p.body = body(link.inertial, r.planar, defaults);
    r.links.push_back(p);
  }
  return r;
}

}  // namespace recoverdyn::peers
