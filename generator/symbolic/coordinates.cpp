#include "generator/symbolic/coordinates.hpp"

#include "generator/symbolic/dag_derivative.hpp"

namespace recoverdyn {

namespace {
// "q1" -> "q_{1}", "theta0" -> "\theta_{0}" for LaTeX output.
std::string tex_name(const std::string& name) {
  std::size_t d = name.find_first_of("0123456789");
  std::string stem = d == std::string::npos ? name : name.substr(0, d);
  std::string sub = d == std::string::npos ? "" : name.substr(d);
  if (stem == "theta_m") return "\\theta_{m" + sub + "}";
  static const char* greek[] = {"theta", "phi", "psi", "alpha", "beta", "gamma"};
  for (const char* g : greek)
    if (stem == g) stem = std::string("\\") + g;
  return sub.empty() ? stem : stem + "_{" + sub + "}";
}
std::string short_suffix(const std::string& name) {
  // c1/s1 for q1, c0/s0 for theta0, else c_name
  std::size_t d = name.find_first_of("0123456789");
  if (d != std::string::npos && (name.substr(0, d) == "q" || name.substr(0, d) == "theta")) return name.substr(d);
  if (d != std::string::npos && name.substr(0, d) == "theta_m") return "m" + name.substr(d);
  return "_" + name;
}
}  // namespace

bool Coordinate::trigonometric() const {
  return kind == CoordinateKind::revolute || (kind == CoordinateKind::base_angular && !quasi);
}

Coordinate make_coordinate(const std::string& name, CoordinateKind kind, bool is_base, bool actuated) {
  std::string tex = tex_name(name);
  std::string suffix = short_suffix(name);
  Coordinate c;
  c.name = name;
  c.kind = kind;
  c.actuated = actuated;
  c.is_base = is_base;
  c.q = GiNaC::symbol(name, tex);
  c.qd = GiNaC::symbol(name + "d", "\\dot{" + tex + "}");
  c.c = GiNaC::symbol("c" + suffix, "\\cos " + tex);
  c.s = GiNaC::symbol("s" + suffix, "\\sin " + tex);
  return c;
}

CoordinateDifferentiator::CoordinateDifferentiator(const Coordinate& coordinate)
    : coordinate_(coordinate), by_c_(coordinate.c), by_s_(coordinate.s), by_q_(coordinate.q) {}

GiNaC::ex CoordinateDifferentiator::operator()(const GiNaC::ex& e) {
  if (coordinate_.trigonometric()) return -coordinate_.s * by_c_(e) + coordinate_.c * by_s_(e) + by_q_(e);
  return by_q_(e);
}

GiNaC::ex derivative_along(const GiNaC::ex& e, const Coordinate& coordinate) {
  CoordinateDifferentiator d(coordinate);
  return d(e);
}

}  // namespace recoverdyn
