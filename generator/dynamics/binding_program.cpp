#include "generator/dynamics/binding_program.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

BindingProgram::BindingProgram(const std::vector<symbol>& inputs, const exmap& parameters, const Bindings& bindings,
                               const std::vector<ex>& outputs)
    : parameters_(parameters) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Op op;
    op.kind = Op::Kind::input;
    op.input = static_cast<int>(i);
    slot_of_symbol_.emplace(inputs[i], static_cast<int>(ops_.size()));
    ops_.push_back(op);
    exact_.push_back(0);
  }
  for (const auto& [name, value] : parameters) {
    const ex v = value.evalf();
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
      throw std::invalid_argument("BindingProgram: a parameter value is not a real number");
    slot_of_symbol_.emplace(name, constant(value));
  }
  // A binding's slot is its expression's slot: later uses of the symbol read it.
  for (const auto& [name, value] : bindings) slot_of_symbol_[name] = compile(value);
  for (const ex& e : outputs) outputs_.push_back(compile(e));
  order_operands_canonically();
}

// GiNaC hands over the operands of sums and products in an address-dependent order, and
// floating-point sums round differently in different orders: the same canonical order as the
// expression tape's (order_operands_canonically_in) makes evaluate() give the same bits in
// every run. A real (non-integer) exponent only needs a key of its own: an even stand-in
// exponent from its text (the base of a real power is positive, so no sign passes through).
void BindingProgram::order_operands_canonically() {
  std::vector<TapeOp> mirror(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const Op& op = ops_[i];
    TapeOp& t = mirror[i];
    t.args.assign(operands_.begin() + op.first, operands_.begin() + op.first + op.count);
    switch (op.kind) {
      case Op::Kind::constant: t.kind = TapeOp::Kind::constant; t.exact = exact_[i]; break;
      case Op::Kind::input: t.kind = TapeOp::Kind::input; t.input = op.input; break;
      case Op::Kind::add: t.kind = TapeOp::Kind::add; break;
      case Op::Kind::mul: t.kind = TapeOp::Kind::mul; break;
      case Op::Kind::pow_int: t.kind = TapeOp::Kind::pow; t.exponent = op.exponent; break;
      case Op::Kind::pow_real:
        t.kind = TapeOp::Kind::pow;
        t.exponent = static_cast<long>(std::hash<std::string>{}(to_text(exact_[i])) << 1);
        break;
    }
  }
  order_operands_canonically_in(mirror);
  for (std::size_t i = 0; i < ops_.size(); ++i)
    std::copy(mirror[i].args.begin(), mirror[i].args.end(), operands_.begin() + ops_[i].first);
}

int BindingProgram::constant(const ex& exact) {
  const ex v = exact.evalf();
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
    throw std::logic_error("BindingProgram: cannot reduce a subexpression to a number");
  Op op;
  op.kind = Op::Kind::constant;
  op.value = ex_to<numeric>(v).to_double();
  ops_.push_back(op);
  exact_.push_back(exact);
  return static_cast<int>(ops_.size()) - 1;
}

int BindingProgram::compile(const ex& e) {
  if (is_a<symbol>(e)) {
    auto it = slot_of_symbol_.find(e);
    if (it == slot_of_symbol_.end())
      throw std::logic_error("BindingProgram: unbound symbol " + ex_to<symbol>(e).get_name());
    return it->second;
  }
  const basic* node = &ex_to<basic>(e);
  if (auto it = slot_of_node_.find(node); it != slot_of_node_.end()) return it->second;
  const int slot = compile_node(e);
  held_.push_back(e);
  slot_of_node_.emplace(node, slot);
  return slot;
}

int BindingProgram::compile_node(const ex& e) {
  if (is_a<numeric>(e)) return constant(e);
  if (is_a<add>(e) || is_a<mul>(e)) {
    std::vector<int> args;
    args.reserve(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(compile(e.op(i)));
    Op op;
    op.kind = is_a<add>(e) ? Op::Kind::add : Op::Kind::mul;
    op.first = static_cast<int>(operands_.size());
    op.count = static_cast<int>(args.size());
    operands_.insert(operands_.end(), args.begin(), args.end());
    ops_.push_back(op);
    exact_.push_back(0);
    return static_cast<int>(ops_.size()) - 1;
  }
  if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_real()) {
    const numeric& exponent = ex_to<numeric>(e.op(1));
    Op op;
    op.first = static_cast<int>(operands_.size());
    op.count = 1;
    operands_.push_back(compile(e.op(0)));
    if (exponent.is_integer()) {
      op.kind = Op::Kind::pow_int;
      op.exponent = exponent.to_long();
    } else {
      op.kind = Op::Kind::pow_real;
      op.value = exponent.to_double();
    }
    ops_.push_back(op);
    exact_.push_back(exponent);
    return static_cast<int>(ops_.size()) - 1;
  }
  // Anything else (pi, cos of a parameter) must be a constant once the parameters are known.
  return constant(e.subs(parameters_));
}

std::vector<double> BindingProgram::evaluate(const std::vector<double>& input_values) const {
  std::vector<double> slot(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const Op& op = ops_[i];
    const int* a = operands_.data() + op.first;
    switch (op.kind) {
      case Op::Kind::constant: slot[i] = op.value; break;
      case Op::Kind::input: slot[i] = input_values.at(static_cast<std::size_t>(op.input)); break;
      case Op::Kind::add: {
        double s = 0;
        for (int k = 0; k < op.count; ++k) s += slot[a[k]];
        slot[i] = s;
        break;
      }
      case Op::Kind::mul: {
        double p = 1;
        for (int k = 0; k < op.count; ++k) p *= slot[a[k]];
        slot[i] = p;
        break;
      }
      case Op::Kind::pow_int: {
        const double b = slot[a[0]];
        const long n = std::labs(op.exponent);
        double p = 1, x = b;
        for (long m = n; m > 0; m >>= 1, x *= x)
          if (m & 1) p *= x;
        slot[i] = op.exponent < 0 ? 1.0 / p : p;
        break;
      }
      case Op::Kind::pow_real: slot[i] = std::pow(slot[a[0]], op.value); break;
    }
  }
  std::vector<double> out;
  out.reserve(outputs_.size());
  for (int s : outputs_) out.push_back(slot[static_cast<std::size_t>(s)]);
  return out;
}

std::vector<ex> BindingProgram::evaluate_exact(const std::vector<ex>& input_values) const {
  std::vector<ex> slot(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const Op& op = ops_[i];
    const int* a = operands_.data() + op.first;
    switch (op.kind) {
      case Op::Kind::constant: slot[i] = exact_[i]; break;
      case Op::Kind::input: slot[i] = input_values.at(static_cast<std::size_t>(op.input)); break;
      case Op::Kind::add: {
        ex s = 0;
        for (int k = 0; k < op.count; ++k) s += slot[a[k]];
        slot[i] = s;
        break;
      }
      case Op::Kind::mul: {
        ex p = 1;
        for (int k = 0; k < op.count; ++k) p *= slot[a[k]];
        slot[i] = p;
        break;
      }
      case Op::Kind::pow_int:
      case Op::Kind::pow_real: slot[i] = pow(slot[a[0]], exact_[i]); break;
    }
  }
  std::vector<ex> out;
  out.reserve(outputs_.size());
  for (int s : outputs_) out.push_back(slot[static_cast<std::size_t>(s)]);
  return out;
}

}  // namespace recoverdyn
