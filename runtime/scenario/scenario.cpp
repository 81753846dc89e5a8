#include "runtime/scenario/scenario.hpp"
#include "runtime/scenario/scenario_reader.hpp"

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

namespace scenario_reading {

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
  if (ends_with(s_.robot_file, ".urdf")) {
    // A bare URDF names its robot in XML the runtime does not read: the lookup builds its
    // kernels from the file (a fixed base at the root link) and the table carries the name.
    // Errors in the URDF come from its reader, with the URDF's own file and line.
    s_.kernels = lookup_ ? lookup_(RobotReference{"", s_.robot_file}) : nullptr;
    if (!s_.kernels)
      fail(node, "robot", "'" + s_.robot_file + "' is a URDF: its kernels are generated and compiled at run time " +
                              "(recoverdyn simulate), and this lookup has none; name an overlay or a description " +
                              "of a built-in robot instead");
    s_.robot_name = s_.kernels->name ? s_.kernels->name : "";
  } else {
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
  }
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
  check_keys(node, "integrator", {"method", "abs_tol", "rel_tol", "max_step", "initial_step", "step", "jacobian"});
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
    // Stiff closed loops (paper 2): RODAS through odeint's rosenbrock4 or SUNDIALS CVODE BDF
    // (dense direct solver), with the exact closed-loop Jacobian or finite differences.
    StiffIntegratorSettings& stiff = s_.setup.stiff;
    if (node["jacobian"].IsDefined()) {
      const std::string j = text(node["jacobian"], "integrator.jacobian");
      if (j == "analytic") stiff.jacobian = StiffJacobian::analytic;
      else if (j == "finite_difference") stiff.jacobian = StiffJacobian::finite_difference;
      else fail(node["jacobian"], "integrator.jacobian", "unknown Jacobian '" + j + "' (expected analytic or finite_difference)");
    }
    if (node["step"].IsDefined()) fail(node["step"], "integrator.step", "a fixed step belongs to method: rk4");
    if (node["abs_tol"].IsDefined()) stiff.abs_tol = positive(node["abs_tol"], "integrator.abs_tol");
    if (node["rel_tol"].IsDefined()) stiff.rel_tol = non_negative(node["rel_tol"], "integrator.rel_tol");
    if (node["max_step"].IsDefined()) stiff.max_step = positive(node["max_step"], "integrator.max_step");
    if (node["initial_step"].IsDefined()) stiff.initial_step = positive(node["initial_step"], "integrator.initial_step");
    return;
  }
  if (node["jacobian"].IsDefined())
    fail(node["jacobian"], "integrator.jacobian", "a Jacobian belongs to the stiff methods (rosenbrock4, cvode_bdf)");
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

}  // namespace scenario_reading

using scenario_reading::Reader;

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
