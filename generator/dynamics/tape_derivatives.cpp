#include "generator/dynamics/tape_derivatives.hpp"

#include <stdexcept>

namespace recoverdyn {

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

// prod_{j != i} v[args[j]] for every i, by prefix and suffix products (exact with zero factors).
std::vector<long double> cofactors(const std::vector<int>& args, const std::vector<long double>& v) {
  const std::size_t n = args.size();
  std::vector<long double> out(n, 1.0L);
  long double prefix = 1;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = prefix;
    prefix *= v[args[i]];
  }
  long double suffix = 1;
  for (std::size_t i = n; i-- > 0;) {
    out[i] *= suffix;
    suffix *= v[args[i]];
  }
  return out;
}

}  // namespace

TapePoint::TapePoint(const ExpressionTape& tape, const std::vector<double>& inputs)
    : tape_(tape), slots_(tape.slot_values(inputs)) {}

std::vector<double> TapePoint::outputs() const {
  std::vector<double> out;
  out.reserve(tape_.output_slots().size());
  for (int s : tape_.output_slots()) out.push_back(static_cast<double>(slots_[s]));
  return out;
}

std::vector<double> TapePoint::tangent(const std::vector<double>& input_tangent) const {
  if (input_tangent.size() != tape_.inputs().size()) throw std::invalid_argument("TapePoint: wrong tangent size");
  const auto& ops = tape_.ops();
  std::vector<long double> t(ops.size(), 0.0L);
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: break;
      case TapeOp::Kind::input: t[i] = input_tangent[op.input]; break;
      case TapeOp::Kind::add:
        for (int a : op.args) t[i] += t[a];
        break;
      case TapeOp::Kind::mul: {
        bool any = false;
        for (int a : op.args) any = any || t[a] != 0;
        if (!any) break;
        std::vector<long double> c = cofactors(op.args, slots_);
        for (std::size_t k = 0; k < op.args.size(); ++k) t[i] += c[k] * t[op.args[k]];
        break;
      }
      case TapeOp::Kind::pow: {
        const int a = op.args[0];
        if (t[a] != 0) t[i] = static_cast<long double>(op.exponent) * integer_power(slots_[a], op.exponent - 1) * t[a];
        break;
      }
    }
  }
  std::vector<double> out;
  out.reserve(tape_.output_slots().size());
  for (int s : tape_.output_slots()) out.push_back(static_cast<double>(t[s]));
  return out;
}

std::vector<double> TapePoint::gradient(const std::vector<double>& weights) const {
  const auto& outs = tape_.output_slots();
  if (weights.size() != outs.size()) throw std::invalid_argument("TapePoint: wrong weight count");
  const auto& ops = tape_.ops();
  std::vector<long double> adj(ops.size(), 0.0L);
  for (std::size_t k = 0; k < outs.size(); ++k) adj[outs[k]] += weights[k];
  std::vector<long double> grad(tape_.inputs().size(), 0.0L);
  for (std::size_t i = ops.size(); i-- > 0;) {
    const long double a = adj[i];
    if (a == 0) continue;
    const TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: break;
      case TapeOp::Kind::input: grad[op.input] += a; break;
      case TapeOp::Kind::add:
        for (int arg : op.args) adj[arg] += a;
        break;
      case TapeOp::Kind::mul: {
        std::vector<long double> c = cofactors(op.args, slots_);
        for (std::size_t k = 0; k < op.args.size(); ++k) adj[op.args[k]] += a * c[k];
        break;
      }
      case TapeOp::Kind::pow: {
        const int arg = op.args[0];
        adj[arg] += a * static_cast<long double>(op.exponent) * integer_power(slots_[arg], op.exponent - 1);
        break;
      }
    }
  }
  return std::vector<double>(grad.begin(), grad.end());
}

}  // namespace recoverdyn
