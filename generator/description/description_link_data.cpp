// The optional parts of a YAML description: the base (mode, inertial data, actuation), joint
// motors (paper 2), DH-table rows and their placements, Khalil's link-origin inertial
// parameters, and drive and load data.
#include "generator/description/description_yaml_reader.hpp"

#include "generator/description/exact_number.hpp"

namespace recoverdyn::description_reading {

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

}  // namespace recoverdyn::description_reading
