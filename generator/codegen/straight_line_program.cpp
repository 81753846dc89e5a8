// StraightLineProgram: the expression tape rewritten into product, sum and power nodes (constant
// folding, sign propagation, powers by repeated squaring), bindings resolved; the canonical form
// and the statements follow in straight_line_program_canonical.cpp and _emit.cpp.
#include "generator/codegen/straight_line_program.hpp"

#include "generator/codegen/scoped_timer.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace recoverdyn::codegen {

using namespace GiNaC;

StraightLineProgram::Ref StraightLineProgram::make_product(double coefficient, std::vector<int> factors, bool late) {
  Ref r;
  if (coefficient == 0) return r;  // literal 0
  if (factors.empty()) {
    r.literal = coefficient;
    return r;
  }
  r.negated = coefficient < 0;
  double magnitude = std::fabs(coefficient);
  if (magnitude == 1 && factors.size() == 1) {
    r.node = factors[0];
    return r;
  }
  Node n;
  n.kind = Node::Kind::product;
  n.coefficient = magnitude;
  n.factors = std::move(factors);
  n.late = late;
  r.node = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(n));
  return r;
}


ProgramTiming& program_timing() {
  static ProgramTiming timing;
  return timing;
}

StraightLineProgram::StraightLineProgram(const std::vector<ProgramInput>& inputs,
                                         const std::vector<ProgramOutput>& outputs,
                                         const std::string& temporary_prefix,
                                         const std::vector<std::pair<symbol, ex>>& bindings) {
  ScopedTimer timer(program_timing().cse_seconds);
  std::vector<symbol> symbols;
  for (const auto& in : inputs) symbols.push_back(in.symbol);
  for (const auto& b : bindings) symbols.push_back(b.first);
  std::vector<ex> values;
  for (const auto& b : bindings) values.push_back(b.second);
  for (const auto& out : outputs) values.push_back(out.value);
  ExpressionTape tape(symbols, values);
  const std::size_t first_output = bindings.size();
  const std::vector<Ref> slot = translate(tape, inputs);
  resolve_bindings(tape, slot);
  for (std::size_t k = 0; k < outputs.size(); ++k)
    outputs_.emplace_back(slot[tape.output_slots()[first_output + k]], outputs[k]);
  emit_canonical(temporary_prefix);
}

// One Ref per tape slot, in tape order (operands before their users).
std::vector<StraightLineProgram::Ref> StraightLineProgram::translate(const ExpressionTape& tape,
                                                                     const std::vector<ProgramInput>& inputs) {
  const auto& ops = tape.ops();
  std::vector<Ref> slot(ops.size());
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::constant:
        slot[i].literal = op.value;
        break;
      case TapeOp::Kind::input:
        slot[i] = input_node(op, inputs);
        break;
      case TapeOp::Kind::mul:
        slot[i] = product_of(op, slot);
        break;
      case TapeOp::Kind::add:
        slot[i] = sum_of(op, slot);
        break;
      case TapeOp::Kind::pow:
        slot[i] = power_of(op, slot);
        break;
    }
  }
  return slot;
}

StraightLineProgram::Ref StraightLineProgram::input_node(const TapeOp& op, const std::vector<ProgramInput>& inputs) {
  Node n;
  if (static_cast<std::size_t>(op.input) < inputs.size()) {
    n.kind = Node::Kind::input;
    n.input_expression = inputs[op.input].expression;
    n.name = n.input_expression;
    n.late = inputs[op.input].late;
  } else {
    n.kind = Node::Kind::binding;  // resolved below, once its expression is compiled
    n.binding = op.input - static_cast<int>(inputs.size());
  }
  Ref r;
  r.node = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(n));
  return r;
}

// Numeric factors multiply into the coefficient; a negated factor flips its sign.
StraightLineProgram::Ref StraightLineProgram::product_of(const TapeOp& op, const std::vector<Ref>& slot) {
  double coefficient = 1;
  std::vector<int> factors;
  bool late = false;
  for (int a : op.args) {
    const Ref& r = slot[a];
    if (r.node < 0) {
      coefficient *= r.literal;
      continue;
    }
    if (r.negated) coefficient = -coefficient;
    factors.push_back(r.node);
    late = late || nodes_[r.node].late;
  }
  return make_product(coefficient, std::move(factors), late);
}

// Numeric terms add into the constant; a sum whose terms are all subtracted is negated once.
StraightLineProgram::Ref StraightLineProgram::sum_of(const TapeOp& op, const std::vector<Ref>& slot) {
  Node n;
  n.kind = Node::Kind::sum;
  for (int a : op.args) {
    const Ref& r = slot[a];
    if (r.node < 0) {
      n.constant += r.literal;
      continue;
    }
    n.terms.emplace_back(r.node, r.negated);
    n.late = n.late || nodes_[r.node].late;
  }
  Ref r;
  if (n.terms.empty()) {
    r.literal = n.constant;
  } else if (n.terms.size() == 1 && n.constant == 0) {
    r.node = n.terms[0].first;
    r.negated = n.terms[0].second;
  } else {
    bool all_subtracted = n.constant <= 0;
    for (const auto& t : n.terms) all_subtracted = all_subtracted && t.second;
    if (all_subtracted) {  // -a - b - 1  ->  -(a + b + 1)
      for (auto& t : n.terms) t.second = false;
      n.constant = -n.constant;
      r.negated = true;
    }
    r.node = static_cast<int>(nodes_.size());
    nodes_.push_back(std::move(n));
  }
  return r;
}

// x^k for k >= 1 by repeated squaring; every intermediate power is a shared node.
int StraightLineProgram::power(int base, long k) {
  if (k == 1) return base;
  bool late = nodes_[base].late;
  if (k % 2 == 0) {
    int half = power(base, k / 2);
    return make_product(1, {half, half}, late).node;
  }
  if (k == 3) return make_product(1, {base, base, base}, late).node;
  return make_product(1, {power(base, k - 1), base}, late).node;
}

// x^k by repeated squaring, x^-k as the reciprocal of x^k.
StraightLineProgram::Ref StraightLineProgram::power_of(const TapeOp& op, const std::vector<Ref>& slot) {
  Ref base = slot[op.args[0]];
  if (base.node < 0) throw std::logic_error("codegen: unfolded constant power");
  long k = op.exponent;
  Ref r;
  if (k == 0) {
    r.literal = 1;
  } else {
    int positive = power(base.node, k > 0 ? k : -k);
    r.negated = base.negated && (k % 2 != 0);
    if (k > 0) {
      r.node = positive;
    } else {
      Node n;
      n.kind = Node::Kind::reciprocal_power;
      n.factors = {positive};
      n.late = nodes_[positive].late;
      r.node = static_cast<int>(nodes_.size());
      nodes_.push_back(std::move(n));
    }
  }
  return r;
}

// Bindings: a placeholder becomes an alias of its value's node, or a copy statement when the
// value is negated or a literal.
void StraightLineProgram::resolve_bindings(const ExpressionTape& tape, const std::vector<Ref>& slot) {
  for (Node& n : nodes_) {
    if (n.kind != Node::Kind::binding) continue;
    Ref r = slot[tape.output_slots()[n.binding]];
    if (r.node >= 0 && !r.negated) {
      n.kind = Node::Kind::alias;
      n.factors = {r.node};
    } else {
      n.kind = Node::Kind::copy;
      n.value = r;
    }
  }

}

// Canonical form, independent of GiNaC's operand order, then one statement per reachable node.
void StraightLineProgram::emit_canonical(const std::string& temporary_prefix) {
  canonical_of_.assign(nodes_.size(), -2);
  canonical_cache_.assign(nodes_.size(), CanonicalRef{});
  std::vector<int> roots;
  for (const auto& [r, output] : outputs_) {
    CanonicalRef c = canonical(r);
    if (c.node >= 0) {
      if (output.phase == 0 && canonical_[c.node].late)
        throw std::logic_error("codegen: a phase-0 output depends on a late input");
      roots.push_back(c.node);
    }
    canonical_outputs_.emplace_back(c, output);
  }
  int next = 0;
  for (int id : post_order(roots)) {  // dependencies first
    CanonicalNode& n = canonical_[id];
    if (n.kind == Node::Kind::input) continue;
    n.phase = n.late ? 1 : 0;
    n.name = temporary_prefix + std::to_string(next++);
    OperationCount cost;
    std::string text = canonical_expression(n, cost);
    count_ += cost;
    statement_text_[n.phase].push_back(fmt::format("const double {} = {};", n.name, text));
    ++statements_;
  }
}

}  // namespace recoverdyn::codegen
