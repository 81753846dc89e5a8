// 3-vector algebra on GiNaC expressions for the spatial recursions (spatial_recursions.cpp,
// newton_euler.cpp, base_elimination.cpp): plain products and sums, which the recursions bind
// to symbols so that GiNaC never flattens one partial sum into another.
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace recoverdyn::spatial {

using V3 = std::array<GiNaC::ex, 3>;
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline GiNaC::ex dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 scale(const V3& a, const GiNaC::ex& s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline V3 column(const GiNaC::matrix& m) { return {m(0, 0), m(1, 0), m(2, 0)}; }

}  // namespace recoverdyn::spatial
