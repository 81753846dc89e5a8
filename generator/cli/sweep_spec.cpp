#include "generator/cli/sweep_spec.hpp"

#include "generator/cli/sweep_template.hpp"
#include "generator/description/exact_number.hpp"
#include "support/yaml/field_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace recoverdyn::cli {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

class SpecReader : public yaml::FieldReader {
 public:
  SpecReader(std::string file, std::size_t max_cases_override)
      : FieldReader(std::move(file)), max_cases_override_(max_cases_override) {}
  void raise(int line, const std::string& field, const std::string& reason) const override {
    throw SweepSpecError(file(), line, field, reason);
  }
  SweepSpec read(const std::string& text);

 private:
  std::size_t max_cases_override_ = 0;
  SweepSpec s_;
  std::shared_ptr<SweepTemplate> owned_ = std::make_shared<SweepTemplate>();
  SweepTemplate& template_ = *owned_;

  double number(const YAML::Node& node, const std::string& field) const {
    const std::string t = scalar(node, field, "expected a number");
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || t.empty() || !std::isfinite(v)) fail(node, field, "'" + t + "' is not a finite number");
    return v;
  }
  std::size_t count(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (v != std::floor(v) || v < 0 || v > 1e9) fail(node, field, "expected a whole number of at least 0");
    return static_cast<std::size_t>(v);
  }
  // An exact value: the decimal (or p/q) text as written.
  std::string exact(const YAML::Node& node, const std::string& field) const {
    const std::string t = scalar(node, field, "expected a number");
    if (!parse_exact_number(t)) fail(node, field, "'" + t + "' is not a number");
    return t;
  }
  SweptInput values(const YAML::Node& node, const std::string& field, bool exact_needed);
  void read_scenario(const YAML::Node& node);
  void read_vary(const YAML::Node& node);
  void read_failed(const YAML::Node& node);
  void read_metrics(const YAML::Node& node);
};

SweepSpec SpecReader::read(const std::string& text) {
  const YAML::Node root = parse(text);
  if (!root.IsMap()) fail(root, "", "a sweep is a YAML mapping (sweep:, scenario:, vary:, ...)");
  check_keys(root, "", {"sweep", "description", "scenario", "vary", "combine", "seed", "draws", "max_cases", "metrics",
                        "tolerance", "tolerance_deg", "rate_tolerance"});
  s_.file = file();
  s_.name = root["sweep"].IsDefined() ? scalar(root["sweep"], "sweep") : std::filesystem::path(file()).stem().string();
  read_scenario(require(root, "", "scenario"));
  if (root["combine"].IsDefined()) {
    const std::string c = scalar(root["combine"], "combine");
    if (c != "product" && c != "zip") fail(root["combine"], "combine", "'" + c + "' is not product or zip");
    s_.zip = c == "zip";
  }
  if (root["seed"].IsDefined()) s_.seed = count(root["seed"], "seed");
  if (root["draws"].IsDefined()) {
    s_.draws = count(root["draws"], "draws");
    if (s_.draws == 0) fail(root["draws"], "draws", "empty: at least one draw");
  }
  if (root["max_cases"].IsDefined()) {
    s_.max_cases = count(root["max_cases"], "max_cases");
    s_.max_cases_line = yaml::line_of(root["max_cases"]);
  }
  if (max_cases_override_) s_.max_cases = max_cases_override_;
  if (root["tolerance"].IsDefined() && root["tolerance_deg"].IsDefined())
    fail(root["tolerance_deg"], "tolerance_deg", "give tolerance (rad) or tolerance_deg, not both");
  if (root["tolerance"].IsDefined()) s_.tolerance = number(root["tolerance"], "tolerance");
  if (root["tolerance_deg"].IsDefined()) s_.tolerance = number(root["tolerance_deg"], "tolerance_deg") * kDegree;
  if (root["rate_tolerance"].IsDefined()) s_.rate_tolerance = number(root["rate_tolerance"], "rate_tolerance");
  read_metrics(root["metrics"]);
  if (root["vary"].IsDefined()) read_vary(root["vary"]);
  const bool any_random = std::any_of(s_.inputs.begin(), s_.inputs.end(), [](const SweptInput& i) { return i.random; });
  if (any_random && s_.draws == 0) fail(root, "draws", "random inputs need `draws: N` (how many draws)");
  if (!any_random && s_.draws > 0) fail(root["draws"], "draws", "no input is random ({random: [low, high]})");
  if (s_.zip) {
    std::size_t n = 0;
    auto check = [&](std::size_t size, int line, const std::string& field) {
      if (n == 0) n = size;
      else if (size != n) fail_line(line, field, fmt::format("combine: zip needs equal sizes ({} here, {} before)", size, n));
    };
    for (const auto& in : s_.inputs)
      if (!in.random) check(in.values.size(), in.line, in.column);
    if (s_.failed_swept) check(s_.failed.size(), s_.failed_line, "vary.failed");
    if (s_.draws) check(s_.draws, yaml::line_of(root["draws"]), "draws");
  }
  // The product's size, without overflow.
  double product = 1;
  for (const auto& in : s_.inputs)
    if (!in.random) product *= static_cast<double>(in.values.size());
  if (s_.failed_swept) product *= static_cast<double>(s_.failed.size());
  if (s_.draws) product *= static_cast<double>(s_.draws);
  const std::size_t cases = case_count(s_);
  if (s_.zip ? static_cast<double>(cases) > static_cast<double>(s_.max_cases) : product > static_cast<double>(s_.max_cases))
    fail_line(s_.max_cases_line ? s_.max_cases_line : yaml::line_of(root["vary"]), s_.max_cases_line ? "max_cases" : "vary",
              fmt::format("{:.0f} cases, more than the limit {} (raise max_cases, or pass --max-cases)",
                          s_.zip ? static_cast<double>(cases) : product, s_.max_cases));
  template_.validate_first_case(s_, *this);
  return std::move(s_);
}

void SpecReader::read_scenario(const YAML::Node& node) {
  if (node.IsMap()) {
    s_.scenario = YAML::Clone(node);
    s_.scenario_file = file();
  } else {
    std::filesystem::path path(scalar(node, "scenario", "expected a scenario file or an inline scenario mapping"));
    if (path.is_relative()) path = std::filesystem::path(file()).parent_path() / path;
    s_.scenario_file = path.lexically_normal().string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s_.scenario_file, ec))
      fail(node, "scenario", "cannot open scenario '" + s_.scenario_file + "' (paths are relative to the sweep file)");
    try {
      s_.scenario = YAML::LoadFile(s_.scenario_file);
    } catch (const YAML::Exception& e) {
      fail(node, "scenario", "'" + s_.scenario_file + "' is not valid YAML: " + e.msg);
    }
    if (!s_.scenario.IsMap()) fail(node, "scenario", "'" + s_.scenario_file + "' is not a scenario mapping");
  }
  template_.load(s_, node, *this);
  s_.scenario_template = owned_;
}

SweptInput SpecReader::values(const YAML::Node& node, const std::string& field, bool exact_needed) {
  SweptInput in;
  in.line = yaml::line_of(node);
  if (node.IsSequence()) {
    if (node.size() == 0) fail(node, field, "empty list: no values");
    for (std::size_t k = 0; k < node.size(); ++k) {
      const std::string f = fmt::format("{}[{}]", field, k);
      in.values.push_back({number(node[k], f), exact_needed ? exact(node[k], f) : ""});
    }
    return in;
  }
  if (node.IsMap() && node["random"].IsDefined()) {
    check_keys(node, field, {"random"});
    const YAML::Node r = node["random"];
    if (!r.IsSequence() || r.size() != 2) fail(r, field + ".random", "expected [low, high]");
    in.random = true;
    in.low = number(r[0], field + ".random[0]");
    in.high = number(r[1], field + ".random[1]");
    if (!(in.low < in.high)) fail(r, field + ".random", "empty range: low must be below high");
    return in;
  }
  if (node.IsMap()) {
    check_keys(node, field, {"from", "to", "count"});
    const YAML::Node from = require(node, field, "from"), to = require(node, field, "to");
    const std::size_t n = count(require(node, field, "count"), field + ".count");
    if (n == 0) fail(node["count"], field + ".count", "empty range: count is 0");
    const double a = number(from, field + ".from"), b = number(to, field + ".to");
    if (n > 1 && a == b) fail(node, field, "empty range: from equals to with count > 1");
    // Exact points a + k (b - a) / (n - 1); the double is the nearest to the exact value.
    const GiNaC::ex ea = *parse_exact_number(exact(from, field + ".from"));
    const GiNaC::ex eb = *parse_exact_number(exact(to, field + ".to"));
    for (std::size_t k = 0; k < n; ++k) {
      const GiNaC::ex point = n == 1 ? ea : (ea + (eb - ea) * GiNaC::numeric(static_cast<long>(k), static_cast<long>(n - 1))).expand();
      std::ostringstream text;
      text << point;
      const double v = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(point)).to_double();
      in.values.push_back({v, text.str()});
    }
    return in;
  }
  const double v = number(node, field);
  in.values.push_back({v, exact_needed ? exact(node, field) : ""});
  return in;
}

void SpecReader::read_vary(const YAML::Node& node) {
  check_keys(node, "vary", {"parameters", "failed", "initial", "controller"});
  for (const auto& section : node) {
    const std::string name = key_name(section.first, "vary");
    if (name == "failed") {
      read_failed(section.second);
      continue;
    }
    if (!section.second.IsMap()) fail(section.second, "vary." + name, "expected a mapping of swept values");
    for (const auto& kv : section.second) {
      const std::string key = key_name(kv.first, "vary." + name);
      const std::string field = "vary." + name + "." + key;
      SweptInput in = values(kv.second, field, name == "parameters");
      in.kind = name == "parameters" ? SweptInput::Kind::parameter
                                     : name == "initial" ? SweptInput::Kind::initial : SweptInput::Kind::controller;
      in.key = key;
      in.line = yaml::line_of(kv.first);
      template_.check_input(in, field, kv.first, *this);
      for (const auto& other : s_.inputs)
        if (other.kind == in.kind && other.key == in.key) fail(kv.first, field, "swept twice");
      s_.inputs.push_back(in);
    }
  }
  // CSV columns: the key's last segment (l2, q1_deg), or the whole path where two would clash.
  for (auto& in : s_.inputs) {
    const auto dot = in.key.find_last_of('.');
    in.column = dot == std::string::npos ? in.key : in.key.substr(dot + 1);
  }
  for (auto& in : s_.inputs) {
    int same = 0;
    for (const auto& other : s_.inputs) same += other.column == in.column;
    if (same > 1 || in.column == "case" || in.column == "failed" || in.column == "verdict")
      in.column = (in.kind == SweptInput::Kind::initial ? "initial." : in.kind == SweptInput::Kind::controller ? "controller." : "") + in.key;
  }
  std::stable_partition(s_.inputs.begin(), s_.inputs.end(), [](const SweptInput& i) { return !i.random; });
}

void SpecReader::read_failed(const YAML::Node& node) {
  s_.failed_swept = true;
  s_.failed_line = yaml::line_of(node);
  const std::vector<std::string> joints = template_.joints();
  if (node.IsScalar()) {
    const std::string mode = node.Scalar();
    if (mode == "each") {
      for (const auto& j : joints) s_.failed.push_back({j});
    } else if (mode == "pairs") {
      for (std::size_t a = 0; a < joints.size(); ++a)
        for (std::size_t b = a + 1; b < joints.size(); ++b) s_.failed.push_back({joints[a], joints[b]});
    } else {
      fail(node, "vary.failed", "'" + mode + "' is not each, pairs or a list of joints");
    }
    if (s_.failed.empty()) fail(node, "vary.failed", "the robot has no joint to fail");
    return;
  }
  if (!node.IsSequence() || node.size() == 0) fail(node, "vary.failed", "expected each, pairs, or a non-empty list such as [q1, [q1, q2]]");
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string field = fmt::format("vary.failed[{}]", k);
    std::vector<std::string> set;
    auto add = [&](const YAML::Node& n, const std::string& f) {
      const std::string j = scalar(n, f, "expected a joint name");
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) {
        std::string list;
        for (const auto& name : joints) list += (list.empty() ? "" : ", ") + name;
        fail(n, f, "'" + j + "' is not a joint of robot " + template_.robot_name() + " (" + list + ")");
      }
      if (std::find(set.begin(), set.end(), j) != set.end()) fail(n, f, "'" + j + "' is listed twice");
      set.push_back(j);
    };
    if (node[k].IsSequence()) {
      if (node[k].size() == 0) fail(node[k], field, "an empty failure set");
      for (std::size_t m = 0; m < node[k].size(); ++m) add(node[k][m], fmt::format("{}[{}]", field, m));
    } else {
      add(node[k], field);
    }
    s_.failed.push_back(set);
  }
}

void SpecReader::read_metrics(const YAML::Node& node) {
  if (!node.IsDefined()) {
    s_.metrics = all_sweep_metrics();
    return;
  }
  // A case that cannot run reports why in stop_reason, so that column is always there.
  if (!node.IsSequence() || node.size() == 0) fail(node, "metrics", "expected a non-empty list of metric names");
  const auto& all = all_sweep_metrics();
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string field = fmt::format("metrics[{}]", k);
    const std::string m = scalar(node[k], field);
    if (std::find(all.begin(), all.end(), m) == all.end()) {
      std::string list;
      for (const auto& a : all) list += (list.empty() ? "" : ", ") + a;
      fail(node[k], field, "unknown metric '" + m + "' (" + list + ")");
    }
    if (std::find(s_.metrics.begin(), s_.metrics.end(), m) != s_.metrics.end()) fail(node[k], field, "listed twice");
    s_.metrics.push_back(m);
  }
  if (std::find(s_.metrics.begin(), s_.metrics.end(), "stop_reason") == s_.metrics.end()) s_.metrics.push_back("stop_reason");
}

}  // namespace

const std::vector<std::string>& all_sweep_metrics() {
  static const std::vector<std::string> all{"reached",       "settle_time",          "max_abs_torque",
                                            "final_rate",    "base_attitude_change", "min_coupling_margin",
                                            "stop_reason",   "momentum_error",       "drift_free"};
  return all;
}

SweepSpec read_sweep_spec(const std::string& path, std::size_t max_cases_override) {
  std::ifstream in(path);
  if (!in) throw SweepSpecError(path, 0, "", "cannot open sweep file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  SpecReader reader(path, max_cases_override);
  return reader.guarded([&] { return reader.read(buffer.str()); });
}

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string number_text(double v) { return fmt::format("{}", v); }

std::size_t case_count(const SweepSpec& s) {
  if (s.zip) {
    if (s.draws) return s.draws;
    if (s.failed_swept) return s.failed.size();
    for (const auto& in : s.inputs)
      if (!in.random) return in.values.size();
    return 1;
  }
  std::size_t n = s.failed_swept ? s.failed.size() : 1;
  for (const auto& in : s.inputs)
    if (!in.random) n *= in.values.size();
  return n * (s.draws ? s.draws : 1);
}

CaseInputs case_inputs(const SweepSpec& s, std::size_t index) {
  CaseInputs c;
  c.index = index;
  c.seed = derived_seed(s.seed, index);
  c.values.resize(s.inputs.size());
  // Mixed radix, the last dimension fastest: failed, then the grid inputs in file order, then
  // the draw (so that every grid point sees the same random draws: common random numbers).
  std::size_t rest = index, draw = index;
  if (!s.zip) {
    if (s.draws) {
      draw = rest % s.draws;
      rest /= s.draws;
    }
    for (std::size_t k = s.inputs.size(); k-- > 0;) {
      const SweptInput& in = s.inputs[k];
      if (in.random) continue;
      c.values[k] = in.values[rest % in.values.size()];
      rest /= in.values.size();
    }
    if (s.failed_swept) c.failed = s.failed[rest % s.failed.size()];
  } else {
    for (std::size_t k = 0; k < s.inputs.size(); ++k)
      if (!s.inputs[k].random) c.values[k] = s.inputs[k].values[index];
    if (s.failed_swept) c.failed = s.failed[index];
  }
  // Random inputs: uniform in [low, high) from the draw's own stream, one number per input.
  std::uint64_t stream = derived_seed(s.seed ^ 0x5eedULL, draw);
  for (std::size_t k = 0; k < s.inputs.size(); ++k) {
    const SweptInput& in = s.inputs[k];
    if (!in.random) continue;
    stream = derived_seed(stream, k);
    const double u = static_cast<double>(stream >> 11) * 0x1.0p-53;
    const double v = in.low + (in.high - in.low) * u;
    c.values[k] = {v, number_text(v)};
  }
  return c;
}

}  // namespace recoverdyn::cli
