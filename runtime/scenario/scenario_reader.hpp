// The scenario reader shared by the scenario's source files: scenario.cpp reads the robot, the
// parameters, the failed joints, the initial state and the integrator; scenario_controller.cpp
// reads the `controller:` section (every law and its reference). Internal to runtime/scenario.
#pragma once

#include "runtime/scenario/scenario.hpp"

#include "support/yaml/field_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>

namespace recoverdyn::runtime::scenario_reading {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

inline bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline std::string strip(const std::string& s, const std::string& suffix) {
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
  // Paper 2: flexible joints (motor coordinates) and the motor-level laws.
  std::set<int> initial_given_;  // coordinates whose initial angle the file sets
  std::set<int> initial_rate_given_;
  void complete_flexible_initial_state();
  Vector link_gains(const YAML::Node& node, const std::string& field) const;
  void read_reference(const YAML::Node& node);
  void read_motor_pid(const YAML::Node& node);
  void read_feedback_linearization(const YAML::Node& node);
};

}  // namespace recoverdyn::runtime::scenario_reading
