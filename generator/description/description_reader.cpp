// The YAML description reader's document and chain: the top level (robot, geometry, base, mount,
// DH convention, end effector, gravity) and the list of links with their joints and inertial
// data. The fields it reads with are description_fields.cpp; the optional sections
// description_link_data.cpp.
#include "generator/description/description_reader.hpp"
#include "generator/description/description_yaml_reader.hpp"

#include <set>

namespace recoverdyn {

namespace description_reading {

void Reader::read_links(const YAML::Node& links) {
  bool planar = robot_.geometry == Geometry::planar;
  if (!links.IsDefined() || links.IsNull()) fail_line(0, "links", "missing required field 'links'");
  if (!links.IsSequence()) fail(links, "links", "expected a list of links");
  if (links.size() == 0) fail(links, "links", "the chain has no links (zero-length chain)");
  links_node_ = links;
  std::set<std::string> names;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const YAML::Node& node = links[i];
    std::string f = "links[" + std::to_string(i) + "]";
    LinkDescription link;
    link.line = line_of(node);
    if (planar) {
      for (const char* key : {"mass", "com", "inertia"})
        if (node[key].IsDefined())
          fail(node[key], f + "." + key, std::string("3-D data in a planar description (planar links use l, r, m, I; '") + key + "' belongs to geometry: spatial)");
      if (node["I"].IsSequence())
        fail(node["I"], f + ".I", "3-D data in a planar description: I is the scalar inertia about the z axis");
      check_keys(node, f, {"name", "joint", "l", "r", "m", "I", "actuated", "motor", "rotor_inertia", "friction", "external_wrench",
                           "parent", "mount"});
    }
    else check_keys(node, f, {"name", "joint", "mass", "com", "inertia", "actuated", "motor", "dh", "inertial_at_origin",
                              "rotor_inertia", "friction", "external_wrench", "parent", "mount"});
    read_drive_and_load(node, f, link);
    if (YAML::Node motor = node["motor"]; motor.IsDefined()) link.motor = read_motor(motor, f + ".motor", planar);
    link.name = node["name"].IsDefined() ? identifier(node["name"], f + ".name") : "link" + std::to_string(i + 1);
    read_parent(node, f, i, link);
    const YAML::Node joint = read_joint(node, f, i, planar, link, names);

    InertialData& in = link.inertial;
    in.com = {constant(0), constant(0), constant(0)};
    for (auto& p : in.inertia) p = constant(0);
    if (planar) {
      read_planar_link(node, f, i, links.size(), link);
      robot_.links.push_back(link);
      continue;
    }
    if (YAML::Node dh = node["dh"]; dh.IsDefined()) {
      if (joint.IsDefined()) fail(joint, f + ".joint", "a DH link names its joint variable in the table (theta: q1, or r: q1 / d: q1 for a prismatic joint)");
      names.erase(link.joint_name);  // the default name q<i> inserted above
      read_dh_row(dh, f + ".dh", link);
      if (!names.insert(link.joint_name).second) fail(dh, f + ".dh", "joint name '" + link.joint_name + "' is used twice");
      if (base_coordinate_names().count(link.joint_name)) fail(dh, f + ".dh", "'" + link.joint_name + "' is reserved for base coordinates");
    } else if (dh_convention_) {
      fail(node, f + ".dh", "either every link is a DH-table row (dh: ...) or none is");
    }
    if (YAML::Node origin = node["inertial_at_origin"]; origin.IsDefined()) {
      for (const char* key : {"mass", "com", "inertia"})
        if (node[key].IsDefined()) fail(node[key], f + "." + key, "give either mass/com/inertia or inertial_at_origin, not both");
      read_link_origin_inertial(origin, f + ".inertial_at_origin", in);
    } else {
      read_spatial_inertial(node, f, in);
    }
    if (node["actuated"].IsDefined()) link.actuated = boolean(node["actuated"], f + ".actuated");
    robot_.links.push_back(link);
  }
}

// joint: "q1" or {name, type, xyz, rpy, axis}
YAML::Node Reader::read_joint(const YAML::Node& node, const std::string& f, std::size_t i, bool planar,
                              LinkDescription& link, std::set<std::string>& names) const {
  YAML::Node joint = node["joint"];
  link.placement.xyz = {constant(0), constant(0), constant(0)};
  link.placement.rpy = link.placement.xyz;
  link.placement.axis = {0, 0, 1};
  if (!joint.IsDefined() || joint.IsNull()) {
    link.joint_name = "q" + std::to_string(i + 1);
  } else if (joint.IsScalar()) {
    link.joint_name = identifier(joint, f + ".joint");
  } else {
    if (planar) {
      for (const char* key : {"xyz", "rpy"})
        if (joint[key].IsDefined()) fail(joint[key], f + ".joint." + key, "3-D data in a planar description (joints of a planar chain are placed by l and r)");
      check_keys(joint, f + ".joint", {"name", "type", "axis"});
    }
    else check_keys(joint, f + ".joint", {"name", "type", "xyz", "rpy", "axis"});
    link.joint_name = joint["name"].IsDefined() ? identifier(joint["name"], f + ".joint.name") : "q" + std::to_string(i + 1);
    if (joint["type"].IsDefined()) {
      std::string t = scalar(joint["type"], f + ".joint.type");
      if (t == "revolute" || t == "continuous") link.joint_type = JointType::revolute;
      else if (t == "prismatic") link.joint_type = JointType::prismatic;
      else fail(joint["type"], f + ".joint.type", "unknown joint type '" + t + "' (expected revolute or prismatic)");
    }
    if (!planar) {
      if (joint["xyz"].IsDefined()) link.placement.xyz = vector3(joint["xyz"], f + ".joint.xyz");
      if (joint["rpy"].IsDefined()) link.placement.rpy = vector3(joint["rpy"], f + ".joint.rpy", true);
    }
    if (joint["axis"].IsDefined()) link.placement.axis = axis(joint["axis"], f + ".joint.axis", planar);
    if (planar && link.joint_type == JointType::revolute && joint["axis"].IsDefined())
      fail(joint["axis"], f + ".joint.axis", "planar revolute joints turn about z; give an axis only for prismatic joints");
  }
  if (planar && link.joint_type == JointType::prismatic && !(joint.IsMap() && joint["axis"].IsDefined()))
    fail(joint, f + ".joint.axis", "a planar prismatic joint needs its sliding direction axis: [x, y]");
  if (!names.insert(link.joint_name).second) fail(joint.IsDefined() ? joint : node, f + ".joint", "joint name '" + link.joint_name + "' is used twice");
  if (base_coordinate_names().count(link.joint_name)) fail(joint, f + ".joint", "'" + link.joint_name + "' is reserved for base coordinates");
  return joint;
}

// A planar link (paper 1, Fig. 3): mass m, CM at l along its x axis, inertia I about z, and the
// next joint r beyond the CM.
void Reader::read_planar_link(const YAML::Node& node, const std::string& f, std::size_t i, std::size_t count,
                              LinkDescription& link) {
  InertialData& in = link.inertial;
  in.mass = parameter(require(node, f, "m"), f + ".m");
  check_mass(in.mass, node["m"], f + ".m", true);
  in.com[0] = parameter(require(node, f, "l"), f + ".l");
  in.inertia[2] = parameter(require(node, f, "I"), f + ".I");
  if (GiNaC::ex_to<numeric>(GiNaC::evalf(value_of(in.inertia[2]))) < 0) fail(node["I"], f + ".I", "inertia must not be negative");
  Parameter r = node["r"].IsDefined() ? parameter(node["r"], f + ".r") : constant(0);
  const bool next_is_child = i + 1 < count && !links_node_[i + 1]["parent"].IsDefined();
  if (!node["r"].IsDefined() && next_is_child) fail(node, f + ".r", "missing required field 'r' (distance from the CM to the next joint)");
  // A joint sits l_p + r_p along its parent link p's x axis (paper 1, Fig. 3 convention); on
  // the base, at the branch's mount.
  if (const int p = link.parent.value_or(static_cast<int>(i) - 1); p >= 0) {
    if (!planar_r_given_[p])
      fail(links_node_[p], "links[" + std::to_string(p) + "].r", "missing required field 'r' (distance from the CM to the next joint)");
    const Parameter& l_prev = robot_.links[p].inertial.com[0];
    const Parameter& r_prev = planar_r_[p];
    link.placement.xyz[0] = Parameter{l_prev.value + r_prev.value, std::nullopt, l_prev.expr + r_prev.expr};
  }
  planar_r_.push_back(r);
  planar_r_given_.push_back(node["r"].IsDefined());
  if (node["actuated"].IsDefined()) link.actuated = boolean(node["actuated"], f + ".actuated");
  read_drive_and_load(node, f, link);
}

void Reader::read_spatial_inertial(const YAML::Node& node, const std::string& f, InertialData& in) const {
  in.mass = parameter(require(node, f, "mass"), f + ".mass");
  check_mass(in.mass, node["mass"], f + ".mass", true);
  in.com = vector3(require(node, f, "com"), f + ".com");
  YAML::Node inertia = require(node, f, "inertia");
  if (!inertia.IsSequence() || inertia.size() != 6) fail(inertia, f + ".inertia", "expected [ixx, iyy, izz, ixy, ixz, iyz]");
  for (int k = 0; k < 6; ++k) in.inertia[k] = parameter(inertia[k], f + ".inertia[" + std::to_string(k) + "]");
  check_spatial_inertia(in.inertia, inertia, f + ".inertia");
}

RobotDescription Reader::read_root(const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) fail_line(0, "", "the file is empty");
  check_keys(root, "", {"robot", "description", "geometry", "base", "mount", "links", "gravity", "end_effector", "end_effectors",
                        "motor_model", "dh_convention"});
  robot_.source_file = file();
  robot_.name = identifier(require(root, "", "robot"), "robot");
  if (root["description"].IsDefined()) robot_.description = scalar(root["description"], "description");
  std::string geometry = scalar(require(root, "", "geometry"), "geometry");
  if (geometry == "planar") robot_.geometry = Geometry::planar;
  else if (geometry == "spatial") robot_.geometry = Geometry::spatial;
  else fail(root["geometry"], "geometry", "unknown geometry '" + geometry + "' (expected planar or spatial)");
  bool planar = robot_.geometry == Geometry::planar;
  collect_symbols(root, "");
  robot_.mount = read_placement(YAML::Node(), "mount", false);
  read_base(require(root, "", "base"));  // a missing base is reported at the root's line
  if (root["mount"].IsDefined()) {
    if (planar) fail(root["mount"], "mount", "a planar description places joint 1 with base.r0, not mount");
    robot_.mount = read_placement(root["mount"], "mount", false);
  }
  if (YAML::Node convention = root["dh_convention"]; convention.IsDefined()) {
    if (planar) fail(convention, "dh_convention", "DH tables describe spatial chains (geometry: spatial)");
    std::string c = convention.IsScalar() ? convention.Scalar() : "";
    if (c == "standard") dh_convention_ = DhConvention::standard;
    else if (c == "modified" || c == "khalil") dh_convention_ = DhConvention::modified;
    else fail(convention, "dh_convention", "unknown DH convention '" + c + "' (expected standard or modified)");
  }
  read_links(require(root, "", "links"));  // a missing chain too
  for (std::size_t i = 1; i < robot_.links.size(); ++i)
    if (robot_.links[i].motor.has_value() != robot_.links[0].motor.has_value())
      fail_line(robot_.links[i].line, "links[" + std::to_string(i) + "].motor",
                "either every joint has a motor (flexible joints) or none has");
  if (YAML::Node mm = root["motor_model"]; mm.IsDefined()) {
    std::string v = scalar(mm, "motor_model");
    if (v == "complete") robot_.motor_model = MotorModel::complete;
    else if (v == "reduced") robot_.motor_model = MotorModel::reduced;
    else fail(mm, "motor_model", "unknown motor model '" + v + "' (expected complete or reduced)");
    if (!robot_.flexible()) fail(mm, "motor_model", "motor_model needs motors on the joints");
  }
  robot_.tip = {constant(0), constant(0), constant(0)};
  if (planar) {
    const Parameter& l = robot_.links.back().inertial.com[0];
    const Parameter& r = planar_r_.back();
    robot_.tip[0] = Parameter{l.value + r.value, std::nullopt, l.expr + r.expr};
  } else if (YAML::Node t = root["end_effector"]; t.IsDefined()) {
    check_keys(t, "end_effector", {"xyz"});
    robot_.tip = vector3(require(t, "end_effector", "xyz"), "end_effector.xyz");
  }
  apply_dh_table();
  if (YAML::Node e = root["end_effectors"]; e.IsDefined()) {
    if (root["end_effector"].IsDefined()) fail(e, "end_effectors", "give either end_effector (the last link's tip) or end_effectors, not both");
    read_end_effectors(e);
  }
  if (YAML::Node g = root["gravity"]; g.IsDefined()) read_gravity(g);
  return std::move(robot_);
}

// gravity: [gx, gy, gz] (planar: [gx, gy]) or {direction, magnitude}; fixed bases only.
void Reader::read_gravity(const YAML::Node& g) {
  const bool planar = robot_.geometry == Geometry::planar;
  if (planar) {
    if (!g.IsSequence() || g.size() != 2) fail(g, "gravity", planar ? "a planar gravity is [gx, gy]" : "");
    robot_.gravity = Vector3P{parameter(g[0], "gravity[0]"), parameter(g[1], "gravity[1]"), constant(0)};
  } else if (g.IsMap()) {
    // {direction: unit vector, magnitude: g}: a symbolic magnitude along a fixed direction,
    // e.g. Khalil's G3 along -z0.
    check_keys(g, "gravity", {"direction", "magnitude"});
    std::array<ex, 3> d = axis(require(g, "gravity", "direction"), "gravity.direction", false);
    Parameter m = parameter(require(g, "gravity", "magnitude"), "gravity.magnitude");
    Vector3P v;
    for (int k = 0; k < 3; ++k)
      v[k] = d[k] == 1 ? m : (d[k].is_zero() ? constant(0) : Parameter{d[k] * m.value, std::nullopt, d[k] * m.expr});
    robot_.gravity = v;
  } else {
    robot_.gravity = vector3(g, "gravity");
  }
  bool zero = true;
  for (const auto& c : *robot_.gravity) zero = zero && c.expr.is_zero();
  if (zero) robot_.gravity.reset();
  else if (robot_.base.mode != BaseMode::fixed)
    fail(g, "gravity", "a gravity field is only supported for a fixed base (a floating system in orbit is in free fall)");
}

}  // namespace description_reading

using description_reading::Reader;

RobotDescription parse_robot_description_yaml(const std::string& yaml_text, const std::string& file_name) {
  Reader reader(file_name);
  return reader.guarded([&] { return reader.read(yaml_text); });
}

RobotDescription parse_robot_description_node(const YAML::Node& root, const std::string& file_name) {
  Reader reader(file_name);
  return reader.guarded([&] { return reader.read_root(root); });
}

}  // namespace recoverdyn
