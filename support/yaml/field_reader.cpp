#include "support/yaml/field_reader.hpp"

#include <stdexcept>

namespace recoverdyn::yaml {

int line_of(const YAML::Node& node) {
  return node.IsDefined() && node.Mark().line >= 0 ? static_cast<int>(node.Mark().line) + 1 : 0;
}

std::string field_path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

void FieldReader::fail_line(int line, const std::string& field, const std::string& reason) const {
  raise(line, field, reason);
  throw std::logic_error("FieldReader::raise() returned instead of throwing");
}

YAML::Node FieldReader::parse(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail_line(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
  }
}

std::string FieldReader::key_name(const YAML::Node& key, const std::string& where) const {
  if (!key.IsScalar())
    fail(key, where, std::string("expected a plain name as ") + (where.empty() ? "a top-level key" : "the key") +
                         ", not a sequence, mapping or null");
  return key.Scalar();
}

void FieldReader::check_keys(const YAML::Node& map, const std::string& where,
                             const std::set<std::string>& allowed) const {
  if (!map.IsMap()) fail(map, where, "expected a mapping (key: value pairs)");
  for (const auto& kv : map) {
    const std::string key = key_name(kv.first, where);
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(kv.first, field_path(where, key), "unknown key '" + key + "' (expected one of: " + list + ")");
  }
}

YAML::Node FieldReader::require(const YAML::Node& map, const std::string& where, const std::string& key) const {
  YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) fail(map, field_path(where, key), "missing required field '" + key + "'");
  return n;
}

std::string FieldReader::scalar(const YAML::Node& node, const std::string& field, const std::string& what) const {
  if (!node.IsScalar()) fail(node, field, what);
  return node.Scalar();
}

bool FieldReader::boolean(const YAML::Node& node, const std::string& field) const {
  bool value = false;
  // YAML::convert, not as<bool>(), which throws YAML::BadConversion on "maybe".
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) fail(node, field, "expected true or false");
  return value;
}

}  // namespace recoverdyn::yaml
