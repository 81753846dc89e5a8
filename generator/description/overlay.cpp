#include "generator/description/overlay.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace recoverdyn {

namespace {

int line_of(const YAML::Node& node) {
  return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

[[noreturn]] void fail(const Overlay& o, const YAML::Node& node, const std::string& field, const std::string& why) {
  throw DescriptionError(o.file, line_of(node), field, why);
}

void check_keys(const Overlay& o, const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) {
  if (!map.IsMap()) fail(o, map, where, "expected a mapping (key: value pairs)");
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(o, kv.first, where, "keys must be names");
    const std::string& key = kv.first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(o, kv.first, where.empty() ? key : where + "." + key, "unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

std::string scalar(const Overlay& o, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(o, node, field, "expected a name");
  return node.Scalar();
}

Overlay parse_common(const std::string& text, const std::string& file) {
  Overlay o;
  o.file = file;
  try {
    o.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DescriptionError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
  }
  check_keys(o, o.root, "",
             {"urdf", "robot", "description", "base_link", "end_effector_link", "mimic", "base", "gravity", "motor_model",
              "symbols", "joints", "failed_joints"});
  if (YAML::Node n = o.root["robot"]; n.IsDefined()) o.options.robot_name = scalar(o, n, "robot");
  if (YAML::Node n = o.root["base_link"]; n.IsDefined()) o.options.base_link = scalar(o, n, "base_link");
  if (YAML::Node n = o.root["end_effector_link"]; n.IsDefined()) o.options.end_effector_link = scalar(o, n, "end_effector_link");
  if (YAML::Node n = o.root["mimic"]; n.IsDefined()) {
    auto mode = mimic_joints_from_text(scalar(o, n, "mimic"));
    if (!mode) fail(o, n, "mimic", "expected reject, fixed or independent");
    o.options.mimic = *mode;
  }
  if (YAML::Node base = o.root["base"]; base.IsDefined()) {
    check_keys(o, base, "base", {"mode", "mass", "inertia", "actuated"});
    if (base["mode"].IsDefined()) o.options.base_mode = scalar(o, base["mode"], "base.mode");
  }
  for (const char* key : {"symbols", "joints"})
    if (YAML::Node n = o.root[key]; n.IsDefined() && !n.IsMap()) fail(o, n, key, "expected a mapping");
  if (YAML::Node n = o.root["failed_joints"]; n.IsDefined() && !n.IsSequence())
    fail(o, n, "failed_joints", "expected a list of joint names");
  return o;
}

// The link entry (a node of description["links"]) whose joint or link is called `name`.
std::optional<YAML::Node> find_link(YAML::Node description, const std::string& name, bool by_joint) {
  YAML::Node links = description["links"];
  for (std::size_t i = 0; i < links.size(); ++i) {
    YAML::Node link = links[i];
    std::string key = by_joint ? link["joint"]["name"].Scalar() : link["name"].Scalar();
    if (key == name) return link;
  }
  return std::nullopt;
}

// "link2.com[2]" -> the node holding that number.
void bind_symbol(const Overlay& o, YAML::Node description, const std::string& place, const YAML::Node& value) {
  std::string field = "symbols." + place;
  auto dot = place.find('.');
  if (dot == std::string::npos) fail(o, value, field, "expected <link>.<field>, e.g. link2.mass or link2.com[2]");
  std::string owner = place.substr(0, dot), path = place.substr(dot + 1);
  YAML::Node node;
  if (owner == "base" || owner == "mount" || owner == "end_effector") {
    if (!description[owner].IsDefined()) fail(o, value, field, "the imported description has no " + owner);
    node.reset(description[owner]);
  } else {
    auto link = find_link(description, owner, false);
    if (!link) fail(o, value, field, "no moving link named '" + owner + "'");
    node.reset(*link);
  }
  std::stringstream ss(path);
  std::string token;
  std::vector<std::string> tokens;
  while (std::getline(ss, token, '.')) tokens.push_back(token);
  for (std::size_t t = 0; t < tokens.size(); ++t) {
    std::string key = tokens[t];
    std::optional<std::size_t> index;
    if (auto b = key.find('['); b != std::string::npos) {
      if (key.back() != ']' || b + 2 > key.size() - 1) fail(o, value, field, "malformed index in '" + key + "'");
      std::string digits = key.substr(b + 1, key.size() - b - 2);
      if (digits.empty() || digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos)
        fail(o, value, field, "malformed index in '" + key + "'");
      index = std::stoul(digits);
      key = key.substr(0, b);
    }
    if (!node.IsMap() || !node[key].IsDefined()) fail(o, value, field, "the imported description has no field '" + key + "' there");
    // reset() rebinds the handle; `node = child` would overwrite the parent's content (yaml-cpp).
    node.reset(node[key]);
    if (index) {
      if (!node.IsSequence() || *index >= node.size()) fail(o, value, field, "index out of range");
      node.reset(node[*index]);
    }
  }
  if (!node.IsScalar()) fail(o, value, field, "the place does not hold a number");
  if (!value.IsMap() || !value["symbol"].IsDefined())
    fail(o, value, field, "expected {symbol: NAME, value: V} (or {symbol: NAME} for a symbol declared elsewhere)");
  node = value;  // replaces the number in the description tree
}

}  // namespace

bool is_urdf_overlay(const std::string& yaml_text) {
  // Cheap test first: most descriptions never mention urdf.
  if (yaml_text.find("urdf") == std::string::npos) return false;
  try {
    YAML::Node root = YAML::Load(yaml_text);
    return root.IsMap() && root["urdf"].IsDefined();
  } catch (const YAML::Exception&) {
    return false;
  }
}

Overlay parse_overlay(const std::string& text, const std::string& file) {
  Overlay o = parse_common(text, file);
  YAML::Node urdf = o.root["urdf"];
  if (!urdf.IsDefined()) fail(o, o.root, "urdf", "missing required field 'urdf' (the URDF file this overlay completes)");
  std::string path = scalar(o, urdf, "urdf");
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
  o.urdf_path = p.lexically_normal().string();
  return o;
}

Overlay parse_overlay_for(const std::string& text, const std::string& file, const std::string& urdf_path) {
  Overlay o = parse_common(text, file);
  o.urdf_path = urdf_path;
  return o;
}

void apply_overlay(const Overlay& o, UrdfImport& imported) {
  YAML::Node d = imported.description;
  const YAML::Node& r = o.root;
  if (r["description"].IsDefined()) d["description"] = r["description"];
  if (YAML::Node base = r["base"]; base.IsDefined())
    for (const auto& kv : base) d["base"][kv.first.Scalar()] = kv.second;
  if (r["gravity"].IsDefined()) d["gravity"] = r["gravity"];
  if (r["motor_model"].IsDefined()) d["motor_model"] = r["motor_model"];
  if (YAML::Node joints = r["joints"]; joints.IsDefined()) {
    for (const auto& kv : joints) {
      std::string name = scalar(o, kv.first, "joints");
      auto link = find_link(d, name, true);
      if (!link) fail(o, kv.first, "joints." + name, "the URDF has no moving joint '" + name + "'");
      check_keys(o, kv.second, "joints." + name, {"motor", "actuated", "rotor_inertia", "friction", "external_wrench"});
      for (const auto& entry : kv.second) (*link)[entry.first.Scalar()] = entry.second;
    }
  }
  if (YAML::Node failed = r["failed_joints"]; failed.IsDefined()) {
    for (std::size_t i = 0; i < failed.size(); ++i) {
      std::string name = scalar(o, failed[i], "failed_joints[" + std::to_string(i) + "]");
      auto link = find_link(d, name, true);
      if (!link) fail(o, failed[i], "failed_joints", "the URDF has no moving joint '" + name + "'");
      (*link)["actuated"] = false;
    }
  }
  if (YAML::Node symbols = r["symbols"]; symbols.IsDefined())
    for (const auto& kv : symbols) bind_symbol(o, d, scalar(o, kv.first, "symbols"), kv.second);
}

UrdfImport import_with_overlay(const Overlay& overlay, const std::string& urdf_text) {
  UrdfImport imported = import_urdf(urdf_text, overlay.urdf_path, overlay.options);
  apply_overlay(overlay, imported);
  return imported;
}

namespace {

// The overlay's fields are read by the description reader from the description tree; the
// URDF's numbers are then taken from the exact in-memory import, except where the overlay made
// one a design symbol.
void take_exact(Parameter& read, const Parameter& exact) {
  if (!read.symbol) read = exact;
}
void take_exact(Vector3P& read, const Vector3P& exact) {
  for (int k = 0; k < 3; ++k) take_exact(read[k], exact[k]);
}
void take_exact(InertialData& read, const InertialData& exact) {
  take_exact(read.mass, exact.mass);
  take_exact(read.com, exact.com);
  for (int k = 0; k < 6; ++k) take_exact(read.inertia[k], exact.inertia[k]);
}

void take_exact(const Overlay& o, JointPlacement& read, const JointPlacement& exact, const std::string& joint) {
  take_exact(read.xyz, exact.xyz);
  bool symbolic_rpy = read.rpy[0].symbol || read.rpy[1].symbol || read.rpy[2].symbol;
  if (symbolic_rpy && exact.rotation)
    fail(o, o.root["symbols"], "symbols",
         "the origin of joint '" + joint + "' is composed through fixed joints; its rpy cannot be a design symbol");
  take_exact(read.rpy, exact.rpy);
  if (!symbolic_rpy) read.rotation = exact.rotation;
}

RobotDescription with_exact_urdf_numbers(const Overlay& o, RobotDescription read, const RobotDescription& exact) {
  for (std::size_t k = 0; k < read.links.size() && k < exact.links.size(); ++k) {
    take_exact(o, read.links[k].placement, exact.links[k].placement, read.links[k].joint_name);
    take_exact(read.links[k].inertial, exact.links[k].inertial);
  }
  take_exact(o, read.mount, exact.mount, "mount");
  take_exact(read.tip, exact.tip);
  for (std::size_t k = 0; k < read.end_effectors.size() && k < exact.end_effectors.size(); ++k)
    take_exact(read.end_effectors[k].xyz, exact.end_effectors[k].xyz);
  // A moving base's mass and inertia come from the overlay when it gives them.
  YAML::Node base = o.root["base"];
  bool overlay_mass = base.IsDefined() && base["mass"].IsDefined();
  bool overlay_inertia = base.IsDefined() && base["inertia"].IsDefined();
  if (read.base.mode != BaseMode::fixed && exact.base.mode == read.base.mode) {
    if (!overlay_mass) take_exact(read.base.inertial.mass, exact.base.inertial.mass);
    if (!overlay_inertia)
      for (int k = 0; k < 6; ++k) take_exact(read.base.inertial.inertia[k], exact.base.inertial.inertia[k]);
  }
  return read;
}

}  // namespace

RobotDescription read_urdf_with_overlay_text(const std::string& yaml_text, const std::string& file) {
  Overlay overlay = parse_overlay(yaml_text, file);
  // Only regular files: a device or FIFO (/dev/zero) would never end.
  std::error_code error;
  if (!std::filesystem::is_regular_file(overlay.urdf_path, error))
    fail(overlay, overlay.root["urdf"], "urdf", "cannot open the URDF file " + overlay.urdf_path + " (not a regular file)");
  std::ifstream in(overlay.urdf_path);
  if (!in) fail(overlay, overlay.root["urdf"], "urdf", "cannot open the URDF file " + overlay.urdf_path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  UrdfImport imported = import_with_overlay(overlay, buffer.str());
  return with_exact_urdf_numbers(overlay, parse_robot_description_node(imported.description, file), imported.model);
}

}  // namespace recoverdyn
