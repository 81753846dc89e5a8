#include "generator/description/description_reader.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/dh_parameters.hpp"
#include "generator/description/exact_number.hpp"
#include "support/yaml/field_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

namespace recoverdyn {

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using yaml::line_of;

class Reader : public yaml::FieldReader {
 public:
  explicit Reader(std::string file) : FieldReader(std::move(file)) {}

  RobotDescription read(const std::string& text) { return read_root(parse(text)); }
  RobotDescription read_root(const YAML::Node& root);

  void raise(int line, const std::string& field, const std::string& reason) const override {
    throw DescriptionError(file(), line, field, reason);
  }

 private:
  RobotDescription robot_;
  std::vector<Parameter> planar_r_;  // r_i of each planar link, for the next joint's placement
  std::optional<DhConvention> dh_convention_;  // links given as a DH table (dh_parameters.hpp)
  std::vector<DhRow> dh_rows_;

  void collect_symbols(const YAML::Node& node, const std::string& where);
  ex number(const YAML::Node& node, const std::string& field) const;
  Parameter parameter(const YAML::Node& node, const std::string& field) const;
  Parameter constant(const ex& v) const { return Parameter{v, std::nullopt, v}; }
  Vector3P vector3(const YAML::Node& node, const std::string& field, bool angles = false) const;
  std::array<ex, 3> axis(const YAML::Node& node, const std::string& field, bool planar) const;
  std::string identifier(const YAML::Node& node, const std::string& field) const;
  void check_mass(const Parameter& p, const YAML::Node& node, const std::string& field, bool allow_zero) const;
  void check_spatial_inertia(const std::array<Parameter, 6>& inertia, const YAML::Node& node,
                             const std::string& field) const;
  ex value_of(const Parameter& p) const { return p.expr.subs(robot_.default_substitution()); }

  void read_base(const YAML::Node& node);
  MotorDescription read_motor(const YAML::Node& node, const std::string& field, bool planar) const;
  void read_links(const YAML::Node& node);
  JointPlacement read_placement(const YAML::Node& node, const std::string& field, bool planar) const;
  // Optional hooks of spatial links: DH-table rows, link-origin inertial parameters, drive data.
  void read_dh_row(const YAML::Node& node, const std::string& field, LinkDescription& link);
  void read_link_origin_inertial(const YAML::Node& node, const std::string& field, InertialData& in) const;
  void read_drive_and_load(const YAML::Node& node, const std::string& field, LinkDescription& link) const;
  void apply_dh_table();
};


std::string Reader::identifier(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a name");
  std::string s = node.Scalar();
  bool ok = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) fail(node, field, "'" + s + "' is not a valid name (letters, digits and _, not starting with a digit)");
  return s;
}

ex Reader::number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a number");
  auto v = parse_exact_number(node.Scalar());
  if (!v) fail(node, field, "'" + node.Scalar() + "' is not a number (write decimals, fractions a/b or multiples of pi)");
  return *v;
}

// Walks the whole document once so that {symbol: X, value: V} declarations can be referenced
// ({symbol: X}) from anywhere, and so that a symbol declared twice is caught.
void Reader::collect_symbols(const YAML::Node& node, const std::string& where) {
  if (node.IsMap()) {
    YAML::Node sym = node["symbol"];
    if (sym.IsDefined() && node["value"].IsDefined()) {
      std::string name = identifier(sym, where + ".symbol");
      static const std::set<std::string> reserved = {"pi", "Pi", "I", "E"};
      if (reserved.count(name) || (name.size() >= 2 && (name[0] == 'c' || name[0] == 's' || name[0] == 'q') &&
                                   std::all_of(name.begin() + 1, name.end(), ::isdigit)) ||
          name.rfind("qd", 0) == 0)
        fail(sym, where + ".symbol", "the name '" + name + "' is reserved for coordinates and trigonometric terms");
      if (robot_.symbols.count(name)) fail(sym, where + ".symbol", "symbol '" + name + "' is defined twice");
      ex v = number(node["value"], where + ".value");
      if (!is_exact_real(v)) fail(node["value"], where + ".value", "value must be an exact number");
      robot_.symbols.emplace(name, GiNaC::symbol(name));
      robot_.symbol_defaults.emplace(name, v);
      robot_.symbol_order.push_back(name);
      return;
    }
    for (const auto& kv : node) collect_symbols(kv.second, yaml::field_path(where, key_name(kv.first, where)));
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) collect_symbols(node[i], where + "[" + std::to_string(i) + "]");
  }
}

Parameter Reader::parameter(const YAML::Node& node, const std::string& field) const {
  if (node.IsMap()) {
    check_keys(node, field, {"symbol", "value"});
    std::string name = identifier(require(node, field, "symbol"), field + ".symbol");
    auto it = robot_.symbols.find(name);
    if (it == robot_.symbols.end()) fail(node, field, "symbol '" + name + "' is used but never given a value ({symbol: " + name + ", value: ...})");
    return Parameter{robot_.symbol_defaults.at(name), name, it->second};
  }
  return constant(number(node, field));
}

Vector3P Reader::vector3(const YAML::Node& node, const std::string& field, bool angles) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected a list of 3 numbers [x, y, z]");
  Vector3P v;
  for (std::size_t i = 0; i < 3; ++i) {
    v[i] = parameter(node[i], field + "[" + std::to_string(i) + "]");
    if (!angles) continue;
    // Rotations are built exactly from numeric angles (generator/symbolic/rotation.hpp), as in DH rows.
    if (v[i].symbol) fail(node[i], field + "[" + std::to_string(i) + "]", "rotation angles must be numbers, not design symbols");
    v[i] = constant(snap_angle_to_pi_multiple(v[i].value));
  }
  return v;
}

std::array<ex, 3> Reader::axis(const YAML::Node& node, const std::string& field, bool planar) const {
  std::size_t n = planar ? 2 : 3;
  if (!node.IsSequence() || node.size() != n)
    fail(node, field, planar ? "expected a planar axis [x, y]" : "expected a list of 3 numbers [x, y, z]");
  std::array<ex, 3> a{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = number(node[i], field + "[" + std::to_string(i) + "]");
    if (!GiNaC::is_a<numeric>(a[i]) || !GiNaC::ex_to<numeric>(a[i]).is_rational()) fail(node[i], field, "axis components must be rational");
  }
  ex norm2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  if (norm2.is_zero()) fail(node, field, "the axis is the zero vector");
  if (norm2 != 1) fail(node, field, "the axis must be a unit vector (its squared norm is " + [&] { std::ostringstream s; s << norm2; return s.str(); }() + ")");
  return a;
}

void Reader::check_mass(const Parameter& p, const YAML::Node& node, const std::string& field, bool allow_zero) const {
  ex v = value_of(p);
  numeric n = GiNaC::ex_to<numeric>(GiNaC::evalf(v));
  if (n < 0) fail(node, field, "mass must not be negative");
  if (!allow_zero && n.is_zero()) fail(node, field, "mass must be positive");
}

void Reader::check_spatial_inertia(const std::array<Parameter, 6>& in, const YAML::Node& node,
                                   const std::string& field) const {
  GiNaC::matrix I(3, 3);
  ex v[6];
  for (int i = 0; i < 6; ++i) v[i] = value_of(in[i]);
  // [ixx, iyy, izz, ixy, ixz, iyz]
  I = GiNaC::matrix{{v[0], v[3], v[4]}, {v[3], v[1], v[5]}, {v[4], v[5], v[2]}};
  auto positive = [](const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)) > 0; };
  auto nonnegative = [](const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)) >= 0; };
  ex m1 = I(0, 0), m2 = I(0, 0) * I(1, 1) - I(0, 1) * I(0, 1), m3 = I.determinant();
  if (!(positive(m1) && positive(m2) && positive(m3)))
    fail(node, field, "inertia tensor is not positive definite");
  // Triangle inequality of the principal moments <=> the second-moment matrix
  // S = tr(I)/2 * 1 - I is positive semidefinite (all principal minors >= 0).
  ex half_trace = (v[0] + v[1] + v[2]) / 2;
  GiNaC::matrix S = GiNaC::ex_to<GiNaC::matrix>((half_trace * GiNaC::unit_matrix(3) - I).evalm());
  bool psd = true;
  for (int i = 0; i < 3; ++i) psd = psd && nonnegative(S(i, i));
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) psd = psd && nonnegative(S(i, i) * S(j, j) - S(i, j) * S(i, j));
  psd = psd && nonnegative(S.determinant());
  if (!psd) fail(node, field, "inertia tensor violates the triangle inequality of principal moments (no physical body has it)");
}

JointPlacement Reader::read_placement(const YAML::Node& node, const std::string& field, bool planar) const {
  JointPlacement p;
  p.xyz = {constant(0), constant(0), constant(0)};
  p.rpy = p.xyz;
  p.axis = {0, 0, 1};
  if (!node.IsDefined() || node.IsNull()) return p;
  if (planar) {
    check_keys(node, field, {"xyz", "rpy"});
    fail(node, field, "a planar description places joints with l, r and r0, not xyz/rpy");
  }
  check_keys(node, field, {"xyz", "rpy"});
  if (node["xyz"].IsDefined()) p.xyz = vector3(node["xyz"], field + ".xyz");
  if (node["rpy"].IsDefined()) p.rpy = vector3(node["rpy"], field + ".rpy", true);
  return p;
}

void Reader::read_base(const YAML::Node& node) {
  bool planar = robot_.geometry == Geometry::planar;
  robot_.base.line = line_of(node);
  if (!node.IsDefined() || node.IsNull()) fail(node, "base", "missing required field 'base'");
  if (planar) check_keys(node, "base", {"mode", "m", "I", "r0", "l0", "actuated"});
  else check_keys(node, "base", {"mode", "mass", "inertia", "actuated"});
  std::string mode = scalar(require(node, "base", "mode"), "base.mode");
  if (mode == "fixed" || mode == "free-flying") robot_.base.mode = BaseMode::fixed;
  else if (mode == "floating") robot_.base.mode = BaseMode::floating;
  else if (mode == "free-floating") robot_.base.mode = BaseMode::free_floating;
  else if (mode == "attitude-controlled" || mode == "reaction-wheel") robot_.base.mode = BaseMode::attitude_controlled;
  else fail(node["mode"], "base.mode", "unknown base mode '" + mode + "' (expected fixed, floating, free-floating or attitude-controlled)");

  InertialData& in = robot_.base.inertial;
  in.mass = constant(0);
  in.com = {constant(0), constant(0), constant(0)};
  for (auto& p : in.inertia) p = constant(0);
  bool moving = robot_.base.mode != BaseMode::fixed;
  if (planar) {
    robot_.mount.xyz = {constant(0), constant(0), constant(0)};
    robot_.mount.rpy = robot_.mount.xyz;
    robot_.mount.axis = {0, 0, 1};
    if (node["r0"].IsDefined()) robot_.mount.xyz[0] = parameter(node["r0"], "base.r0");
    else if (moving) fail(node, "base.r0", "missing required field 'r0' (distance from the spacecraft CM to joint 1)");
    if (moving) {
      in.mass = parameter(require(node, "base", "m"), "base.m");
      check_mass(in.mass, node["m"], "base.m", false);
      in.inertia[2] = parameter(require(node, "base", "I"), "base.I");
      if (GiNaC::ex_to<numeric>(GiNaC::evalf(value_of(in.inertia[2]))) <= 0) fail(node["I"], "base.I", "inertia must be positive");
    }
  } else if (moving) {
    in.mass = parameter(require(node, "base", "mass"), "base.mass");
    check_mass(in.mass, node["mass"], "base.mass", false);
    YAML::Node inertia = require(node, "base", "inertia");
    if (!inertia.IsSequence() || inertia.size() != 6) fail(inertia, "base.inertia", "expected [ixx, iyy, izz, ixy, ixz, iyz]");
    for (int i = 0; i < 6; ++i) in.inertia[i] = parameter(inertia[i], "base.inertia[" + std::to_string(i) + "]");
    check_spatial_inertia(in.inertia, inertia, "base.inertia");
  }
  if (YAML::Node act = node["actuated"]; act.IsDefined()) {
    if (robot_.base.mode != BaseMode::floating) fail(act, "base.actuated", "only a floating base has actuated base coordinates");
    if (!act.IsMap()) fail(act, "base.actuated", "expected a mapping coordinate: true|false");
    std::set<std::string> names = planar ? std::set<std::string>{"x0", "y0", "theta0"}
                                         : std::set<std::string>{"x0", "y0", "z0", "rx0", "ry0", "rz0"};
    check_keys(act, "base.actuated", names);
    for (const auto& kv : act) {
      const std::string name = key_name(kv.first, "base.actuated");
      robot_.base.actuated[name] = boolean(kv.second, "base.actuated." + name);
    }
  }
}

MotorDescription Reader::read_motor(const YAML::Node& node, const std::string& field, bool planar) const {
  if (planar) check_keys(node, field, {"n", "k", "b", "m", "I"});
  else check_keys(node, field, {"n", "k", "b", "m", "I", "I_transverse"});
  MotorDescription m;
  auto positive = [&](const char* key, bool allow_zero) {
    Parameter p = parameter(require(node, field, key), field + "." + key);
    numeric v = GiNaC::ex_to<numeric>(GiNaC::evalf(value_of(p)));
    if (v < 0 || (!allow_zero && v.is_zero()))
      fail(node[key], field + "." + key, allow_zero ? "must not be negative" : "must be positive");
    return p;
  };
  m.gear_ratio = positive("n", false);
  m.stiffness = positive("k", false);
  m.damping = positive("b", true);
  m.rotor_mass = positive("m", true);
  m.rotor_inertia = positive("I", false);
  m.rotor_inertia_transverse = node["I_transverse"].IsDefined() ? positive("I_transverse", true) : constant(0);
  return m;
}

// A DH-table row (dh_parameters.hpp). The joint variable's column holds its name (theta: q1, or
// r: q3 / d: q3 for a prismatic joint), or {joint: q1, offset: -pi/2}; the other columns are
// numbers or design symbols. Angles must be numbers.
void Reader::read_dh_row(const YAML::Node& node, const std::string& field, LinkDescription& link) {
  if (!dh_convention_) fail(node, field, "a DH-table link needs the top-level dh_convention: standard | modified");
  bool modified = *dh_convention_ == DhConvention::modified;
  const char* x_key = modified ? "d" : "a";
  const char* z_key = modified ? "r" : "d";
  check_keys(node, field, modified ? std::set<std::string>{"alpha", "d", "theta", "r"} : std::set<std::string>{"theta", "d", "a", "alpha"});
  DhRow row;
  int variables = 0;
  // Reads one column; returns true when it is the joint variable.
  auto column = [&](const char* key, Parameter& out, bool angle) {
    YAML::Node v = require(node, field, key);
    std::string f = field + "." + key;
    bool is_variable = false;
    std::optional<std::string> name;
    if (v.IsScalar() && !parse_exact_number(v.Scalar())) name = identifier(v, f);
    if (v.IsMap() && v["joint"].IsDefined()) {
      check_keys(v, f, {"joint", "offset"});
      name = identifier(v["joint"], f + ".joint");
    }
    if (name) {
      is_variable = true;
      ++variables;
      link.joint_name = *name;
      out = (v.IsMap() && v["offset"].IsDefined()) ? parameter(v["offset"], f + ".offset") : constant(0);
    } else {
      out = parameter(v, f);
    }
    if (angle) {
      if (out.symbol) fail(v, f, "DH angles must be numbers, not design symbols");
      out = constant(dh_angle(snap_angle_to_pi_multiple(out.value)));
    }
    return is_variable;
  };
  column("alpha", row.alpha, true);
  column(x_key, row.along_x, false);
  bool revolute = column("theta", row.theta, true);
  bool prismatic = column(z_key, row.along_z, false);
  if (variables != 1 || (!revolute && !prismatic))
    fail(node, field, std::string("exactly one column names the joint variable: theta (revolute) or ") + z_key + " (prismatic)");
  row.type = revolute ? JointType::revolute : JointType::prismatic;
  link.joint_type = row.type;
  dh_rows_.push_back(row);
}

// Khalil's link-origin inertial parameters {XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M}: the tensor
// about the frame origin and the first moments; converted to CM form (parallel-axis theorem).
void Reader::read_link_origin_inertial(const YAML::Node& node, const std::string& field, InertialData& in) const {
  check_keys(node, field, {"XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"});
  auto get = [&](const char* key) { return parameter(require(node, field, key), field + "." + key); };
  std::array<Parameter, 6> at_origin{get("XX"), get("XY"), get("XZ"), get("YY"), get("YZ"), get("ZZ")};
  Vector3P moments{get("MX"), get("MY"), get("MZ")};
  Parameter mass = get("M");
  check_mass(mass, node["M"], field + ".M", false);
  in = inertial_from_link_origin(at_origin, moments, mass, robot_.default_substitution());
  check_spatial_inertia(in.inertia, node, field + " (inertia about the CM)");
}

void Reader::read_drive_and_load(const YAML::Node& node, const std::string& field, LinkDescription& link) const {
  auto nonnegative = [&](const YAML::Node& v, const std::string& f) {
    Parameter p = parameter(v, f);
    if (GiNaC::ex_to<numeric>(GiNaC::evalf(value_of(p))) < 0) fail(v, f, "must not be negative");
    return p;
  };
  if (YAML::Node v = node["rotor_inertia"]; v.IsDefined()) link.rotor_inertia = nonnegative(v, field + ".rotor_inertia");
  if (YAML::Node v = node["friction"]; v.IsDefined()) {
    check_keys(v, field + ".friction", {"viscous", "coulomb"});
    if (v["viscous"].IsDefined()) link.viscous_friction = nonnegative(v["viscous"], field + ".friction.viscous");
    if (v["coulomb"].IsDefined()) link.coulomb_friction = nonnegative(v["coulomb"], field + ".friction.coulomb");
  }
  if (YAML::Node v = node["external_wrench"]; v.IsDefined()) {
    if (!v.IsSequence() || v.size() != 6) fail(v, field + ".external_wrench", "expected [fx, fy, fz, mx, my, mz]");
    std::array<Parameter, 6> w;
    for (int k = 0; k < 6; ++k) w[k] = parameter(v[k], field + ".external_wrench[" + std::to_string(k) + "]");
    link.external_wrench = w;
  }
}

// Joint placements from the DH rows; a standard table's inertial data and tool point are written
// in the DH frames D_i and move to the link frames L_i (dh_parameters.hpp).
void Reader::apply_dh_table() {
  if (!dh_convention_) return;
  if (dh_rows_.size() != robot_.links.size()) fail_line(0, "links", "either every link is a DH-table row (dh: ...) or none is");
  GiNaC::exmap defaults = robot_.default_substitution();
  for (std::size_t i = 0; i < dh_rows_.size(); ++i) {
    LinkDescription& link = robot_.links[i];
    if (*dh_convention_ == DhConvention::modified) {
      link.placement = modified_dh_placement(dh_rows_[i]);
      continue;
    }
    link.placement = standard_dh_placement(i == 0 ? nullptr : &dh_rows_[i - 1], dh_rows_[i]);
    FrameOffset offset = standard_dh_frame_offset(dh_rows_[i]);
    link.inertial = inertial_to_link_frame(link.inertial, offset, defaults);
    if (i + 1 == dh_rows_.size()) robot_.tip = point_to_link_frame(robot_.tip, offset, defaults);
  }
}

void Reader::read_links(const YAML::Node& links) {
  bool planar = robot_.geometry == Geometry::planar;
  if (!links.IsDefined() || links.IsNull()) fail_line(0, "links", "missing required field 'links'");
  if (!links.IsSequence()) fail(links, "links", "expected a list of links");
  if (links.size() == 0) fail(links, "links", "the chain has no links (zero-length chain)");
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
      check_keys(node, f, {"name", "joint", "l", "r", "m", "I", "actuated", "motor", "rotor_inertia", "friction", "external_wrench"});
    }
    else check_keys(node, f, {"name", "joint", "mass", "com", "inertia", "actuated", "motor", "dh", "inertial_at_origin",
                              "rotor_inertia", "friction", "external_wrench"});
    read_drive_and_load(node, f, link);
    if (YAML::Node motor = node["motor"]; motor.IsDefined()) link.motor = read_motor(motor, f + ".motor", planar);
    link.name = node["name"].IsDefined() ? identifier(node["name"], f + ".name") : "link" + std::to_string(i + 1);
    // joint: "q1" or {name, type, xyz, rpy, axis}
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
    static const std::set<std::string> base_names = {"x0", "y0", "z0", "theta0", "rx0", "ry0", "rz0"};
    if (base_names.count(link.joint_name)) fail(joint, f + ".joint", "'" + link.joint_name + "' is reserved for base coordinates");

    InertialData& in = link.inertial;
    in.com = {constant(0), constant(0), constant(0)};
    for (auto& p : in.inertia) p = constant(0);
    if (planar) {
      in.mass = parameter(require(node, f, "m"), f + ".m");
      check_mass(in.mass, node["m"], f + ".m", true);
      in.com[0] = parameter(require(node, f, "l"), f + ".l");
      in.inertia[2] = parameter(require(node, f, "I"), f + ".I");
      if (GiNaC::ex_to<numeric>(GiNaC::evalf(value_of(in.inertia[2]))) < 0) fail(node["I"], f + ".I", "inertia must not be negative");
      Parameter r = node["r"].IsDefined() ? parameter(node["r"], f + ".r") : constant(0);
      if (!node["r"].IsDefined() && i + 1 < links.size()) fail(node, f + ".r", "missing required field 'r' (distance from the CM to the next joint)");
      // Joint i+1 sits l_i + r_i along link i's x axis (paper 1, Fig. 3 convention).
      if (i > 0) {
        const Parameter& l_prev = robot_.links.back().inertial.com[0];
        const Parameter& r_prev = planar_r_.back();
        link.placement.xyz[0] = Parameter{l_prev.value + r_prev.value, std::nullopt, l_prev.expr + r_prev.expr};
      }
      planar_r_.push_back(r);
      if (node["actuated"].IsDefined()) link.actuated = boolean(node["actuated"], f + ".actuated");
      read_drive_and_load(node, f, link);
      robot_.links.push_back(link);
      continue;
    }
    if (YAML::Node dh = node["dh"]; dh.IsDefined()) {
      if (joint.IsDefined()) fail(joint, f + ".joint", "a DH link names its joint variable in the table (theta: q1, or r: q1 / d: q1 for a prismatic joint)");
      names.erase(link.joint_name);  // the default name q<i> inserted above
      read_dh_row(dh, f + ".dh", link);
      if (!names.insert(link.joint_name).second) fail(dh, f + ".dh", "joint name '" + link.joint_name + "' is used twice");
      if (base_names.count(link.joint_name)) fail(dh, f + ".dh", "'" + link.joint_name + "' is reserved for base coordinates");
    } else if (dh_convention_) {
      fail(node, f + ".dh", "either every link is a DH-table row (dh: ...) or none is");
    }
    if (YAML::Node origin = node["inertial_at_origin"]; origin.IsDefined()) {
      for (const char* key : {"mass", "com", "inertia"})
        if (node[key].IsDefined()) fail(node[key], f + "." + key, "give either mass/com/inertia or inertial_at_origin, not both");
      read_link_origin_inertial(origin, f + ".inertial_at_origin", in);
    } else {
    in.mass = parameter(require(node, f, "mass"), f + ".mass");
    check_mass(in.mass, node["mass"], f + ".mass", true);
    in.com = vector3(require(node, f, "com"), f + ".com");
    YAML::Node inertia = require(node, f, "inertia");
    if (!inertia.IsSequence() || inertia.size() != 6) fail(inertia, f + ".inertia", "expected [ixx, iyy, izz, ixy, ixz, iyz]");
    for (int k = 0; k < 6; ++k) in.inertia[k] = parameter(inertia[k], f + ".inertia[" + std::to_string(k) + "]");
    check_spatial_inertia(in.inertia, inertia, f + ".inertia");
    }
    if (node["actuated"].IsDefined()) link.actuated = boolean(node["actuated"], f + ".actuated");
    robot_.links.push_back(link);
  }
}

RobotDescription Reader::read_root(const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) fail_line(0, "", "the file is empty");
  check_keys(root, "", {"robot", "description", "geometry", "base", "mount", "links", "gravity", "end_effector", "motor_model", "dh_convention"});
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
  if (YAML::Node g = root["gravity"]; g.IsDefined()) {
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
  return std::move(robot_);
}

}  // namespace

RobotDescription parse_robot_description_yaml(const std::string& yaml_text, const std::string& file_name) {
  Reader reader(file_name);
  return reader.guarded([&] { return reader.read(yaml_text); });
}

RobotDescription parse_robot_description_node(const YAML::Node& root, const std::string& file_name) {
  Reader reader(file_name);
  return reader.guarded([&] { return reader.read_root(root); });
}

}  // namespace recoverdyn
