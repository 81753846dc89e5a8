#include "generator/analysis/exact_zero.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/torus_identity.hpp"
#include "generator/symbolic/trig_canonical.hpp"

namespace recoverdyn::analysis {

using namespace GiNaC;

ExactZeroTester::ExactZeroTester(std::vector<Coordinate> coordinates, std::vector<symbol> parameters,
                                 std::size_t max_nodes, int torus_points)
    : coordinates_(std::move(coordinates)), parameters_(std::move(parameters)), max_nodes_(max_nodes),
      torus_points_(torus_points) {}

std::size_t ExactZeroTester::nodes(const std::vector<ex>& expressions) const {
  auto inputs = coordinate_inputs(coordinates_, parameters_);
  ExpressionTape tape(inputs, expressions);
  return tape.size() - inputs.size();
}

bool ExactZeroTester::small_enough(const ex& e) const { return nodes({e}) <= max_nodes_; }

ZeroDecision ExactZeroTester::decide(const ex& e) const {
  if (small_enough(e)) {
    TrigCanonicalizer canon(coordinates_);
    ZeroDecision d;
    d.method = "canonical form";
    d.numerator = canon.canonical_numerator(e);
    d.identically_zero = d.numerator->is_zero();
    d.canonical = d.identically_zero ? ex(0) : canon.canonical(e);
    return d;
  }
  return decide_all({e});
}

ZeroDecision ExactZeroTester::decide_all(const std::vector<ex>& expressions) const {
  std::size_t size = 0;
  for (const auto& e : expressions) size += nodes({e});
  ZeroDecision d;
  if (size <= max_nodes_) {
    TrigCanonicalizer canon(coordinates_);
    d.method = "canonical form";
    d.identically_zero = true;
    for (const auto& e : expressions)
      if (!canon.is_zero(e)) {
        d.identically_zero = false;
        break;
      }
    return d;
  }
  // One point already certifies a nonzero expression; only a zero needs all k points.
  TorusIdentityResult r = torus_identity_test(expressions, coordinates_, parameters_, 1);
  if (r.identically_zero) r = torus_identity_test(expressions, coordinates_, parameters_, torus_points_);
  d.identically_zero = r.identically_zero;
  d.method = "exact torus evaluation, " + std::to_string(r.points) + (r.points == 1 ? " point" : " points");
  return d;
}

}  // namespace recoverdyn::analysis
