// Numbers from a binding sequence (symbol = expression, each using the inputs and earlier
// bindings: the form the O(n) recursions of spatial_recursions.hpp take) without ever
// substituting the bindings into each other. Substitution would rebuild what the bindings keep
// apart: GiNaC flattens nested sums and products, so every shared partial sum of a recursion
// would be copied into its users (O(n^3) nodes for the composite rigid body algorithm). Here
// every binding and output is compiled once into a flat program over double slots (each shared
// node once, by address), so evaluation costs the size of the recursion: O(n^2) for H, O(n) for
// Newton-Euler.
#pragma once

#include "generator/dynamics/binding_derivatives.hpp"

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace recoverdyn {

class BindingProgram {
 public:
  // inputs: the symbols given values at evaluation; parameters: exact values of the symbols that
  // are fixed for the program's life (design parameters; they also reduce the rare functions of
  // parameters, cos(alpha), to constants). Any other symbol is an error.
  BindingProgram(const std::vector<GiNaC::symbol>& inputs, const GiNaC::exmap& parameters, const Bindings& bindings,
                 const std::vector<GiNaC::ex>& outputs);

  std::vector<double> evaluate(const std::vector<double>& input_values) const;
  // Exact arithmetic (rational points: zero tests of the recursion's outputs); GiNaC throws on
  // a division by zero.
  std::vector<GiNaC::ex> evaluate_exact(const std::vector<GiNaC::ex>& input_values) const;
  std::size_t size() const { return ops_.size(); }

 private:
  struct Op {
    enum class Kind { constant, input, add, mul, pow_int, pow_real } kind = Kind::constant;
    double value = 0;       // constant; real exponent (pow_real)
    long exponent = 0;      // pow_int
    int input = -1;         // input index
    int first = 0, count = 0;  // operand slots: operands_[first .. first + count)
  };
  int compile(const GiNaC::ex& e);
  int compile_node(const GiNaC::ex& e);
  void order_operands_canonically();
  int constant(const GiNaC::ex& exact);
  std::vector<Op> ops_;
  std::vector<int> operands_;
  std::vector<int> outputs_;
  std::vector<GiNaC::ex> exact_;  // per op: the constant (constant), the exponent (pow_int, pow_real)
  GiNaC::exmap parameters_;
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> slot_of_symbol_;
  std::unordered_map<const GiNaC::basic*, int> slot_of_node_;
  std::vector<GiNaC::ex> held_;  // keeps compiled nodes alive: no address is reused
};

}  // namespace recoverdyn
