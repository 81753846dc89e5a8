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
// The program is then put in a canonical form that does not depend on how GiNaC happened to
// order the operands of sums and products (GiNaC orders by hashes that include type-info
// addresses, which change from run to run): every node gets a structural key from its kind,
// constants and operands' keys; operands are sorted by key, the sign of every sum is normalized
// (first term added), and nodes with equal keys are merged (commutative CSE). Each node is one
// `const double tN = ...;` statement, numbered in dependency order from the outputs, so the
// same outputs always give the same text.
//
// Inputs marked `late` become available only in the second phase of a kernel (e.g. the base
// twist of a free-floating robot, computed numerically from the phase-0 inertia blocks):
// phase 0 emits everything that does not depend on them, phase 1 the rest.
#pragma once

#include "generator/codegen/operation_count.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace recoverdyn {
class ExpressionTape;
struct TapeOp;
}  // namespace recoverdyn

namespace recoverdyn::codegen {

// Wall time this process has spent constructing programs (expression tape, rewriting, canonical
// form and statement text: the CSE) and emitting them, for `recoverdyn generate --timing`.
struct ProgramTiming {
  double cse_seconds = 0, emit_seconds = 0;
};
ProgramTiming& program_timing();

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
  // bindings: intermediate quantities (symbol = expression, in order; an expression may use
  // inputs and earlier bindings). They keep recursive algorithms O(n): GiNaC flattens nested
  // sums and products, which would otherwise re-expand every shared partial sum.
  StraightLineProgram(const std::vector<ProgramInput>& inputs, const std::vector<ProgramOutput>& outputs,
                      const std::string& temporary_prefix = "t",
                      const std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>& bindings = {});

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
    enum class Kind { input, product, sum, reciprocal_power, binding, alias, copy } kind = Kind::input;
    std::string input_expression;
    double coefficient = 1;        // product: positive magnitude
    std::vector<int> factors;      // product: node ids (repeats allowed); reciprocal_power: base
    long exponent = 0;             // reciprocal_power: |k|
    std::vector<std::pair<int, bool>> terms;  // sum: (node, subtract)
    double constant = 0;           // sum: folded constant term
    int binding = -1;              // binding placeholder: index into the bindings
    Ref value;                     // copy: the (negated or literal) value of a binding
    bool late = false;
    bool reachable = false;
    int phase = 0;
    std::string name;  // emitted name (temporary or input expression)
  };

  Ref make_product(double coefficient, std::vector<int> factors, bool late);
  // Construction from the tape (straight_line_program.cpp).
  std::vector<Ref> translate(const ExpressionTape& tape, const std::vector<ProgramInput>& inputs);
  Ref input_node(const TapeOp& op, const std::vector<ProgramInput>& inputs);
  Ref product_of(const TapeOp& op, const std::vector<Ref>& slot);
  Ref sum_of(const TapeOp& op, const std::vector<Ref>& slot);
  Ref power_of(const TapeOp& op, const std::vector<Ref>& slot);
  int power(int base, long k);
  void resolve_bindings(const ExpressionTape& tape, const std::vector<Ref>& slot);
  void emit_canonical(const std::string& temporary_prefix);
  // Canonical form (see above).
  struct CanonicalRef {
    int node = -1;       // index into canonical_; -1: literal
    double literal = 0;  // sign included
    bool negated = false;
  };
  struct CanonicalNode {
    Node::Kind kind = Node::Kind::input;
    std::string input_expression;
    double coefficient = 1, constant = 0;
    std::vector<int> factors;                 // product (sorted by key), reciprocal: {base}
    std::vector<std::pair<int, bool>> terms;  // sum (sorted by key), first term added
    bool late = false;
    std::uint64_t key = 0;
    std::string name;
    int phase = 0;
  };
  CanonicalRef canonical(const Ref& r);
  CanonicalRef canonical_node(int node);
  CanonicalRef intern(CanonicalNode n);
  std::string canonical_text(const CanonicalRef& r) const;
  std::string canonical_expression(const CanonicalNode& n, OperationCount& cost) const;
  std::vector<int> post_order(const std::vector<int>& roots) const;

  std::vector<CanonicalNode> canonical_;
  std::vector<int> canonical_of_;            // raw node -> canonical ref cache (-2: not yet)
  std::vector<CanonicalRef> canonical_cache_;
  std::map<std::uint64_t, int> by_key_;
  std::vector<std::pair<CanonicalRef, ProgramOutput>> canonical_outputs_;

  std::vector<Node> nodes_;
  std::vector<std::pair<Ref, ProgramOutput>> outputs_;
  std::vector<std::string> statement_text_[2];
  OperationCount count_;
  std::size_t statements_ = 0;
};

}  // namespace recoverdyn::codegen
