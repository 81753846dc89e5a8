// Automatic differentiation over an ExpressionTape, in long doubles (TapeOp::wide): every slot of
// the straight-line program is visited once per pass, so a directional derivative (forward mode)
// or the gradient of a weighted sum of outputs (reverse mode) costs a small multiple of one
// evaluation - linear in the size of the shared DAG, where symbolic differentiation of every
// entry (the Christoffel symbols of H, n^3 derivatives) grows with n^3 times the entry size.
#pragma once

#include "generator/symbolic/expression_tape.hpp"

#include <vector>

namespace recoverdyn {

class TapePoint {
 public:
  // The value of every slot of `tape` at `inputs` (the tape must outlive this object).
  TapePoint(const ExpressionTape& tape, const std::vector<double>& inputs);

  double output(std::size_t k) const { return static_cast<double>(slots_[tape_.output_slots()[k]]); }
  std::vector<double> outputs() const;
  // d(output)/dt along the input direction `input_tangent` (one entry per tape input).
  std::vector<double> tangent(const std::vector<double>& input_tangent) const;
  // d(sum_k weights[k] output_k)/d(input), one entry per tape input (weights: one per output).
  std::vector<double> gradient(const std::vector<double>& weights) const;

 private:
  const ExpressionTape& tape_;
  std::vector<long double> slots_;  // long double: see TapeOp::wide
};

}  // namespace recoverdyn
