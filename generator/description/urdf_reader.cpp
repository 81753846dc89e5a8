#include "generator/description/urdf_reader.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/exact_text.hpp"
#include "generator/description/urdf_chain.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace recoverdyn {

namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;
using urdf_chain::Chain;
using urdf_chain::MovingBody;

Parameter constant(const ex& v) { return Parameter{v, std::nullopt, v}; }
Vector3P vector_of(const matrix& v) { return {constant(v(0, 0)), constant(v(1, 0)), constant(v(2, 0))}; }
bool is_zero_vector(const matrix& v) { return v(0, 0).is_zero() && v(1, 0).is_zero() && v(2, 0).is_zero(); }
double to_double(const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double(); }

// [ixx, iyy, izz, ixy, ixz, iyz] of a symmetric tensor.
std::array<ex, 6> inertia_entries(const matrix& i) { return {i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)}; }

// A moving body's inertia (with everything merged into it) must be a physical one: positive
// definite, principal moments obeying the triangle inequality (the YAML reader's rule).
void check_body(const Chain& chain, const MovingBody& b, const std::string& what) {
  numeric m = GiNaC::ex_to<numeric>(GiNaC::evalf(b.mass.mass));
  if (m < 0) throw DescriptionError(chain.file, b.line, what + " inertial", "mass must not be negative");
  matrix i = b.mass.inertia_about_com();
  double d[3][3];
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) d[r][c] = to_double(i(r, c));
  double m2 = d[0][0] * d[1][1] - d[0][1] * d[0][1];
  double m3 = to_double(i.determinant());
  if (!(d[0][0] > 0 && m2 > 0 && m3 > 0))
    throw DescriptionError(chain.file, b.line, what + " inertial",
                           "inertia tensor (about the CM, with the links merged into it) is not positive definite");
  // Triangle inequality of the principal moments <=> S = tr(I)/2 * 1 - I is positive
  // semidefinite (all principal minors >= 0, to rounding).
  double half_trace = (d[0][0] + d[1][1] + d[2][2]) / 2, tol = 1e-12 * half_trace;
  double s[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s[r][c] = (r == c ? half_trace : 0) - d[r][c];
  bool psd = true;
  for (int k = 0; k < 3; ++k) psd = psd && s[k][k] >= -tol;
  for (int a = 0; a < 3; ++a)
    for (int c = a + 1; c < 3; ++c) psd = psd && s[a][a] * s[c][c] - s[a][c] * s[a][c] >= -tol * half_trace;
  double det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) - s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
               s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
  psd = psd && det >= -tol * half_trace * half_trace;
  if (!psd)
    throw DescriptionError(chain.file, b.line, what + " inertial",
                           "inertia tensor violates the triangle inequality of principal moments (no physical body has it)");
}

BaseMode base_mode_of(const Chain& chain) {
  const std::string& m = chain.base_mode;
  if (m == "fixed" || m == "free-flying") return BaseMode::fixed;
  if (m == "floating") return BaseMode::floating;
  if (m == "free-floating") return BaseMode::free_floating;
  if (m == "attitude-controlled" || m == "reaction-wheel") return BaseMode::attitude_controlled;
  throw DescriptionError(chain.file, 0, "base.mode",
                         "unknown base mode '" + m + "' (expected fixed, floating, free-floating or attitude-controlled)");
}

JointPlacement placement_of(const MovingBody& b) {
  JointPlacement p;
  p.xyz = vector_of(b.placement_translation);
  p.rpy = {constant(b.placement_rotation.rpy[0]), constant(b.placement_rotation.rpy[1]), constant(b.placement_rotation.rpy[2])};
  p.axis = {b.axis(0, 0), b.axis(1, 0), b.axis(2, 0)};
  if (!b.placement_rotation.exact) p.rotation = b.placement_rotation.rotation;
  return p;
}

InertialData inertial_of(const MovingBody& b) {
  InertialData in;
  in.mass = constant(b.mass.mass);
  in.com = vector_of(b.mass.com());
  std::array<ex, 6> i = inertia_entries(b.mass.inertia_about_com());
  for (int k = 0; k < 6; ++k) in.inertia[k] = constant(i[k]);
  return in;
}

// The chain as a description, built directly: every number is the exact value the import
// computed, every rotation the exact matrix (urdf_chain.hpp).
RobotDescription description_of(const Chain& chain) {
  RobotDescription d;
  d.name = chain.robot_name;
  d.source_file = chain.file;
  d.description = "imported from " + chain.file;
  d.geometry = Geometry::spatial;
  d.base.mode = base_mode_of(chain);
  d.base.line = chain.base.line;
  d.base.inertial.mass = constant(0);
  d.base.inertial.com = vector_of(matrix(3, 1));
  for (auto& p : d.base.inertial.inertia) p = constant(0);
  d.mount.xyz = vector_of(matrix(3, 1));
  d.mount.rpy = d.mount.xyz;
  d.mount.axis = {0, 0, 1};
  if (chain.moving_base) {
    check_body(chain, chain.base, "link '" + chain.base.link_name + "'");
    d.base.inertial = inertial_of(chain.base);
    d.base.inertial.com = vector_of(matrix(3, 1));
    // The base frame origin is the base CM (description format); the URDF base link frame sits
    // at -c from it, with the same axes.
    matrix c = chain.base.mass.com();
    d.mount.xyz = vector_of(matrix{{-c(0, 0)}, {-c(1, 0)}, {-c(2, 0)}});
  }
  for (const MovingBody& b : chain.bodies) {
    check_body(chain, b, "link '" + b.link_name + "'");
    LinkDescription l;
    l.name = b.link_name;
    l.joint_name = b.joint_name;
    l.joint_type = b.joint_type == "prismatic" ? JointType::prismatic : JointType::revolute;
    l.placement = placement_of(b);
    l.inertial = inertial_of(b);
    l.line = b.line;
    if (b.damping) l.viscous_friction = constant(*b.damping);
    if (b.friction) l.coulomb_friction = constant(*b.friction);
    if (chain.tree && b.parent != static_cast<int>(d.links.size()) - 1) l.parent = b.parent;
    d.links.push_back(l);
  }
  d.tip = vector_of(chain.tool.value_or(matrix(3, 1)));
  // A tree: every leaf's point (the YAML reader's end_effectors: the first is also the tip).
  for (const auto& e : chain.end_effectors)
    d.end_effectors.push_back(
        EndEffectorDescription{e.name, static_cast<int>(e.body), vector_of(e.xyz), chain.bodies[e.body].line});
  if (!d.end_effectors.empty()) {
    d.tip = d.end_effectors.front().xyz;
    d.tip_link = d.end_effectors.front().link;
  }
  return d;
}

// Exact text where it is short; else the 17-digit decimal of the value (the description tree is
// read only for an overlay's own fields and by `recoverdyn import`; urdf_reader.hpp).
std::string text_of(const ex& value) {
  if (auto t = exact_number_text(value); t && t->size() <= 40) return *t;
  return shortest_double_text(to_double(value));
}

YAML::Node flow_list(std::initializer_list<std::string> items) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& i : items) n.push_back(i);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node vector_node(const matrix& v) { return flow_list({text_of(v(0, 0)), text_of(v(1, 0)), text_of(v(2, 0))}); }

YAML::Node inertia_node(const matrix& m) {
  std::array<ex, 6> i = inertia_entries(m);
  return flow_list({text_of(i[0]), text_of(i[1]), text_of(i[2]), text_of(i[3]), text_of(i[4]), text_of(i[5])});
}

YAML::Node description_tree(const Chain& chain) {
  YAML::Node root;
  root["robot"] = chain.robot_name;
  root["description"] = "imported from " + chain.file;
  root["geometry"] = "spatial";
  YAML::Node base_node;
  base_node["mode"] = chain.base_mode;
  if (chain.moving_base) {
    base_node["mass"] = text_of(chain.base.mass.mass);
    base_node["inertia"] = inertia_node(chain.base.mass.inertia_about_com());
  }
  root["base"] = base_node;
  matrix base_com = chain.base.mass.com();
  if (chain.moving_base && !is_zero_vector(base_com)) {
    YAML::Node mount;
    mount["xyz"] = flow_list({text_of(-base_com(0, 0)), text_of(-base_com(1, 0)), text_of(-base_com(2, 0))});
    mount["rpy"] = flow_list({"0", "0", "0"});
    mount.SetStyle(YAML::EmitterStyle::Flow);
    root["mount"] = mount;
  }
  YAML::Node links(YAML::NodeType::Sequence);
  for (const MovingBody& b : chain.bodies) {
    YAML::Node l;
    l["name"] = b.link_name;
    if (chain.tree && b.parent != static_cast<int>(links.size()) - 1)
      l["parent"] = b.parent < 0 ? std::string("base") : chain.bodies[static_cast<std::size_t>(b.parent)].link_name;
    YAML::Node joint;
    joint["name"] = b.joint_name;
    joint["type"] = b.joint_type;
    joint["xyz"] = vector_node(b.placement_translation);
    const auto& rpy = b.placement_rotation.rpy;
    joint["rpy"] = flow_list({text_of(rpy[0]), text_of(rpy[1]), text_of(rpy[2])});
    joint["axis"] = vector_node(b.axis);
    joint.SetStyle(YAML::EmitterStyle::Flow);
    l["joint"] = joint;
    l["mass"] = text_of(b.mass.mass);
    l["com"] = vector_node(b.mass.com());
    l["inertia"] = inertia_node(b.mass.inertia_about_com());
    if (b.damping || b.friction) {
      YAML::Node f;
      if (b.damping) f["viscous"] = text_of(*b.damping);
      if (b.friction) f["coulomb"] = text_of(*b.friction);
      f.SetStyle(YAML::EmitterStyle::Flow);
      l["friction"] = f;
    }
    links.push_back(l);
  }
  root["links"] = links;
  if (chain.tool && !is_zero_vector(*chain.tool)) {
    YAML::Node ee;
    ee["xyz"] = vector_node(*chain.tool);
    ee.SetStyle(YAML::EmitterStyle::Flow);
    root["end_effector"] = ee;
  }
  if (!chain.end_effectors.empty()) {
    YAML::Node points;
    for (const auto& e : chain.end_effectors) {
      YAML::Node point;
      point["link"] = chain.bodies[e.body].link_name;
      point["xyz"] = vector_node(e.xyz);
      point.SetStyle(YAML::EmitterStyle::Flow);
      points[e.name] = point;
    }
    root["end_effectors"] = points;
  }
  return root;
}

}  // namespace

UrdfImport import_urdf(const std::string& urdf_text, const std::string& file, const UrdfImportOptions& options) {
  Chain chain = urdf_chain::read_chain(urdf_text, file, options);
  RobotDescription model = description_of(chain);
  return UrdfImport{description_tree(chain), chain.notes, std::move(model)};
}

std::string description_yaml_text(const UrdfImport& imported, const std::string& source) {
  YAML::Emitter out;
  out << imported.description;
  std::string text = "# Imported by `recoverdyn import` from " + source + "\n";
  for (const auto& note : imported.notes) text += "# note: " + note + "\n";
  return text + out.c_str() + "\n";
}

std::optional<MimicJoints> mimic_joints_from_text(const std::string& text) {
  if (text == "reject") return MimicJoints::reject;
  if (text == "fixed") return MimicJoints::fixed;
  if (text == "independent") return MimicJoints::independent;
  return std::nullopt;
}

bool is_urdf_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
}

RobotDescription parse_urdf_description(const std::string& urdf_text, const std::string& file,
                                        const UrdfImportOptions& options) {
  return import_urdf(urdf_text, file, options).model;
}

RobotDescription read_urdf_description(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw DescriptionError(path, 0, "", "cannot open the file (not a regular file)");
  std::ifstream in(path);
  if (!in) throw DescriptionError(path, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_urdf_description(buffer.str(), path);
}

}  // namespace recoverdyn
