// Intermediate quantities of a recursion as a sequence of bindings (symbol = expression over the
// inputs and earlier bindings), and their derivatives along a coordinate.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

namespace recoverdyn {

using Bindings = std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>;

// Forward-mode differentiation along one coordinate through a binding sequence: every binding
// b_i = e_i gets a derivative binding db_i = de_i/dq|explicit + sum_j (de_i/db_j) db_j (zero
// derivatives are dropped), and so does every output. The result keeps the O(n) structure.
struct DifferentiatedBindings {
  Bindings bindings;             // derivative bindings only (append after the originals)
  std::vector<GiNaC::ex> outputs;  // d(output)/dq
};
DifferentiatedBindings differentiate_bindings(const Bindings& bindings, const std::vector<GiNaC::ex>& outputs,
                                              const Coordinate& coordinate, const std::string& stem);

// The partials of `outputs` along every coordinate and every rate (the rates enter the
// recursions as plain symbols), in that order: bindings of dq0, dq1, ..., dqd0, ... appended
// after the originals, by_coordinate[k] = d(outputs)/dq_k, by_rate[k] = d(outputs)/dqd_k. With
// no bindings, the plain symbolic derivatives of the expressions.
struct StateDerivatives {
  Bindings bindings;
  std::vector<std::vector<GiNaC::ex>> by_coordinate, by_rate;
};
StateDerivatives differentiate_along_state(const Bindings& bindings, const std::vector<GiNaC::ex>& outputs,
                                           const std::vector<Coordinate>& coordinates);
// A coordinate whose "q" is the rate: derivative_along then differentiates by qd.
Coordinate rate_as_coordinate(const Coordinate& c);

}  // namespace recoverdyn
