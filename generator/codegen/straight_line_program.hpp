// Common-subexpression elimination over the whole kernel: the outputs of a kernel are compiled
// to one ExpressionTape (which hash-conses every identical GiNaC subexpression into one slot),
// then rewritten for emission:
//   - constant folding: numeric factors of a product multiply into one coefficient, numeric
//     terms of a sum add into one constant (all-constant subtrees are already folded exactly
//     by the tape);
//   - signs propagate: a product with coefficient -1 is not computed, its users subtract it;
//   - integer powers become multiplications (x^2 -> x * x, x^-1 -> 1.0 / x, repeated squaring
//     for higher powers);
//   - single-factor products and single-term sums are aliases, not statements;
//   - dead code elimination: only what the outputs reach is emitted.
// Each remaining node is one `const double tN = ...;` statement, numbered in tape order, so
// the same outputs always give the same text.
//
// Inputs marked `late` become available only in the second phase of a kernel (e.g. the base
// twist of a free-floating robot, computed numerically from the phase-0 inertia blocks):
// phase 0 emits everything that does not depend on them, phase 1 the rest.
#pragma once

#include "generator/codegen/operation_count.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn::codegen {

struct ProgramInput {
  GiNaC::symbol symbol;
  std::string expression;  // C++ expression that holds its value: "c_q1", "qd[0]", "p.m1"
  bool late = false;
};

struct ProgramOutput {
  GiNaC::ex value;
  std::vector<std::string> targets;  // lvalues that receive it: "H[1]", "H[3]"
  int phase = 0;                     // 0: must not depend on late inputs; 1: assigned in phase 1
};

class StraightLineProgram {
 public:
  StraightLineProgram(const std::vector<ProgramInput>& inputs, const std::vector<ProgramOutput>& outputs,
                      const std::string& temporary_prefix = "t");

  // Statements of `phase` (0 or 1), then the assignments of that phase's outputs.
  std::string emit(int phase, const std::string& indent = "  ") const;
  OperationCount count() const { return count_; }
  // Does any emitted statement or output read this input?
  bool uses(const std::string& input_expression) const;
  std::size_t statement_count() const { return statements_; }

 private:
  struct Ref {
    int node = -1;       // -1: literal
    double literal = 0;  // value when node == -1 (sign included)
    bool negated = false;
  };
  struct Node {
    enum class Kind { input, product, sum, reciprocal_power } kind = Kind::input;
    std::string input_expression;
    double coefficient = 1;        // product: positive magnitude
    std::vector<int> factors;      // product: node ids (repeats allowed); reciprocal_power: base
    long exponent = 0;             // reciprocal_power: |k|
    std::vector<std::pair<int, bool>> terms;  // sum: (node, subtract)
    double constant = 0;           // sum: folded constant term
    bool late = false;
    bool reachable = false;
    int phase = 0;
    std::string name;  // emitted name (temporary or input expression)
  };

  Ref make_product(double coefficient, std::vector<int> factors, bool late);
  std::string reference_text(const Ref& r) const;  // "t3", "-t3", "0.5"
  std::string node_expression(const Node& n, OperationCount& cost) const;
  void mark(int node, int phase);

  std::vector<Node> nodes_;
  std::vector<std::pair<Ref, ProgramOutput>> outputs_;
  std::vector<std::string> statement_text_[2];
  OperationCount count_;
  std::size_t statements_ = 0;
};

}  // namespace recoverdyn::codegen
