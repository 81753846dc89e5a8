// Kinematic trees in a YAML description: a link's `parent` (the body its joint is mounted on;
// default the previous link, so a serial chain needs none), a branch's own `mount` on the base,
// and several named end effectors. The parent array is Featherstone's lambda(i): links are listed
// parents first, so lambda(i) < i and every recursion runs over the list in order.
#include "generator/description/description_yaml_reader.hpp"

#include "generator/description/exact_number.hpp"

namespace recoverdyn::description_reading {

void Reader::read_parent(const YAML::Node& node, const std::string& f, std::size_t i, LinkDescription& link) const {
  const bool planar = robot_.geometry == Geometry::planar;
  if (YAML::Node p = node["parent"]; p.IsDefined()) {
    const std::string name = scalar(p, f + ".parent");
    if (name == "base") {
      link.parent = -1;
    } else {
      int found = -2;
      for (std::size_t k = 0; k < robot_.links.size(); ++k)
        if (robot_.links[k].name == name) found = static_cast<int>(k);
      if (found == -2) {
        bool later = false;
        for (std::size_t k = i + 1; k < links_node_.size(); ++k)
          later = later || (links_node_[k]["name"].IsDefined() && links_node_[k]["name"].Scalar() == name);
        fail(p, f + ".parent", later ? "parent '" + name + "' is listed after this link (list every link after its parent)"
                                     : "no link named '" + name + "' before this one (expected a link name or base)");
      }
      link.parent = found;
    }
    if (dh_convention_ == DhConvention::standard && *link.parent != static_cast<int>(i) - 1)
      fail(p, f + ".parent", "a standard DH table places each row on the previous one; a tree needs dh_convention: modified");
  }
  YAML::Node mount = node["mount"];
  if (!mount.IsDefined()) return;
  if (link.parent.value_or(static_cast<int>(i) - 1) != -1)
    fail(mount, f + ".mount", "only a link on the base (parent: base) has a mount");
  if (!planar) {
    link.mount = read_placement(mount, f + ".mount", false);
    return;
  }
  // Planar: the joint at distance r0 from the base CM in the direction `angle` of the base x
  // axis, its zero angle along that direction (an arm pointing away from the spacecraft).
  check_keys(mount, f + ".mount", {"r0", "angle"});
  Parameter r0 = parameter(require(mount, f + ".mount", "r0"), f + ".mount.r0");
  Parameter angle = constant(0);
  if (mount["angle"].IsDefined()) {
    angle = parameter(mount["angle"], f + ".mount.angle");
    if (angle.symbol) fail(mount["angle"], f + ".mount.angle", "rotation angles must be numbers, not design symbols");
    angle = constant(snap_angle_to_pi_multiple(angle.value));
  }
  JointPlacement pl;
  pl.axis = {0, 0, 1};
  const ex c = GiNaC::cos(angle.value), s = GiNaC::sin(angle.value);
  pl.xyz = {Parameter{r0.value * c, std::nullopt, r0.expr * c}, Parameter{r0.value * s, std::nullopt, r0.expr * s}, constant(0)};
  pl.rpy = {constant(0), constant(0), angle};
  link.mount = pl;
}

// end_effectors: {name: {link: <link name>, xyz: [x, y, z]}} (planar: xyz [x, y], default the
// link's tip l + r along its x axis; spatial: default the link-frame origin).
void Reader::read_end_effectors(const YAML::Node& node) {
  const bool planar = robot_.geometry == Geometry::planar;
  if (!node.IsMap() || node.size() == 0) fail(node, "end_effectors", "expected a mapping name: {link, xyz}");
  if (dh_convention_ == DhConvention::standard)
    fail(node, "end_effectors", "a standard DH table moves link frames; give the tool point with end_effector");
  std::set<std::string> names;
  for (const auto& kv : node) {
    const std::string name = key_name(kv.first, "end_effectors");
    const std::string f = "end_effectors." + name;
    identifier(kv.first, f);
    const bool joint_column = name.size() > 5 && name.compare(0, 5, "joint") == 0 &&
                              name.find_first_not_of("0123456789", 5) == std::string::npos;
    if (name == "ee" || name == "base" || joint_column)
      fail(kv.first, f, "'" + name + "' names the primary end effector's, the base's or a joint's CSV columns");
    for (const auto& link : robot_.links)
      if (link.name == name) fail(kv.first, f, "'" + name + "' is also a link name");
    const YAML::Node& e = kv.second;
    if (!e.IsMap()) fail(e, f, "expected {link: <link name>, xyz: [...]}");
    check_keys(e, f, {"link", "xyz"});
    const std::string link_name = scalar(require(e, f, "link"), f + ".link");
    EndEffectorDescription out;
    out.name = name;
    out.line = line_of(e);
    out.link = -1;
    for (std::size_t k = 0; k < robot_.links.size(); ++k)
      if (robot_.links[k].name == link_name) out.link = static_cast<int>(k);
    if (out.link < 0) fail(e["link"], f + ".link", "no link named '" + link_name + "'");
    out.xyz = {constant(0), constant(0), constant(0)};
    if (YAML::Node xyz = e["xyz"]; xyz.IsDefined()) {
      if (planar) {
        if (!xyz.IsSequence() || xyz.size() != 2) fail(xyz, f + ".xyz", "a planar point is [x, y]");
        out.xyz[0] = parameter(xyz[0], f + ".xyz[0]");
        out.xyz[1] = parameter(xyz[1], f + ".xyz[1]");
      } else {
        out.xyz = vector3(xyz, f + ".xyz");
      }
    } else if (planar) {
      const Parameter& l = robot_.links[out.link].inertial.com[0];
      const Parameter& r = planar_r_[out.link];
      out.xyz[0] = Parameter{l.value + r.value, std::nullopt, l.expr + r.expr};
    }
    robot_.end_effectors.push_back(out);
  }
  robot_.tip = robot_.end_effectors.front().xyz;
  robot_.tip_link = robot_.end_effectors.front().link;
}

}  // namespace recoverdyn::description_reading
