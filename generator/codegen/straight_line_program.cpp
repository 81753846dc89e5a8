#include "generator/codegen/straight_line_program.hpp"

#include "generator/codegen/cpp_writer.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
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

StraightLineProgram::StraightLineProgram(const std::vector<ProgramInput>& inputs,
                                         const std::vector<ProgramOutput>& outputs,
                                         const std::string& temporary_prefix) {
  std::vector<symbol> symbols;
  for (const auto& in : inputs) symbols.push_back(in.symbol);
  std::vector<ex> values;
  for (const auto& out : outputs) values.push_back(out.value);
  ExpressionTape tape(symbols, values);

  const auto& ops = tape.ops();
  std::vector<Ref> slot(ops.size());
  // x^k for k >= 1 by repeated squaring; every intermediate power is a shared node.
  std::function<int(int, long)> power = [&](int base, long k) -> int {
    if (k == 1) return base;
    bool late = nodes_[base].late;
    if (k % 2 == 0) {
      int half = power(base, k / 2);
      return make_product(1, {half, half}, late).node;
    }
    if (k == 3) return make_product(1, {base, base, base}, late).node;
    return make_product(1, {power(base, k - 1), base}, late).node;
  };

  for (std::size_t i = 0; i < ops.size(); ++i) {
    const TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: {
        Ref r;
        r.literal = op.value;
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::input: {
        Node n;
        n.kind = Node::Kind::input;
        n.input_expression = inputs[op.input].expression;
        n.name = n.input_expression;
        n.late = inputs[op.input].late;
        Ref r;
        r.node = static_cast<int>(nodes_.size());
        nodes_.push_back(std::move(n));
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::mul: {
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
        slot[i] = make_product(coefficient, std::move(factors), late);
        break;
      }
      case TapeOp::Kind::add: {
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
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::pow: {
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
        slot[i] = r;
        break;
      }
    }
  }

  for (std::size_t k = 0; k < outputs.size(); ++k) {
    Ref r = slot[tape.output_slots()[k]];
    if (r.node >= 0 && outputs[k].phase == 0 && nodes_[r.node].late)
      throw std::logic_error("codegen: a phase-0 output depends on a late input");
    if (r.node >= 0) mark(r.node, 0);
    outputs_.emplace_back(r, outputs[k]);
  }

  // Number and print the statements in tape order (deterministic).
  int next = 0;
  for (Node& n : nodes_) {
    if (!n.reachable || n.kind == Node::Kind::input) continue;
    n.phase = n.late ? 1 : 0;
    n.name = temporary_prefix + std::to_string(next++);
  }
  for (const Node& n : nodes_) {
    if (!n.reachable || n.kind == Node::Kind::input) continue;
    OperationCount cost;
    std::string text = node_expression(n, cost);
    count_ += cost;
    statement_text_[n.phase].push_back(fmt::format("const double {} = {};", n.name, text));
    ++statements_;
  }
}

void StraightLineProgram::mark(int node, int /*phase*/) {
  std::vector<int> stack{node};  // iterative: kinematic DAGs can be thousands of levels deep
  while (!stack.empty()) {
    Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (n.reachable) continue;
    n.reachable = true;
    for (int f : n.factors) stack.push_back(f);
    for (const auto& t : n.terms) stack.push_back(t.first);
  }
}

std::string StraightLineProgram::reference_text(const Ref& r) const {
  if (r.node < 0) {
    std::string lit = double_literal(std::fabs(r.literal));
    return r.literal < 0 ? "-" + lit : lit;
  }
  return (r.negated ? "-" : "") + nodes_[r.node].name;
}

std::string StraightLineProgram::node_expression(const Node& n, OperationCount& cost) const {
  std::string text;
  switch (n.kind) {
    case Node::Kind::input: return n.name;
    case Node::Kind::product: {
      if (n.coefficient != 1) {
        text = double_literal(n.coefficient);
        cost.multiplications += 1;
      }
      for (std::size_t i = 0; i < n.factors.size(); ++i) {
        if (!text.empty()) text += " * ";
        text += nodes_[n.factors[i]].name;
      }
      cost.multiplications += static_cast<long>(n.factors.size()) - 1;
      return text;
    }
    case Node::Kind::reciprocal_power:
      cost.divisions += 1;
      return "1.0 / " + nodes_[n.factors[0]].name;
    case Node::Kind::sum: {
      // Start with an added term when there is one: "a - b", not "-b + a".
      std::vector<std::pair<int, bool>> terms = n.terms;
      for (std::size_t i = 0; i < terms.size(); ++i)
        if (!terms[i].second) {
          std::rotate(terms.begin(), terms.begin() + static_cast<long>(i), terms.begin() + static_cast<long>(i) + 1);
          break;
        }
      for (std::size_t i = 0; i < terms.size(); ++i) {
        const std::string& name = nodes_[terms[i].first].name;
        if (i == 0)
          text = (terms[i].second ? "-" : "") + name;
        else
          text += (terms[i].second ? " - " : " + ") + name;
      }
      cost.additions += static_cast<long>(terms.size()) - 1;
      if (n.constant != 0) {
        text += (n.constant < 0 ? " - " : " + ") + double_literal(std::fabs(n.constant));
        cost.additions += 1;
      }
      return text;
    }
  }
  return text;
}

std::string StraightLineProgram::emit(int phase, const std::string& indent) const {
  std::string out;
  for (const std::string& s : statement_text_[phase]) out += indent + s + "\n";
  for (const auto& [ref, output] : outputs_) {
    if (output.phase != phase) continue;
    std::string value = reference_text(ref);
    for (const std::string& target : output.targets) out += indent + target + " = " + value + ";\n";
  }
  return out;
}

bool StraightLineProgram::uses(const std::string& input_expression) const {
  for (const Node& n : nodes_)
    if (n.kind == Node::Kind::input && n.reachable && n.input_expression == input_expression) return true;
  return false;
}

}  // namespace recoverdyn::codegen
