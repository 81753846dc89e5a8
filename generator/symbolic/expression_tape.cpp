#include "generator/symbolic/expression_tape.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

long double wide_value(const numeric& value) {
  double d = value.to_double();
  if (value.is_zero() || (std::isfinite(d) && std::abs(d) > 1e-300 && std::abs(d) < 1e300)) return d;
  // Scale by a power of two into the double range and back in long double.
  long bits = value.is_rational()
                  ? static_cast<long>(value.numer().int_length()) - static_cast<long>(value.denom().int_length())
                  : static_cast<long>(std::floor(GiNaC::log(GiNaC::abs(value)).to_double() / std::log(2.0)));
  numeric scale = numeric(2).power(numeric(std::labs(bits)));
  numeric scaled = bits >= 0 ? value / scale : value * scale;
  return std::ldexp(static_cast<long double>(scaled.to_double()), static_cast<int>(bits));
}

ExpressionTape::ExpressionTape(const std::vector<symbol>& inputs, const std::vector<ex>& outputs)
    : inputs_(inputs) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    TapeOp op;
    op.kind = TapeOp::Kind::input;
    op.input = static_cast<int>(i);
    slot_of_.emplace(inputs[i], static_cast<int>(ops_.size()));
    ops_.push_back(op);
  }
  outputs_.reserve(outputs.size());
  for (const ex& e : outputs) outputs_.push_back(compile(e));
  order_operands_canonically();
}

std::size_t ExpressionTape::OperationKeyHash::operator()(const OperationKey& k) const {
  std::size_t h = static_cast<std::size_t>(k.kind) * 0x9e3779b97f4a7c15ULL ^ static_cast<std::size_t>(k.exponent);
  for (int a : k.args) h = (h ^ static_cast<std::size_t>(a)) * 0x100000001b3ULL;
  return h;
}

int ExpressionTape::compile(const ex& e) {
  const basic* node = &ex_to<basic>(e);
  if (auto it = slot_of_node_.find(node); it != slot_of_node_.end()) return it->second;
  int slot = compile_node(e);
  visited_.push_back(e);
  slot_of_node_.emplace(node, slot);
  return slot;
}

int ExpressionTape::compile_node(const ex& e) {
  const bool operation = is_a<add>(e) || is_a<mul>(e) || is_a<power>(e);
  if (!operation)
    if (auto it = slot_of_.find(e); it != slot_of_.end()) return it->second;
  TapeOp op;
  auto make_constant = [&](TapeOp& c) {
    ex value = e.evalf();
    if (!is_a<numeric>(value) || !ex_to<numeric>(value).is_real())
      throw std::logic_error("ExpressionTape: cannot reduce a constant to a real number");
    c.kind = TapeOp::Kind::constant;
    c.args.clear();
    c.exact = e;
    c.value = ex_to<numeric>(value).to_double();
    // From the exact number where there is one (evalf's float keeps only Digits digits).
    c.wide = wide_value(is_a<numeric>(e) ? ex_to<numeric>(e) : ex_to<numeric>(value));
  };
  if (is_a<symbol>(e)) {
    throw std::logic_error("ExpressionTape: expression contains an unbound symbol " +
                           ex_to<symbol>(e).get_name());
  } else if (operation) {
    op.kind = is_a<add>(e) ? TapeOp::Kind::add : is_a<mul>(e) ? TapeOp::Kind::mul : TapeOp::Kind::pow;
    std::size_t n = op.kind == TapeOp::Kind::pow ? 1 : e.nops();
    bool all_constant = true;
    for (std::size_t i = 0; i < n; ++i) {
      int a = compile(e.op(i));
      op.args.push_back(a);
      all_constant = all_constant && ops_[a].kind == TapeOp::Kind::constant;
    }
    if (op.kind == TapeOp::Kind::pow) {
      ex exponent = e.op(1);
      if (all_constant) {
        make_constant(op);
      } else if (!exponent.info(info_flags::integer)) {
        throw std::logic_error("ExpressionTape: non-integer power of a variable expression");
      } else {
        op.exponent = ex_to<numeric>(exponent).to_long();
      }
    } else if (all_constant) {
      make_constant(op);
    }
  } else {
    make_constant(op);  // numbers, Pi, functions of constants
  }
  if (op.kind == TapeOp::Kind::constant) {
    if (auto it = slot_of_.find(e); it != slot_of_.end()) return it->second;
  } else {
    OperationKey key{op.kind, op.exponent, op.args};
    if (auto it = slot_of_operation_.find(key); it != slot_of_operation_.end()) return it->second;
    slot_of_operation_.emplace(std::move(key), static_cast<int>(ops_.size()));
  }
  int slot = static_cast<int>(ops_.size());
  if (op.kind == TapeOp::Kind::constant) slot_of_.emplace(e, slot);
  ops_.push_back(std::move(op));
  return slot;
}

namespace {
long double integer_power(long double x, long n) {
  if (n < 0) return 1.0L / integer_power(x, -n);
  long double r = 1;
  while (n) {
    if (n & 1) r *= x;
    x *= x;
    n >>= 1;
  }
  return r;
}
}  // namespace

std::vector<long double> ExpressionTape::slot_values(const std::vector<double>& input_values) const {
  if (input_values.size() != inputs_.size()) throw std::invalid_argument("ExpressionTape: wrong input count");
  std::vector<long double> slot(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const TapeOp& op = ops_[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: slot[i] = op.wide; break;
      case TapeOp::Kind::input: slot[i] = input_values[op.input]; break;
      case TapeOp::Kind::add: {
        long double s = 0;
        for (int a : op.args) s += slot[a];
        slot[i] = s;
        break;
      }
      case TapeOp::Kind::mul: {
        long double p = 1;
        for (int a : op.args) p *= slot[a];
        slot[i] = p;
        break;
      }
      case TapeOp::Kind::pow: slot[i] = integer_power(slot[op.args[0]], op.exponent); break;
    }
  }
  return slot;
}

std::vector<double> ExpressionTape::evaluate(const std::vector<double>& input_values) const {
  const std::vector<long double> slot = slot_values(input_values);
  std::vector<double> out;
  out.reserve(outputs_.size());
  for (int s : outputs_) out.push_back(static_cast<double>(slot[s]));
  return out;
}

std::vector<ex> ExpressionTape::evaluate_exact(const std::vector<ex>& input_values) const {
  if (input_values.size() != inputs_.size()) throw std::invalid_argument("ExpressionTape: wrong input count");
  std::vector<ex> slot(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const TapeOp& op = ops_[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: slot[i] = op.exact; break;
      case TapeOp::Kind::input: slot[i] = input_values[op.input]; break;
      case TapeOp::Kind::add: {
        exvector terms;
        for (int a : op.args) terms.push_back(slot[a]);
        slot[i] = add(terms);
        break;
      }
      case TapeOp::Kind::mul: {
        exvector factors;
        for (int a : op.args) factors.push_back(slot[a]);
        slot[i] = mul(factors);
        break;
      }
      case TapeOp::Kind::pow: {
        ex base = slot[op.args[0]];
        if (op.exponent < 0 && base.is_zero()) throw std::domain_error("division by zero");
        slot[i] = pow(base, op.exponent);
        break;
      }
    }
  }
  std::vector<ex> out;
  for (int s : outputs_) out.push_back(slot[s]);
  return out;
}

}  // namespace recoverdyn
