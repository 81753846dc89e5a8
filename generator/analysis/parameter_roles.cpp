#include "generator/analysis/parameter_roles.hpp"

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {
const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }
const char* inertia_name(int k) {
  static const char* names[] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
  return names[k];
}
void note(std::map<std::string, ParameterRole>& roles, const Parameter& p, ParameterRole role) {
  if (p.symbol && !roles.count(*p.symbol)) roles[*p.symbol] = std::move(role);
}
void note_symbols_in(std::map<std::string, ParameterRole>& roles, const RobotDescription& robot, const ex& e,
                     const ParameterRole& role) {
  for (const auto& [name, sym] : robot.symbols)
    if (e.has(sym) && !roles.count(name)) roles[name] = role;
}
}  // namespace

std::map<std::string, ParameterRole> parameter_roles(const RobotDescription& robot) {
  std::map<std::string, ParameterRole> roles;
  const bool planar = robot.geometry == Geometry::planar;
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    const LinkDescription& link = robot.links[k];
    const InertialData& in = link.inertial;
    note(roles, in.mass, {ParameterKind::mass, link.name, link.joint_name, "mass of " + link.name});
    for (int a = 0; a < 3; ++a)
      note(roles, in.com[a],
           {ParameterKind::cm_offset, link.name, link.joint_name,
            planar ? "distance from joint " + link.joint_name + " to the CM of " + link.name
                   : std::string("CM offset of ") + link.name + " along its frame's " + axis_name(a) + " axis"});
    for (int i = 0; i < 6; ++i)
      note(roles, in.inertia[i],
           {i < 3 ? ParameterKind::inertia : ParameterKind::inertia_product, link.name, link.joint_name,
            std::string(i < 3 ? "moment of inertia " : "product of inertia ") + (planar ? "" : inertia_name(i)) +
                (planar ? "" : " ") + "of " + link.name});
  }
  const InertialData& base = robot.base.inertial;
  note(roles, base.mass, {ParameterKind::mass, "base", "", "mass of the spacecraft"});
  for (int i = 0; i < 6; ++i)
    note(roles, base.inertia[i],
         {i < 3 ? ParameterKind::inertia : ParameterKind::inertia_product, "base", "", "inertia of the spacecraft"});
  for (int a = 0; a < 3; ++a)
    note_symbols_in(roles, robot, robot.mount.xyz[a].expr,
                    {ParameterKind::joint_offset, "base", robot.links.front().joint_name,
                     "distance from the spacecraft CM to joint " + robot.links.front().joint_name});
  for (std::size_t k = 1; k < robot.links.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      const LinkDescription& prev = robot.links[k - 1];
      note_symbols_in(roles, robot, robot.links[k].placement.xyz[a].expr,
                      {ParameterKind::joint_offset, prev.name, robot.links[k].joint_name,
                       planar ? "distance from the CM of " + prev.name + " to joint " + robot.links[k].joint_name
                              : "placement of joint " + robot.links[k].joint_name + " on " + prev.name});
    }
  return roles;
}

std::string reading_of_zero(const ParameterRole& role, const RobotDescription& robot) {
  const bool planar = robot.geometry == Geometry::planar;
  switch (role.kind) {
    case ParameterKind::mass:
      return "degenerate: " + role.body + " massless";
    case ParameterKind::inertia:
      return "degenerate: vanishing " + role.what;
    case ParameterKind::inertia_product:
      return role.what + " vanishes (principal axes aligned with the frame)";
    case ParameterKind::cm_offset:
      return planar ? role.body + "'s CM lies on joint " + role.joint + "'s axis (achievable with a counterweight)"
                    : role.what + " vanishes (e.g. with a counterweight)";
    case ParameterKind::joint_offset:
      return planar ? "joint " + role.joint + " sits at the CM of " + role.body : role.what + " vanishes";
    case ParameterKind::other:
      break;
  }
  return "";
}

}  // namespace recoverdyn::analysis
