#include "generator/description/urdf_writer.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/exact_text.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <set>

namespace recoverdyn {

namespace {

using GiNaC::ex;

class Writer {
 public:
  explicit Writer(const RobotDescription& robot) : robot_(robot), defaults_(robot.default_substitution()) {}
  UrdfExport run(const std::string& urdf_file_name);

 private:
  const RobotDescription& robot_;
  GiNaC::exmap defaults_;
  std::vector<std::string> notes_;
  std::set<std::string> declared_;
  std::string symbols_;   // overlay `symbols:` entries
  std::string joints_;    // overlay `joints:` entries
  bool lossy_expression_ = false;

  ex value(const Parameter& p) const { return GiNaC::normal(p.expr.subs(defaults_)); }
  bool is_expression(const Parameter& p) const { return !p.symbol && !GiNaC::is_a<GiNaC::numeric>(p.expr) && !is_pi_multiple(p.expr); }
  static bool is_pi_multiple(const ex& e) {
    ex k = GiNaC::normal(e / GiNaC::Pi);
    return GiNaC::is_a<GiNaC::numeric>(k);
  }
  // A URDF attribute number: the exact decimal when there is one, else the nearest double.
  std::string number(const ex& v) {
    auto t = exact_number_text(v);
    if (t && t->find('/') == std::string::npos && t->find("pi") == std::string::npos) return *t;
    double d = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(v)).to_double();
    if (!t || t->find("pi") == std::string::npos)
      notes_.push_back(fmt::format("{} has no finite decimal; written as the double {}", t.value_or("a value"), shortest_double_text(d)));
    return shortest_double_text(d);
  }
  std::string number(const Parameter& p) {
    if (is_expression(p)) lossy_expression_ = true;
    return number(value(p));
  }
  std::string triple(const Vector3P& v) { return number(v[0]) + " " + number(v[1]) + " " + number(v[2]); }
  // A parameter in overlay YAML: a symbol (declared once), or its exact value.
  std::string yaml_parameter(const Parameter& p) {
    if (p.symbol) {
      if (declared_.insert(*p.symbol).second)
        return fmt::format("{{symbol: {}, value: {}}}", *p.symbol, *exact_number_text(robot_.symbol_defaults.at(*p.symbol)));
      return fmt::format("{{symbol: {}}}", *p.symbol);
    }
    if (is_expression(p)) lossy_expression_ = true;
    auto t = exact_number_text(value(p));
    return t ? *t : shortest_double_text(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(value(p))).to_double());
  }
  // A URDF number that stays a design symbol: bound in the overlay's `symbols:`.
  void bind(const Parameter& p, const std::string& place) {
    if (p.symbol) symbols_ += fmt::format("  {}: {}\n", place, yaml_parameter(p));
  }
  std::string inertial(const InertialData& in, const std::string& owner, bool at_origin);
  std::string motor_yaml(const MotorDescription& m) {
    std::string s = fmt::format("{{n: {}, k: {}, b: {}, m: {}, I: {}", yaml_parameter(m.gear_ratio), yaml_parameter(m.stiffness),
                                yaml_parameter(m.damping), yaml_parameter(m.rotor_mass), yaml_parameter(m.rotor_inertia));
    if (robot_.geometry == Geometry::spatial) s += ", I_transverse: " + yaml_parameter(m.rotor_inertia_transverse);
    return s + "}";
  }
};

std::string Writer::inertial(const InertialData& in, const std::string& owner, bool base) {
  const auto& i = in.inertia;  // [ixx, iyy, izz, ixy, ixz, iyz]
  std::string s = "    <inertial>\n";
  s += fmt::format("      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n", base ? "0 0 0" : triple(in.com));
  s += fmt::format("      <mass value=\"{}\"/>\n", number(in.mass));
  s += fmt::format("      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n", number(i[0]),
                   number(i[3]), number(i[4]), number(i[1]), number(i[5]), number(i[2]));
  s += "    </inertial>\n";
  bind(in.mass, owner + ".mass");
  for (int k = 0; k < 6; ++k) bind(i[k], fmt::format("{}.inertia[{}]", owner, k));
  if (!base)
    for (int k = 0; k < 3; ++k) bind(in.com[k], fmt::format("{}.com[{}]", owner, k));
  return s;
}

bool identity_placement(const JointPlacement& p) {
  for (int k = 0; k < 3; ++k)
    if (!p.xyz[k].expr.is_zero() || !p.rpy[k].expr.is_zero()) return false;
  return true;
}

UrdfExport Writer::run(const std::string& urdf_file_name) {
  if (robot_.geometry != Geometry::spatial)
    throw DescriptionError(robot_.source_file, 0, "geometry", "only spatial descriptions can be written as URDF (this one is planar)");
  bool moving = robot_.base.mode != BaseMode::fixed;
  std::string base_link = robot_.name + "_base";
  std::string urdf = "<?xml version=\"1.0\"?>\n";
  std::string source = robot_.source_file;
  for (auto at = source.find("--"); at != std::string::npos; at = source.find("--")) source.replace(at, 2, "- -");
  urdf += fmt::format("<!-- Written by recoverdyn export (URDF) from {}.{} -->\n", source,
                      moving ? " The base link frame is the base CM frame." : "");
  urdf += fmt::format("<robot name=\"{}\">\n", robot_.name);
  urdf += fmt::format("  <link name=\"{}\">\n", base_link);
  if (moving) urdf += inertial(robot_.base.inertial, "base", true);
  urdf += "  </link>\n";
  std::string parent = base_link;
  bool mount = !identity_placement(robot_.mount);
  if (mount) {
    std::string mount_link = robot_.name + "_mount";
    urdf += fmt::format("  <joint name=\"{}\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", mount_link,
                        parent, mount_link);
    urdf += fmt::format("    <origin xyz=\"{}\" rpy=\"{}\"/>\n  </joint>\n", triple(robot_.mount.xyz), triple(robot_.mount.rpy));
    urdf += fmt::format("  <link name=\"{}\"/>\n", mount_link);
    for (const auto& p : robot_.mount.xyz)
      if (p.symbol) notes_.push_back("the mount's design symbols are exported at their values (the importer composes the mount into joint 1)");
    parent = mount_link;
  }
  const std::string on_base = parent;  // the base link, or the robot's mount link
  for (std::size_t k = 0; k < robot_.links.size(); ++k) {
    const LinkDescription& link = robot_.links[k];
    const JointPlacement& p = link.placement;
    // A tree: each joint on its parent link; a branch on the base with its own mount on a
    // massless mount link of its own (the importer composes it into the joint's origin).
    const int parent_index = robot_.parent(k);
    if (parent_index >= 0) {
      parent = robot_.links[static_cast<std::size_t>(parent_index)].name;
    } else if (link.mount) {
      parent = link.name + "_mount";
      urdf += fmt::format("  <joint name=\"{}\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", parent,
                          base_link, parent);
      urdf += fmt::format("    <origin xyz=\"{}\" rpy=\"{}\"/>\n  </joint>\n  <link name=\"{}\"/>\n", triple(link.mount->xyz),
                          triple(link.mount->rpy), parent);
    } else {
      parent = on_base;
    }
    const bool through_mount = parent_index < 0 && (mount || link.mount);
    // Revolute joints as "continuous" and prismatic ones with an empty <limit>: recoverdyn
    // models no joint limits, and urdfdom requires limits on "revolute" and "prismatic".
    bool revolute = link.joint_type == JointType::revolute;
    urdf += fmt::format("  <joint name=\"{}\" type=\"{}\">\n", link.joint_name, revolute ? "continuous" : "prismatic");
    if (!revolute) urdf += "    <limit lower=\"0\" upper=\"0\" effort=\"0\" velocity=\"0\"/>\n";
    urdf += fmt::format("    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", parent, link.name);
    urdf += fmt::format("    <origin xyz=\"{}\" rpy=\"{}\"/>\n", triple(p.xyz), triple(p.rpy));
    urdf += fmt::format("    <axis xyz=\"{} {} {}\"/>\n", number(p.axis[0]), number(p.axis[1]), number(p.axis[2]));
    if (link.viscous_friction || link.coulomb_friction) {
      urdf += fmt::format("    <dynamics damping=\"{}\" friction=\"{}\"/>\n",
                          link.viscous_friction ? number(*link.viscous_friction) : "0",
                          link.coulomb_friction ? number(*link.coulomb_friction) : "0");
      if (link.viscous_friction) bind(*link.viscous_friction, link.name + ".friction.viscous");
      if (link.coulomb_friction) bind(*link.coulomb_friction, link.name + ".friction.coulomb");
    }
    urdf += "  </joint>\n";
    if (!through_mount)
      for (int c = 0; c < 3; ++c) bind(p.xyz[c], fmt::format("{}.joint.xyz[{}]", link.name, c));
    for (const auto& r : p.rpy)
      if (r.symbol) notes_.push_back("joint " + link.joint_name + ": a symbolic angle is exported at its value");
    urdf += fmt::format("  <link name=\"{}\">\n", link.name);
    urdf += inertial(link.inertial, link.name, false);
    urdf += "  </link>\n";
    // Overlay entries URDF has no place for.
    std::string extra;
    auto add = [&](const std::string& key, const std::string& v) { extra += (extra.empty() ? "" : ", ") + key + ": " + v; };
    if (!link.actuated) add("actuated", "false");
    if (link.motor) add("motor", motor_yaml(*link.motor));
    if (link.rotor_inertia) add("rotor_inertia", yaml_parameter(*link.rotor_inertia));
    if (link.external_wrench) {
      std::string w;
      for (const auto& c : *link.external_wrench) w += (w.empty() ? "" : ", ") + yaml_parameter(c);
      add("external_wrench", "[" + w + "]");
    }
    if (!extra.empty()) joints_ += fmt::format("  {}: {{{}}}\n", link.joint_name, extra);
    parent = link.name;
  }
  // Named end effectors: a massless tool link each, on a fixed joint of its link (the importer
  // names a leaf's end effector after its one tool link); the first is the tip.
  std::string end_effector_link;
  for (const auto& e : robot_.end_effectors) {
    urdf += fmt::format("  <joint name=\"{}_joint\" type=\"fixed\">\n    <parent link=\"{}\"/>\n", e.name,
                        robot_.links[static_cast<std::size_t>(e.link)].name);
    urdf += fmt::format("    <child link=\"{}\"/>\n", e.name);
    urdf += fmt::format("    <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n  </joint>\n  <link name=\"{}\"/>\n", triple(e.xyz), e.name);
    for (const auto& c : e.xyz)
      if (c.symbol) notes_.push_back("end effector " + e.name + ": design symbols are exported at their values");
    if (end_effector_link.empty()) end_effector_link = e.name;
  }
  bool tip = false;
  for (const auto& t : robot_.tip) tip = tip || !t.expr.is_zero();
  if (tip && robot_.end_effectors.empty()) {
    std::string tool = robot_.name + "_tool";
    urdf += fmt::format("  <joint name=\"{}_joint\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", tool,
                        parent, tool);
    urdf += fmt::format("    <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n  </joint>\n  <link name=\"{}\"/>\n", triple(robot_.tip), tool);
    for (int k = 0; k < 3; ++k) bind(robot_.tip[k], fmt::format("end_effector.xyz[{}]", k));
  }
  urdf += "</robot>\n";

  // The overlay, when the URDF alone does not give the same description.
  std::string overlay;
  if (!end_effector_link.empty()) overlay += "end_effector_link: " + end_effector_link + "\n";
  if (robot_.base.mode != BaseMode::fixed || !robot_.base.actuated.empty()) {
    overlay += fmt::format("base:\n  mode: {}\n", to_string(robot_.base.mode));
    if (!robot_.base.actuated.empty()) {
      std::string a;
      for (const auto& [k, v] : robot_.base.actuated) a += (a.empty() ? "" : ", ") + k + ": " + (v ? "true" : "false");
      overlay += "  actuated: {" + a + "}\n";
    }
  }
  if (robot_.gravity) {
    const auto& g = *robot_.gravity;
    // A symbolic magnitude along one axis (-G3 along z) keeps its form.
    int nonzero = 0, axis = 0;
    for (int k = 0; k < 3; ++k)
      if (!g[k].expr.is_zero()) ++nonzero, axis = k;
    std::optional<std::string> magnitude;
    if (nonzero == 1 && !GiNaC::is_a<GiNaC::numeric>(g[axis].expr)) {
      for (const auto& [name, sym] : robot_.symbols) {
        if ((g[axis].expr - sym).is_zero() || (g[axis].expr + sym).is_zero()) {
          Parameter p{robot_.symbol_defaults.at(name), name, sym};
          std::string dir[3] = {"0", "0", "0"};
          dir[axis] = (g[axis].expr - sym).is_zero() ? "1" : "-1";
          magnitude = fmt::format("gravity: {{direction: [{}, {}, {}], magnitude: {}}}\n", dir[0], dir[1], dir[2], yaml_parameter(p));
        }
      }
    }
    overlay += magnitude ? *magnitude
                         : fmt::format("gravity: [{}, {}, {}]\n", yaml_parameter(g[0]), yaml_parameter(g[1]), yaml_parameter(g[2]));
  }
  if (robot_.flexible()) overlay += fmt::format("motor_model: {}\n", robot_.motor_model == MotorModel::complete ? "complete" : "reduced");
  if (!joints_.empty()) overlay += "joints:\n" + joints_;
  if (!symbols_.empty()) overlay += "symbols:\n" + symbols_;
  if (lossy_expression_)
    notes_.push_back("parameters that are expressions of design symbols (DH or link-origin forms) are exported at their default values");
  UrdfExport out;
  out.urdf = urdf;
  if (!overlay.empty()) {
    YAML::Emitter description;
    description << YAML::DoubleQuoted << robot_.description;
    out.overlay = fmt::format("# Overlay written by `recoverdyn export --urdf` from {}: what the URDF cannot hold.\n"
                              "urdf: {}\n",
                              robot_.source_file, urdf_file_name) +
                  (robot_.description.empty() ? "" : std::string("description: ") + description.c_str() + "\n") + overlay;
  }
  out.notes = notes_;
  return out;
}

}  // namespace

UrdfExport export_urdf(const RobotDescription& robot, const std::string& urdf_file_name) {
  return Writer(robot).run(urdf_file_name);
}

}  // namespace recoverdyn
