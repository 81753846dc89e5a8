#include "generator/analysis/exact_zero.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/modular_torus.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/torus_identity.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <algorithm>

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

ExpressionFacts expression_facts(const ex& e, const std::vector<Coordinate>& coordinates,
                                 const std::vector<symbol>& parameters) {
  // One straight-line program, read once: GiNaC's has() would walk the shared DAG as a tree.
  auto inputs = coordinate_inputs(coordinates, parameters);
  ExpressionTape tape(inputs, {e});
  ExpressionFacts f;
  f.nodes = tape.size() - inputs.size();
  std::vector<bool> used(inputs.size(), false);
  for (const auto& op : tape.ops()) {
    if (op.kind == TapeOp::Kind::pow && op.exponent < 0) f.rational = true;
    for (int a : op.args)
      if (a < static_cast<int>(inputs.size())) used[a] = true;
  }
  for (int slot : tape.output_slots())
    if (slot < static_cast<int>(inputs.size())) used[slot] = true;
  std::size_t k = 0;  // coordinate_inputs: (c, s) or q, then the rate, per coordinate
  for (const auto& c : coordinates) {
    if (c.trigonometric()) {
      if (used[k] || used[k + 1]) ++f.angles;
      k += 2;
    } else {
      ++k;
    }
    ++k;
  }
  return f;
}

bool ExactZeroTester::small_enough(const ex& e) const {
  // Expansion cost grows with the number of angles a chain entry runs through (rotations that
  // cancel only after reduction), not just with the DAG size; for a rational function faster.
  if (max_nodes_ == 0) return false;
  const ExpressionFacts f = expression_facts(e, coordinates_, parameters_);
  if (f.nodes > max_nodes_) return false;
  return f.angles <= (f.rational ? std::min(kMaxAnglesRational, max_angles_) : max_angles_);
}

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

bool ExactZeroTester::divides(const std::vector<ex>& expressions) const {
  ExpressionTape tape(coordinate_inputs(coordinates_, parameters_), expressions);
  for (const auto& op : tape.ops())
    if (op.kind == TapeOp::Kind::pow && op.exponent < 0) return true;
  return false;
}

ZeroDecision ExactZeroTester::decide_all(const std::vector<ex>& expressions) const {
  bool small = max_nodes_ > 0;
  for (const auto& e : expressions) small = small && small_enough(e);
  ZeroDecision d;
  if (small && nodes(expressions) <= 4 * max_nodes_ && !divides(expressions)) {
    TrigCanonicalizer canon(coordinates_);
    d.method = "canonical form";
    d.identically_zero = true;
    d.nonzero.assign(expressions.size(), false);
    for (std::size_t k = 0; k < expressions.size(); ++k) {
      d.nonzero[k] = !canon.is_zero(expressions[k]);
      d.identically_zero = d.identically_zero && !d.nonzero[k];
    }
    return d;
  }
  // Modular evaluation first (fixed-size arithmetic); one point already certifies a nonzero
  // expression, only a zero needs all k points. Rational evaluation when a constant is irrational.
  auto modular = modular_torus_test(expressions, coordinates_, parameters_, 1);
  if (modular) {
    bool any = false;
    for (bool nz : modular->nonzero) any = any || nz;
    if (!any) modular = modular_torus_test(expressions, coordinates_, parameters_, torus_points_);
    any = false;
    for (bool nz : modular->nonzero) any = any || nz;
    d.identically_zero = !any;
    d.nonzero = modular->nonzero;
    d.method = "exact torus evaluation mod 2^61-1, " + std::to_string(modular->points) +
               (modular->points == 1 ? " point" : " points");
    return d;
  }
  TorusIdentityResult r = torus_identity_test(expressions, coordinates_, parameters_, 1);
  if (r.identically_zero) r = torus_identity_test(expressions, coordinates_, parameters_, torus_points_);
  d.identically_zero = r.identically_zero;
  d.nonzero = r.nonzero;
  d.method = "exact torus evaluation, " + std::to_string(r.points) + (r.points == 1 ? " point" : " points");
  return d;
}

}  // namespace recoverdyn::analysis
