#include "runtime/scenario/scenario.hpp"

#include "support/yaml/field_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace recoverdyn::runtime {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string strip(const std::string& s, const std::string& suffix) {
  return ends_with(s, suffix) ? s.substr(0, s.size() - suffix.size()) : s;
}

class Reader : public yaml::FieldReader {
 public:
  Reader(std::string file, KernelLookup lookup) : FieldReader(std::move(file)), lookup_(std::move(lookup)) {}
  Scenario read(const std::string& source);

  void raise(int line, const std::string& field, const std::string& reason) const override {
    throw ScenarioError(file(), line, field, reason);
  }

 private:
  KernelLookup lookup_;
  Scenario s_;
  std::unique_ptr<RobotModel> model_;

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number");
    const std::string text = node.Scalar();
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || text.empty()) fail(node, field, "'" + text + "' is not a number");
    if (!std::isfinite(v)) fail(node, field, "'" + text + "' is not finite");
    return v;
  }
  double positive(const YAML::Node& node, const std::string& field) const {
    double v = number(node, field);
    if (!(v > 0)) fail(node, field, fmt::format("must be positive (got {})", node.Scalar()));
    return v;
  }
  double non_negative(const YAML::Node& node, const std::string& field) const {
    double v = number(node, field);
    if (v < 0) fail(node, field, fmt::format("must not be negative (got {})", node.Scalar()));
    return v;
  }
  std::string text(const YAML::Node& node, const std::string& field) const { return scalar(node, field); }
  // A value keyed `name` (radians / metres) or `name_deg` (degrees); the key decides.
  double angle_value(const std::string& key, const YAML::Node& node, const std::string& field) const {
    double v = number(node, field);
    return ends_with(key, "_deg") ? v * kDegree : v;
  }
  int coordinate(const YAML::Node& node, const std::string& field, const std::string& name) const {
    int i = model_->index_of(name);
    if (i < 0) fail(node, field, "'" + name + "' is not a coordinate of robot " + s_.robot_name + " (" + coordinate_list() + ")");
    return i;
  }
  std::string coordinate_list() const {
    std::string out;
    for (const auto& c : model_->coordinate_names()) out += (out.empty() ? "" : ", ") + c;
    return out;
  }

  void read_robot(const YAML::Node& root);
  void read_parameters(const YAML::Node& node);
  void read_failed(const YAML::Node& root);
  void read_initial(const YAML::Node& node);
  void read_integrator(const YAML::Node& node);
  void read_controller(const YAML::Node& node);
  void read_pd(const YAML::Node& node);
  void read_recovery(const YAML::Node& node);
  // Issue 6 (paper 2).
  std::set<int> initial_given_;  // coordinates whose initial angle the file sets
  std::set<int> initial_rate_given_;
  void complete_flexible_initial_state();
  Vector link_gains(const YAML::Node& node, const std::string& field) const;
  void read_reference(const YAML::Node& node);
  void read_motor_pid(const YAML::Node& node);
  void read_feedback_linearization(const YAML::Node& node);
};

Scenario Reader::read(const std::string& source) {
  const YAML::Node root = parse(source);
  if (!root.IsMap()) fail(root, "", "a scenario is a YAML mapping (scenario:, robot:, controller:, ...)");
  check_keys(root, "", {"scenario", "description", "robot", "parameters", "failed_joints", "controller", "initial",
                        "duration", "output_period", "integrator"});
  s_.file = file();
  s_.name = root["scenario"].IsDefined() ? text(root["scenario"], "scenario")
                                         : std::filesystem::path(file()).stem().string();
  if (root["description"].IsDefined()) s_.description = text(root["description"], "description");
  read_robot(root);
  if (root["parameters"].IsDefined()) read_parameters(root["parameters"]);
  read_failed(root);
  s_.setup.q0 = Vector::Zero(model_->dof());
  s_.setup.qd0 = Vector::Zero(model_->dof());
  if (root["initial"].IsDefined()) read_initial(root["initial"]);
  complete_flexible_initial_state();
  s_.setup.duration = positive(require(root, "", "duration"), "duration");
  s_.setup.output_period = positive(require(root, "", "output_period"), "output_period");
  if (s_.setup.output_period > s_.setup.duration)
    fail(root["output_period"], "output_period", "longer than the duration");
  if (root["integrator"].IsDefined()) read_integrator(root["integrator"]);
  read_controller(require(root, "", "controller"));
  return std::move(s_);
}

void Reader::read_robot(const YAML::Node& root) {
  YAML::Node node = require(root, "", "robot");
  const std::string given = text(node, "robot");
  std::filesystem::path path(given);
  if (path.is_relative()) path = std::filesystem::path(file()).parent_path() / path;
  s_.robot_file = path.lexically_normal().string();
  std::error_code ec;
  if (std::filesystem::exists(s_.robot_file, ec) && !std::filesystem::is_regular_file(s_.robot_file, ec))
    // a directory or a device is no description (and /dev/zero would never end)
    fail(node, "robot", "robot description '" + s_.robot_file + "' is not a regular file (paths are relative to the scenario file)");
  std::ifstream in(s_.robot_file);
  if (!in) fail(node, "robot", "cannot open robot description '" + s_.robot_file + "' (paths are relative to the scenario file)");
  YAML::Node robot;
  try {
    robot = YAML::LoadFile(s_.robot_file);
  } catch (const YAML::Exception& e) {
    fail(node, "robot", "robot description '" + s_.robot_file + "' is not valid YAML: " + e.msg);
  }
  if (!robot.IsMap() || !robot["robot"].IsDefined() || !robot["robot"].IsScalar())
    fail(node, "robot", "'" + s_.robot_file + "' has no `robot:` name");
  s_.robot_name = robot["robot"].Scalar();
  s_.kernels = lookup_ ? lookup_(RobotReference{s_.robot_name, s_.robot_file}) : nullptr;
  if (!s_.kernels)
    fail(node, "robot", "robot '" + s_.robot_name + "' has no generated kernels in this build (generated/" +
                            s_.robot_name + "/); run `recoverdyn generate` for it and rebuild");
  try {
    model_ = std::make_unique<RobotModel>(*s_.kernels);
  } catch (const std::invalid_argument& e) {
    fail(node, "robot", e.what());
  }
}

// Design parameters of the robot's kernels (the description's symbols), set for this run only:
// the kernels take them at every call, so nothing is regenerated.
void Reader::read_parameters(const YAML::Node& node) {
  if (!node.IsMap()) fail(node, "parameters", "expected a mapping of design parameters, e.g. {l2: 0.3}");
  const auto& names = model_->parameter_names();
  for (const auto& kv : node) {
    const std::string name = key_name(kv.first, "parameters");
    const std::string field = "parameters." + name;
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      fail(kv.first, field, "'" + name + "' is not a design parameter of robot " + s_.robot_name +
                                (list.empty() ? " (it has none: every value is folded into its kernels)"
                                              : " (" + list + ")"));
    }
    for (const auto& [previous, value] : s_.parameters)
      if (previous == name) fail(kv.first, field, "set twice");
    const double value = number(kv.second, field);
    s_.parameters.emplace_back(name, value);
    model_->set_parameter(name, value);
  }
}

void Reader::read_failed(const YAML::Node& root) {
  YAML::Node node = root["failed_joints"];
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) fail(node, "failed_joints", "expected a list of joint names, e.g. [q2]");
  const bool moving_base_coordinates = model_->base() == BaseKind::floating;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string field = fmt::format("failed_joints[{}]", k);
    const std::string name = text(node[k], field);
    int i = coordinate(node[k], field, name);
    if (moving_base_coordinates && (name == "x0" || name == "y0" || name == "theta0"))
      fail(node[k], field, "'" + name + "' is a base coordinate, not a joint");
    for (int j : s_.setup.failed_joints)
      if (j == i) fail(node[k], field, "'" + name + "' is listed twice");
    s_.setup.failed_joints.push_back(i);
    s_.failed_joints.push_back(name);
  }
}

void Reader::read_initial(const YAML::Node& node) {
  if (!node.IsMap()) fail(node, "initial", "expected a mapping such as {q1_deg: 30, q2: 0.5, q1_dot: 0}");
  const bool planar_free = model_->free_floating() && model_->planar();
  const bool spatial_free = model_->free_floating() && !model_->planar();
  bool attitude_given = false;
  for (const auto& kv : node) {
    const std::string key = key_name(kv.first, "initial");
    const std::string field = "initial." + key;
    const std::string base_name = strip(key, "_deg");
    if (planar_free && base_name == "theta0") {
      s_.setup.base_angle0 = angle_value(key, kv.second, field);
      continue;
    }
    if (spatial_free && (base_name == "base_rpy" || key == "base_quaternion")) {
      if (attitude_given) fail(kv.first, field, "give the base attitude once (base_rpy, base_rpy_deg or base_quaternion)");
      attitude_given = true;
      if (!kv.second.IsSequence() || kv.second.size() != (key == "base_quaternion" ? 4u : 3u))
        fail(kv.second, field, key == "base_quaternion" ? "expected [w, x, y, z]" : "expected [roll, pitch, yaw]");
      if (key == "base_quaternion") {
        Eigen::Quaterniond qb(number(kv.second[0], field), number(kv.second[1], field), number(kv.second[2], field),
                              number(kv.second[3], field));
        if (qb.norm() < 1e-12) fail(kv.second, field, "a zero quaternion is no attitude");
        s_.setup.base_attitude0 = qb.normalized();
      } else {
        double r = angle_value(key, kv.second[0], field), p = angle_value(key, kv.second[1], field),
               y = angle_value(key, kv.second[2], field);
        // R = Rz(yaw) Ry(pitch) Rx(roll), the descriptions' rpy convention.
        s_.setup.base_attitude0 = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX());
      }
      continue;
    }
    const bool rate = ends_with(base_name, "_dot");
    const std::string coordinate_name = strip(base_name, "_dot");
    if (model_->index_of(coordinate_name) < 0) {
      std::string allowed = "each coordinate (" + coordinate_list() + ") with optional _dot and/or _deg suffix";
      if (planar_free) allowed += ", theta0[_deg]";
      if (spatial_free) allowed += ", base_rpy[_deg] or base_quaternion";
      fail(kv.first, field, "unknown key '" + key + "' (expected " + allowed + ")");
    }
    int i = model_->index_of(coordinate_name);
    (rate ? s_.setup.qd0 : s_.setup.q0)[i] = angle_value(key, kv.second, field);
    (rate ? initial_rate_given_ : initial_given_).insert(i);
  }
}

void Reader::read_integrator(const YAML::Node& node) {
  check_keys(node, "integrator", {"method", "abs_tol", "rel_tol", "max_step", "initial_step", "step"});
  IntegratorSettings& st = s_.setup.integrator;
  if (node["method"].IsDefined()) {
    const std::string m = text(node["method"], "integrator.method");
    if (m == "dopri5") st.method = IntegratorMethod::dormand_prince_5_4;
    else if (m == "rk4") st.method = IntegratorMethod::rk4_fixed;
    else if (m == "rosenbrock4" || m == "cvode_bdf") {
      s_.setup.stiff.enabled = true;
      s_.setup.stiff.method = m == "rosenbrock4" ? StiffMethod::rosenbrock4 : StiffMethod::cvode_bdf;
    }
    else fail(node["method"], "integrator.method", "unknown method '" + m + "' (expected dopri5, rk4, rosenbrock4 or cvode_bdf)");
  }
  if (s_.setup.stiff.enabled) {
    // Stiff closed loops (paper 2): RODAS through odeint's rosenbrock4 (finite-difference
    // Jacobian) or SUNDIALS CVODE BDF (dense direct solver).
    StiffIntegratorSettings& stiff = s_.setup.stiff;
    if (node["step"].IsDefined()) fail(node["step"], "integrator.step", "a fixed step belongs to method: rk4");
    if (node["abs_tol"].IsDefined()) stiff.abs_tol = positive(node["abs_tol"], "integrator.abs_tol");
    if (node["rel_tol"].IsDefined()) stiff.rel_tol = non_negative(node["rel_tol"], "integrator.rel_tol");
    if (node["max_step"].IsDefined()) stiff.max_step = positive(node["max_step"], "integrator.max_step");
    if (node["initial_step"].IsDefined()) stiff.initial_step = positive(node["initial_step"], "integrator.initial_step");
    return;
  }
  if (node["abs_tol"].IsDefined()) st.abs_tol = positive(node["abs_tol"], "integrator.abs_tol");
  if (node["rel_tol"].IsDefined()) st.rel_tol = non_negative(node["rel_tol"], "integrator.rel_tol");
  if (node["max_step"].IsDefined()) st.max_step = positive(node["max_step"], "integrator.max_step");
  if (node["initial_step"].IsDefined()) st.initial_step = positive(node["initial_step"], "integrator.initial_step");
  if (node["step"].IsDefined()) {
    if (st.method != IntegratorMethod::rk4_fixed) fail(node["step"], "integrator.step", "a fixed step belongs to method: rk4");
    st.fixed_step = positive(node["step"], "integrator.step");
    if (st.fixed_step > s_.setup.output_period)
      fail(node["step"], "integrator.step", "longer than the output period");
  }
  if (st.method == IntegratorMethod::rk4_fixed && (node["abs_tol"].IsDefined() || node["rel_tol"].IsDefined()))
    fail(node["abs_tol"].IsDefined() ? node["abs_tol"] : node["rel_tol"], "integrator",
         "tolerances belong to method: dopri5 (rk4 takes a fixed step)");
}

void Reader::read_controller(const YAML::Node& node) {
  if (!node.IsMap()) fail(node, "controller", "expected a mapping with a `law` (none, pd, recovery)");
  const std::string law = text(require(node, "controller", "law"), "controller.law");
  if (law == "none") {
    check_keys(node, "controller", {"law"});
    s_.law = ControlLaw::none;
  } else if (law == "pd") {
    read_pd(node);
  } else if (law == "recovery") {
    read_recovery(node);
  } else if (law == "motor_pid") {
    read_motor_pid(node);
  } else if (law == "feedback_linearization") {
    read_feedback_linearization(node);
  } else {
    fail(node["law"], "controller.law", "unknown law '" + law + "' (expected none, pd (paper 1 eq. 23), recovery (eq. 12), "
                                        "motor_pid (paper 2 eq. 34) or feedback_linearization (paper 2 eq. 45))");
  }
}

// Flexible joints: a motor angle (rate) the file does not give starts at its link's value, so
// that the drive springs start undeflected.
void Reader::complete_flexible_initial_state() {
  if (!model_->flexible()) return;
  for (int k = 0; k < model_->motor_count(); ++k) {
    const int link = model_->first_link_coordinate() + k, motor = model_->first_motor_coordinate() + k;
    if (!initial_given_.count(motor)) s_.setup.q0[motor] = s_.setup.q0[link];
    if (!initial_rate_given_.count(motor)) s_.setup.qd0[motor] = s_.setup.qd0[link];
  }
}

// One gain per link coordinate: a number for all, or a list in coordinate order.
Vector Reader::link_gains(const YAML::Node& node, const std::string& field) const {
  const int n = model_->motor_count();
  Vector g(n);
  if (node.IsScalar()) {
    g.setConstant(non_negative(node, field));
    return g;
  }
  if (!node.IsSequence() || static_cast<int>(node.size()) != n)
    fail(node, field, fmt::format("expected a number or a list of {} gains (one per joint)", n));
  for (int k = 0; k < n; ++k) g[k] = non_negative(node[static_cast<std::size_t>(k)], fmt::format("{}[{}]", field, k));
  return g;
}

void Reader::read_reference(const YAML::Node& node) {
  const std::string where = "controller.reference";
  if (!node.IsMap()) fail(node, where, "expected a mapping with a `type` (quintic or circle)");
  const std::string type = text(require(node, where, "type"), where + ".type");
  ReferenceSpec& r = s_.reference;
  const int n = model_->motor_count(), first = model_->first_link_coordinate();
  if (type == "quintic") {
    check_keys(node, where, {"type", "goal", "goal_deg", "start_time", "duration"});
    r.kind = ReferenceSpec::Kind::quintic;
    r.quintic.start = s_.setup.q0.segment(first, n);
    r.quintic.goal = r.quintic.start;
    const bool degrees = node["goal_deg"].IsDefined();
    if (degrees == node["goal"].IsDefined()) fail(node, where, "give goal (rad) or goal_deg");
    const YAML::Node goal = degrees ? node["goal_deg"] : node["goal"];
    const std::string gfield = where + (degrees ? ".goal_deg" : ".goal");
    if (!goal.IsMap()) fail(goal, gfield, "expected a mapping {q1: ..., q2: ...} over the link coordinates");
    for (const auto& kv : goal) {
      const std::string name = key_name(kv.first, gfield);
      const int i = coordinate(kv.first, gfield + "." + name, name);
      if (i < first || i >= first + n) fail(kv.first, gfield + "." + name, "'" + name + "' is not a link coordinate");
      r.quintic.goal[i - first] = number(kv.second, gfield + "." + name) * (degrees ? kDegree : 1.0);
    }
    if (node["start_time"].IsDefined()) r.quintic.profile.start_time = non_negative(node["start_time"], where + ".start_time");
    r.quintic.profile.duration = positive(require(node, where, "duration"), where + ".duration");
  } else if (type == "circle") {
    check_keys(node, where, {"type", "centre", "radius", "start_angle", "start_angle_deg", "revolutions", "start_time",
                             "duration", "path_gain", "start_on_path", "singular_threshold"});
    if (!model_->free_floating() || !model_->planar())
      fail(node["type"], where + ".type", "an end-effector circle needs a planar free-floating robot");
    r.kind = ReferenceSpec::Kind::circle;
    const YAML::Node c = require(node, where, "centre");
    if (!c.IsSequence() || c.size() != 2) fail(c, where + ".centre", "expected [x, y] (m)");
    r.circle.centre = Eigen::Vector2d(number(c[0], where + ".centre"), number(c[1], where + ".centre"));
    r.circle.radius = positive(require(node, where, "radius"), where + ".radius");
    if (node["start_angle"].IsDefined()) r.circle.start_angle = number(node["start_angle"], where + ".start_angle");
    if (node["start_angle_deg"].IsDefined())
      r.circle.start_angle = number(node["start_angle_deg"], where + ".start_angle_deg") * kDegree;
    if (node["revolutions"].IsDefined()) r.circle.revolutions = number(node["revolutions"], where + ".revolutions");
    if (node["start_time"].IsDefined()) r.circle.profile.start_time = non_negative(node["start_time"], where + ".start_time");
    r.circle.profile.duration = positive(require(node, where, "duration"), where + ".duration");
    if (node["path_gain"].IsDefined()) r.path_gain = non_negative(node["path_gain"], where + ".path_gain");
    if (node["singular_threshold"].IsDefined())
      r.singular_threshold = positive(node["singular_threshold"], where + ".singular_threshold");
    r.theta0 = s_.setup.base_angle0;
    const bool on_path = !node["start_on_path"].IsDefined() || boolean(node["start_on_path"], where + ".start_on_path");
    if (on_path) {
      // The initial link angles are a guess: Newton puts the end effector on the circle's start.
      FreeFloatingPathReference path(*model_, r.circle, r.theta0, r.path_gain, r.singular_threshold);
      try {
        const Vector start = path.start_configuration(s_.setup.q0);
        for (int k = 0; k < n; ++k) {
          s_.setup.q0[first + k] = start[first + k];
          if (model_->flexible()) s_.setup.q0[model_->first_motor_coordinate() + k] = start[model_->first_motor_coordinate() + k];
        }
      } catch (const std::runtime_error& e) {
        fail(node, where + ".start_on_path", e.what());
      }
    }
  } else {
    fail(node["type"], where + ".type", "unknown reference '" + type + "' (expected quintic or circle)");
  }
}

void Reader::read_motor_pid(const YAML::Node& node) {
  check_keys(node, "controller", {"law", "kp", "kd", "ki", "reference", "reaction_wheel"});
  if (!model_->flexible()) fail(node["law"], "controller.law", "motor_pid (paper 2 eq. 34) needs motors on the joints");
  s_.law = ControlLaw::motor_pid;
  MotorPidGains& g = s_.motor_pid;
  g.kp = link_gains(require(node, "controller", "kp"), "controller.kp");
  g.kd = link_gains(require(node, "controller", "kd"), "controller.kd");
  g.ki = link_gains(require(node, "controller", "ki"), "controller.ki");
  read_reference(require(node, "controller", "reference"));
  if (s_.reference.kind != ReferenceSpec::Kind::quintic)
    fail(node["reference"], "controller.reference", "the motor PID follows a joint-space (quintic) reference");
  if (YAML::Node w = node["reaction_wheel"]; w.IsDefined()) {
    check_keys(w, "controller.reaction_wheel", {"kp", "kd", "ki", "set_point", "set_point_deg"});
    if (!model_->attitude_controlled())
      fail(w, "controller.reaction_wheel", "a reaction wheel (eq. 41b) needs base mode attitude-controlled");
    ReactionWheelGains rw;
    rw.kp = non_negative(require(w, "controller.reaction_wheel", "kp"), "controller.reaction_wheel.kp");
    rw.kd = non_negative(require(w, "controller.reaction_wheel", "kd"), "controller.reaction_wheel.kd");
    rw.ki = non_negative(require(w, "controller.reaction_wheel", "ki"), "controller.reaction_wheel.ki");
    if (w["set_point"].IsDefined()) rw.set_point = number(w["set_point"], "controller.reaction_wheel.set_point");
    if (w["set_point_deg"].IsDefined())
      rw.set_point = number(w["set_point_deg"], "controller.reaction_wheel.set_point_deg") * kDegree;
    g.reaction_wheel = rw;
  }
}

void Reader::read_feedback_linearization(const YAML::Node& node) {
  check_keys(node, "controller", {"law", "kp", "kd", "ki", "reference", "singular_threshold"});
  if (!model_->flexible())
    fail(node["law"], "controller.law", "feedback_linearization (paper 2 eq. 45) needs motors on the joints");
  if (model_->first_link_coordinate() != 0)
    fail(node["law"], "controller.law", "feedback_linearization (eq. 45) needs a fixed or free-floating base");
  s_.law = ControlLaw::feedback_linearization;
  FeedbackLinearizationGains& g = s_.feedback_linearization;
  g.kp = link_gains(require(node, "controller", "kp"), "controller.kp");
  g.kd = link_gains(require(node, "controller", "kd"), "controller.kd");
  g.ki = link_gains(require(node, "controller", "ki"), "controller.ki");
  if (node["singular_threshold"].IsDefined())
    g.singular_threshold = positive(node["singular_threshold"], "controller.singular_threshold");
  read_reference(require(node, "controller", "reference"));
}

void Reader::read_pd(const YAML::Node& node) {
  check_keys(node, "controller", {"law", "terms"});
  s_.law = ControlLaw::pd;
  YAML::Node terms = require(node, "controller", "terms");
  if (!terms.IsSequence() || terms.size() == 0)
    fail(terms, "controller.terms", "expected a list of {torque, error, kp, kd, set_point[_deg]}");
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const YAML::Node t = terms[k];
    const std::string where = fmt::format("controller.terms[{}]", k);
    check_keys(t, where, {"torque", "error", "kp", "kd", "set_point", "set_point_deg", "sign"});
    PdTerm term;
    const std::string torque = text(require(t, where, "torque"), where + ".torque");
    term.torque_joint = coordinate(t["torque"], where + ".torque", torque);
    for (int f : s_.setup.failed_joints)
      if (f == term.torque_joint)
        fail(t["torque"], where + ".torque", "'" + torque + "' has failed: its torque is 0 (choose a working joint)");
    const std::string error = t["error"].IsDefined() ? text(t["error"], where + ".error") : torque;
    term.error_coordinate = coordinate(t["error"].IsDefined() ? t["error"] : t["torque"], where + ".error", error);
    term.kp = non_negative(require(t, where, "kp"), where + ".kp");
    term.kd = non_negative(require(t, where, "kd"), where + ".kd");
    if (t["set_point"].IsDefined() && t["set_point_deg"].IsDefined())
      fail(t["set_point_deg"], where + ".set_point_deg", "give set_point or set_point_deg, not both");
    if (t["set_point"].IsDefined()) term.set_point = number(t["set_point"], where + ".set_point");
    if (t["set_point_deg"].IsDefined()) term.set_point = number(t["set_point_deg"], where + ".set_point_deg") * kDegree;
    if (t["sign"].IsDefined()) {
      term.sign = number(t["sign"], where + ".sign");
      if (term.sign != 1 && term.sign != -1) fail(t["sign"], where + ".sign", "must be 1 or -1");
    }
    s_.pd_terms.push_back(term);
  }
}

void Reader::read_recovery(const YAML::Node& node) {
  check_keys(node, "controller", {"law", "sacrificed", "kp", "kd", "set_points", "singular_threshold"});
  s_.law = ControlLaw::recovery;
  if (s_.setup.failed_joints.size() != 1)
    fail(node["law"], "controller.law", "the recovery law (paper 1 eq. 12) drives exactly one failed joint; failed_joints lists " +
                                            std::to_string(s_.setup.failed_joints.size()));
  RecoveryGains& g = s_.recovery;
  g.failed_joint = s_.setup.failed_joints.front();
  const std::string sacrificed = text(require(node, "controller", "sacrificed"), "controller.sacrificed");
  g.sacrificed_joint = coordinate(node["sacrificed"], "controller.sacrificed", sacrificed);
  if (g.sacrificed_joint == g.failed_joint)
    fail(node["sacrificed"], "controller.sacrificed", "the sacrificed joint j must differ from the failed joint i");
  if (model_->base() == BaseKind::floating)
    fail(node["law"], "controller.law", "the recovery law needs a fixed or free-floating base (all coordinates joints)");
  std::vector<int> z;
  for (int m = 0; m < model_->dof(); ++m)
    if (m != g.sacrificed_joint) z.push_back(m);
  const auto nz = static_cast<Eigen::Index>(z.size());
  auto gains = [&](const char* key) {
    const std::string field = std::string("controller.") + key;
    YAML::Node v = require(node, "controller", key);
    Vector out(nz);
    if (v.IsScalar()) {
      out.setConstant(positive(v, field));
      return out;
    }
    if (!v.IsMap()) fail(v, field, "expected a number or a mapping {coordinate: gain} over z (all coordinates but the sacrificed one)");
    std::set<int> seen;
    for (const auto& kv : v) {
      const std::string name = key_name(kv.first, field);
      int i = coordinate(kv.first, field + "." + name, name);
      auto it = std::find(z.begin(), z.end(), i);
      if (it == z.end()) fail(kv.first, field + "." + name, "'" + name + "' is the sacrificed joint, not in z");
      out[it - z.begin()] = positive(kv.second, field + "." + name);
      seen.insert(i);
    }
    for (int m : z)
      if (!seen.count(m)) fail(v, field, "no gain for z coordinate '" + model_->coordinate_names()[m] + "'");
    return out;
  };
  g.kp = gains("kp");
  g.kd = gains("kd");
  // z coordinates without a set point hold their initial value.
  g.z_set_point.resize(nz);
  for (Eigen::Index k = 0; k < nz; ++k) g.z_set_point[k] = s_.setup.q0[z[static_cast<std::size_t>(k)]];
  if (YAML::Node sp = node["set_points"]; sp.IsDefined()) {
    if (!sp.IsMap()) fail(sp, "controller.set_points", "expected a mapping such as {q1_deg: 60}");
    for (const auto& kv : sp) {
      const std::string key = key_name(kv.first, "controller.set_points");
      const std::string name = strip(key, "_deg"), field = "controller.set_points." + key;
      int i = coordinate(kv.first, field, name);
      auto it = std::find(z.begin(), z.end(), i);
      if (it == z.end())
        fail(kv.first, field, "'" + name + "' is the sacrificed joint: it goes where the law takes it (eq. 16)");
      g.z_set_point[it - z.begin()] = angle_value(key, kv.second, field);
    }
  }
  if (node["singular_threshold"].IsDefined())
    g.singular_threshold = positive(node["singular_threshold"], "controller.singular_threshold");
}

}  // namespace

void apply_parameters(const Scenario& scenario, RobotModel& model) {
  for (const auto& [name, value] : scenario.parameters) model.set_parameter(name, value);
}

Scenario parse_scenario(const std::string& text, const std::string& file, const KernelLookup& lookup) {
  Reader reader(file, lookup);
  return reader.guarded([&] { return reader.read(text); });
}

Scenario load_scenario(const std::string& path, const KernelLookup& lookup) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, 0, "", "cannot open scenario file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scenario(buffer.str(), path, lookup);
}

std::unique_ptr<Controller> make_controller(const Scenario& scenario, const RobotModel& model) {
  switch (scenario.law) {
    case ControlLaw::none: return std::make_unique<ZeroTorqueController>(model.dof());
    case ControlLaw::pd: return std::make_unique<PdController>(model, scenario.pd_terms);
    case ControlLaw::recovery: return std::make_unique<RecoveryController>(model, scenario.recovery);
    case ControlLaw::motor_pid:
    case ControlLaw::feedback_linearization: {
      std::shared_ptr<const LinkReference> reference;
      const ReferenceSpec& r = scenario.reference;
      if (r.kind == ReferenceSpec::Kind::circle)
        reference = std::make_shared<FreeFloatingPathReference>(model, r.circle, r.theta0, r.path_gain, r.singular_threshold);
      else
        reference = std::make_shared<QuinticLinkReference>(r.quintic);
      if (scenario.law == ControlLaw::motor_pid) return std::make_unique<MotorPidController>(model, scenario.motor_pid, reference);
      return std::make_unique<FeedbackLinearizationController>(model, scenario.feedback_linearization, reference);
    }
  }
  return nullptr;
}

}  // namespace recoverdyn::runtime
