// The description in doubles for the reference dynamics (reference_dynamics.hpp): every
// parameter at its symbol default or an override, rotations of rpy angles in doubles (no exact
// snapping), the parent array and the branches' mounts of a tree, the named end effectors.
#include "tests/support/reference_dynamics.hpp"

#include <Eigen/Geometry>

#include <stdexcept>

namespace recoverdyn::reference {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

class ParameterValues {
 public:
  ParameterValues(const RobotDescription& robot, const std::map<std::string, double>& overrides) {
    for (const auto& [name, sym] : robot.symbols) {
      auto it = overrides.find(name);
      substitution_[sym] = it != overrides.end() ? GiNaC::ex(GiNaC::numeric(it->second)) : robot.symbol_defaults.at(name);
    }
    for (const auto& [name, value] : overrides)
      if (!robot.symbols.count(name)) throw std::invalid_argument("unknown symbol " + name);
  }
  double operator()(const GiNaC::ex& e) const {
    GiNaC::ex v = GiNaC::evalf(e.subs(substitution_));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::invalid_argument("parameter does not evaluate to a number");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  }
  double operator()(const Parameter& p) const { return (*this)(p.expr); }
  Vector3d operator()(const Vector3P& v) const { return Vector3d((*this)(v[0]), (*this)(v[1]), (*this)(v[2])); }

 private:
  GiNaC::exmap substitution_;
};

// URDF convention R = Rz(yaw) Ry(pitch) Rx(roll), in doubles (no exact snapping).
Matrix3d rpy(const Vector3d& a) {
  return (Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

NumericBody body(const InertialData& in, const ParameterValues& value, bool planar) {
  NumericBody b;
  b.mass = value(in.mass);
  b.com = value(in.com);
  if (planar) {
    b.inertia(2, 2) = value(in.inertia[2]);  // planar bodies only have izz
  } else {
    // [ixx, iyy, izz, ixy, ixz, iyz]
    double ixx = value(in.inertia[0]), iyy = value(in.inertia[1]), izz = value(in.inertia[2]);
    double ixy = value(in.inertia[3]), ixz = value(in.inertia[4]), iyz = value(in.inertia[5]);
    b.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  }
  return b;
}

}  // namespace

NumericRobot numeric_robot(const RobotDescription& robot, const std::map<std::string, double>& overrides) {
  ParameterValues value(robot, overrides);
  NumericRobot r;
  r.planar = robot.geometry == Geometry::planar;
  r.mode = robot.base.mode;
  if (r.mode != BaseMode::fixed) {
    r.base = body(robot.base.inertial, value, r.planar);
    r.base.com.setZero();  // the base frame origin is the base CM by convention
  }
  r.mount_xyz = value(robot.mount.xyz);
  r.mount_rotation = rpy(value(robot.mount.rpy));
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    const LinkDescription& link = robot.links[k];
    NumericJoint j;
    j.parent = robot.parent(k);
    if (link.mount) j.mount = NumericMount{value(link.mount->xyz), rpy(value(link.mount->rpy))};
    j.xyz = value(link.placement.xyz);
    j.rotation = rpy(value(link.placement.rpy));
    j.axis = Vector3d(value(link.placement.axis[0]), value(link.placement.axis[1]), value(link.placement.axis[2]));
    j.revolute = link.joint_type == JointType::revolute;
    r.joints.push_back(j);
    r.links.push_back(body(link.inertial, value, r.planar));
  }
  if (robot.gravity) r.gravity = value(*robot.gravity);
  r.tip = value(robot.tip);
  r.tip_link = robot.tip_link;
  for (const auto& e : robot.end_effectors)
    r.end_effectors.push_back(NumericRobot::Point{e.name, static_cast<std::size_t>(e.link), value(e.xyz)});
  return r;
}

}  // namespace recoverdyn::reference
