// A straight-line program compiled from a set of shared expression DAGs: each distinct
// subexpression becomes one slot, evaluated once. Compilation visits every node of the DAG once
// (by address) and merges equal operations by their operands' slots (hash-consing), so it is
// linear in the DAG size; GiNaC's structural is_equal on deep DAGs built twice walks them as
// trees, which is exponential in a chain's length. It serves numeric evaluation (doubles),
// exact evaluation (GiNaC numbers, for identity testing at rational points) and code emission.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace recoverdyn {

struct TapeOp {
  enum class Kind { constant, input, add, mul, pow };
  Kind kind = Kind::constant;
  int input = -1;         // input index (Kind::input)
  std::vector<int> args;  // operand slots (add, mul, pow: args[0])
  long exponent = 0;      // integer exponent (pow)
  GiNaC::ex exact;        // constant value (Kind::constant)
  double value = 0;       // constant as double
  // The constant in long double. Exact sums of products of rational rotations carry their
  // common denominators as factors (GiNaC keeps the integer content of a sum inside it and the
  // reciprocal outside), so intermediate slots of a long chain at general angles exceed the
  // double range (~1e308) while every output is modest; numeric evaluation runs in long double
  // (range ~1e4932) for that reason.
  long double wide = 0;
};

// The canonical operand order of expression_tape_order.cpp on any slot list whose operands
// precede their users: sorts the operands of every sum and product in place by a key that
// neither GiNaC's address-dependent operand order nor its choice of a sum's sign changes, and
// returns the keys. Shared by ExpressionTape and BindingProgram, so both evaluate the same
// sums in the same order in every run.
std::vector<std::uint64_t> order_operands_canonically_in(std::vector<TapeOp>& ops);

// A real GiNaC number in long double, also beyond the double range.
long double wide_value(const GiNaC::numeric& value);

class ExpressionTape {
 public:
  // inputs: the symbols the outputs may contain; any other symbol is an error.
  ExpressionTape(const std::vector<GiNaC::symbol>& inputs, const std::vector<GiNaC::ex>& outputs);

  std::size_t size() const { return ops_.size(); }
  // Sums, products and powers, counted up to sign and operand order: the same number in every
  // run (size() is not: GiNaC's sign choices can give a sum and its negation a slot each); for
  // "is this expression small" tests.
  std::size_t node_count() const;
  const std::vector<TapeOp>& ops() const { return ops_; }
  const std::vector<int>& output_slots() const { return outputs_; }
  const std::vector<GiNaC::symbol>& inputs() const { return inputs_; }

  std::vector<double> evaluate(const std::vector<double>& input_values) const;
  // Every slot's value in long double (see TapeOp::wide), for callers that read intermediate
  // slots too (tape derivatives).
  std::vector<long double> slot_values(const std::vector<double>& input_values) const;
  // Exact arithmetic; throws std::domain_error on a division by zero.
  std::vector<GiNaC::ex> evaluate_exact(const std::vector<GiNaC::ex>& input_values) const;

 private:
  struct OperationKey {
    TapeOp::Kind kind;
    long exponent;
    std::vector<int> args;
    bool operator==(const OperationKey& o) const { return kind == o.kind && exponent == o.exponent && args == o.args; }
  };
  struct OperationKeyHash {
    std::size_t operator()(const OperationKey& k) const;
  };
  // Puts the operands of every sum and product in an order that does not depend on the process
  // (expression_tape_order.cpp).
  void order_operands_canonically();
  int compile(const GiNaC::ex& e);
  int compile_node(const GiNaC::ex& e);
  std::vector<GiNaC::symbol> inputs_;
  std::vector<TapeOp> ops_;
  std::vector<int> outputs_;
  std::vector<std::uint64_t> keys_;  // per slot: canonical key, invariant under sign and order
  // inputs and constants: structural (cheap to compare); operations: by operand slots.
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> slot_of_;
  std::unordered_map<OperationKey, int, OperationKeyHash> slot_of_operation_;
  // Nodes already compiled, by address; `visited_` keeps them alive so no address is reused
  // (GiNaC builds the operands of sums afresh on each op()).
  std::unordered_map<const GiNaC::basic*, int> slot_of_node_;
  std::vector<GiNaC::ex> visited_;
};

}  // namespace recoverdyn
