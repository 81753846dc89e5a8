// The `controller:` section of a scenario (docs/scenario_format.md): the law and its gains,
// set points and reference. Paper 1: none, pd (eq. 23), recovery (eq. 12); paper 2: motor_pid
// (eqs. 34, 41b) and feedback_linearization (eq. 45) with a quintic or circle reference.
#include "runtime/scenario/scenario_reader.hpp"

#include <algorithm>
#include <set>
#include <vector>

namespace recoverdyn::runtime::scenario_reading {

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

}  // namespace recoverdyn::runtime::scenario_reading
