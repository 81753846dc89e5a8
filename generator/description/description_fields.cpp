// The fields every section of a YAML description uses: identifiers, exact numbers, design
// symbols ({symbol: X, value: V}, declared once, referenced anywhere), 3-vectors, joint axes,
// placements, and the physical checks of masses and inertia tensors.
#include "generator/description/description_yaml_reader.hpp"

#include "generator/description/exact_number.hpp"

#include <sstream>

namespace recoverdyn::description_reading {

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

}  // namespace recoverdyn::description_reading
