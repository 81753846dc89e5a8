#include "generator/cli/sweep_template.hpp"

#include "generated/registry.hpp"
#include "generator/compile/robot_cache.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace recoverdyn::cli {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string strip(const std::string& s, const std::string& suffix) {
  return ends_with(s, suffix) ? s.substr(0, s.size() - suffix.size()) : s;
}

// "set_points.q1_deg" -> {set_points, q1_deg}; "terms[0].kp" -> {terms, [0], kp} (an index as
// its decimal text with a leading '[').
std::vector<std::string> path_segments(const std::string& path) {
  std::vector<std::string> out;
  std::string item;
  for (std::size_t k = 0; k <= path.size(); ++k) {
    const char c = k < path.size() ? path[k] : '.';
    if (c == '.' || c == '[') {
      if (!item.empty()) out.push_back(item);
      item = c == '[' ? "[" : "";
    } else if (c != ']') {
      item += c;
    }
  }
  return out;
}

bool is_index(const std::string& segment, std::size_t& index) {
  if (segment.empty() || segment[0] != '[' || segment.size() < 2) return false;
  if (!std::all_of(segment.begin() + 1, segment.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) return false;
  index = static_cast<std::size_t>(std::stoul(segment.substr(1)));
  return true;
}

// True when every step of `segments` exists under `node` and ends at a value (const access:
// a missing key is never created).
bool path_exists(const YAML::Node& node, const std::vector<std::string>& segments, std::size_t at = 0) {
  if (at == segments.size()) return node.IsScalar();
  std::size_t index = 0;
  if (is_index(segments[at], index)) {
    if (!node.IsSequence() || index >= node.size()) return false;
    return path_exists(node[index], segments, at + 1);
  }
  if (!node.IsMap() || !node[segments[at]].IsDefined()) return false;
  return path_exists(node[segments[at]], segments, at + 1);
}

void set_path(YAML::Node node, const std::vector<std::string>& segments, std::size_t at, const std::string& value) {
  std::size_t index = 0;
  if (at + 1 == segments.size()) {
    if (is_index(segments[at], index)) node[index] = value;
    else node[segments[at]] = value;
    return;
  }
  if (is_index(segments[at], index)) set_path(node[index], segments, at + 1, value);
  else set_path(node[segments[at]], segments, at + 1, value);
}

}  // namespace

SweepTemplate::SweepTemplate() = default;
SweepTemplate::~SweepTemplate() = default;
SweepTemplate::SweepTemplate(SweepTemplate&&) noexcept = default;
SweepTemplate& SweepTemplate::operator=(SweepTemplate&&) noexcept = default;

void SweepTemplate::load(SweepSpec& spec, const YAML::Node& where, const yaml::FieldReader& reader) {
  scenario_line_ = yaml::line_of(where);
  YAML::Node robot = spec.scenario["robot"];
  if (!robot.IsDefined() || !robot.IsScalar()) reader.fail(where, "scenario.robot", "the scenario names no robot");
  std::filesystem::path path(robot.Scalar());
  if (path.is_relative()) path = std::filesystem::path(spec.scenario_file).parent_path() / path;
  robot_file_ = std::filesystem::absolute(path).lexically_normal().string();
  spec.scenario["robot"] = robot_file_;
  cache_ = std::make_unique<compile::RobotCache>();
  compile::RobotCache* cache = cache_.get();
  runtime::KernelLookup first = [cache](const runtime::RobotReference& r) -> const runtime::KernelTable* {
    if (!r.name.empty())
      if (const runtime::KernelTable* builtin = generated::builtin_registry().find(r.name)) return builtin;
    return &cache->load(r.file, [](const std::string& line) { std::cerr << line << "\n"; });
  };
  runtime::Scenario s;
  try {
    YAML::Emitter out;
    out << spec.scenario;
    s = runtime::parse_scenario(out.c_str(), spec.scenario_file, first);
  } catch (const InputError& e) {
    reader.fail(where, "scenario", std::string("the template is no scenario: ") + e.what());
  }
  kernels_ = s.kernels;
  robot_name_ = s.robot_name;
  model_ = std::make_unique<runtime::RobotModel>(*kernels_);
}

std::vector<std::string> SweepTemplate::joints() const {
  std::vector<std::string> out;
  const bool moving_base = model_->base() != runtime::BaseKind::fixed;
  for (const auto& name : model_->coordinate_names()) {
    if (moving_base && (name == "x0" || name == "y0" || name == "z0" || name == "theta0")) continue;
    out.push_back(name);
  }
  return out;
}

void SweepTemplate::check_input(const SweptInput& in, const std::string& field, const YAML::Node& node,
                                const yaml::FieldReader& reader) const {
  auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? std::string("none") : out;
  };
  switch (in.kind) {
    case SweptInput::Kind::parameter: {
      const auto& names = model_->parameter_names();
      if (std::find(names.begin(), names.end(), in.key) == names.end())
        reader.fail(node, field, "unknown parameter '" + in.key + "': not a design parameter of robot " + robot_name_ +
                                     " (" + list(names) + ")");
      return;
    }
    case SweptInput::Kind::initial: {
      const std::string name = strip(strip(in.key, "_deg"), "_dot");
      const bool base_angle = model_->free_floating() && model_->planar() && name == "theta0";
      if (!base_angle && model_->index_of(name) < 0)
        reader.fail(node, field, "unknown initial key '" + in.key + "' (a coordinate of robot " + robot_name_ + ": " +
                                     list(model_->coordinate_names()) + ", with optional _dot and/or _deg)");
      return;
    }
    case SweptInput::Kind::controller:
      return;  // checked against the template by the caller's spec (validate_controller_path)
  }
}

void SweepTemplate::validate_first_case(const SweepSpec& spec, const yaml::FieldReader& reader) const {
  for (const auto& in : spec.inputs)
    if (in.kind == SweptInput::Kind::controller &&
        !path_exists(static_cast<const YAML::Node&>(spec.scenario)["controller"], path_segments(in.key)))
      reader.fail_line(in.line, "vary.controller." + in.key,
                       "the template's controller has no value '" + in.key +
                           "' (a path such as kp, set_points.q1_deg or terms[0].kp)");
  try {
    case_scenario(spec, case_inputs(spec, 0));
  } catch (const InputError& e) {
    reader.fail_line(scenario_line_, "scenario", std::string("case 0 is no scenario: ") + e.what());
  }
}

std::string SweepTemplate::case_scenario_text(const SweepSpec& spec, const CaseInputs& c) {
  YAML::Node s = YAML::Clone(spec.scenario);
  s["scenario"] = fmt::format("{}_case{}", spec.name, c.index);
  for (const char* section : {"parameters", "initial"})
    if (!s[section].IsMap()) s[section] = YAML::Node(YAML::NodeType::Map);
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    const SweptInput& in = spec.inputs[k];
    const std::string v = number_text(c.values[k].value);
    switch (in.kind) {
      case SweptInput::Kind::parameter: s["parameters"][in.key] = v; break;
      case SweptInput::Kind::initial: s["initial"][in.key] = v; break;
      case SweptInput::Kind::controller: set_path(s["controller"], path_segments(in.key), 0, v); break;
    }
  }
  if (spec.failed_swept) {
    YAML::Node failed(YAML::NodeType::Sequence);
    for (const auto& j : c.failed) failed.push_back(j);
    failed.SetStyle(YAML::EmitterStyle::Flow);
    s["failed_joints"] = failed;
  }
  YAML::Emitter out;
  out << s;
  return std::string(out.c_str()) + "\n";
}

runtime::KernelLookup SweepTemplate::lookup() const {
  const runtime::KernelTable* table = kernels_;
  return [table](const runtime::RobotReference&) { return table; };
}

runtime::Scenario SweepTemplate::case_scenario(const SweepSpec& spec, const CaseInputs& inputs) const {
  return runtime::parse_scenario(case_scenario_text(spec, inputs), spec.scenario_file, lookup());
}

}  // namespace recoverdyn::cli
