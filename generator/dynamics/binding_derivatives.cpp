#include "generator/dynamics/binding_derivatives.hpp"

#include "generator/symbolic/coordinates.hpp"
#include "generator/symbolic/dag_derivative.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

namespace recoverdyn {

using namespace GiNaC;

namespace {
// Binding symbols that occur in e (e is small: bindings keep expressions shallow).
void collect_symbols(const ex& e, const std::map<ex, int, ex_is_less>& index, std::set<int>& found) {
  if (is_a<symbol>(e)) {
    auto it = index.find(e);
    if (it != index.end()) found.insert(it->second);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), index, found);
}
}  // namespace

DifferentiatedBindings differentiate_bindings(const Bindings& bindings, const std::vector<ex>& outputs,
                                              const Coordinate& coordinate, const std::string& stem) {
  std::map<ex, int, ex_is_less> index;
  for (std::size_t i = 0; i < bindings.size(); ++i) index.emplace(bindings[i].first, static_cast<int>(i));
  std::vector<ex> derivative(bindings.size(), ex(0));
  DifferentiatedBindings out;
  int counter = 0;
  auto total_derivative = [&](const ex& e) {
    ex d = derivative_along(e, coordinate);  // explicit dependence (c, s, q of this coordinate)
    std::set<int> found;
    collect_symbols(e, index, found);
    for (int j : found) {
      if (derivative[j].is_zero()) continue;
      d += dag_diff(e, ex_to<symbol>(bindings[j].first)) * derivative[j];
    }
    return d;
  };
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    ex d = total_derivative(bindings[i].second);
    if (d.is_zero()) continue;
    if (is_a<numeric>(d) || is_a<symbol>(d)) {
      derivative[i] = d;
      continue;
    }
    symbol s(fmt::format("{}_{}", stem, counter++));
    out.bindings.emplace_back(s, d);
    derivative[i] = s;
  }
  for (const ex& e : outputs) out.outputs.push_back(total_derivative(e));
  return out;
}

Coordinate rate_as_coordinate(const Coordinate& c) {
  Coordinate r = c;
  r.kind = CoordinateKind::prismatic;
  r.quasi = false;
  r.q = c.qd;
  return r;
}

StateDerivatives differentiate_along_state(const Bindings& bindings, const std::vector<ex>& outputs,
                                           const std::vector<Coordinate>& coordinates) {
  StateDerivatives s;
  auto along = [&](const Coordinate& coordinate, const std::string& stem, std::vector<std::vector<ex>>& columns) {
    DifferentiatedBindings d = differentiate_bindings(bindings, outputs, coordinate, stem);
    s.bindings.insert(s.bindings.end(), d.bindings.begin(), d.bindings.end());
    columns.push_back(d.outputs);
  };
  for (std::size_t k = 0; k < coordinates.size(); ++k) along(coordinates[k], "dq" + std::to_string(k), s.by_coordinate);
  for (std::size_t k = 0; k < coordinates.size(); ++k)
    along(rate_as_coordinate(coordinates[k]), "dqd" + std::to_string(k), s.by_rate);
  return s;
}

}  // namespace recoverdyn
