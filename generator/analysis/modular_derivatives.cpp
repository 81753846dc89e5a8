#include "generator/analysis/modular_derivatives.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/prime_field.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace recoverdyn::analysis {

using namespace GiNaC;
using namespace field;

std::optional<u64> field::to_field(const ex& value) {
  if (!is_a<numeric>(value)) return std::nullopt;
  const numeric& v = ex_to<numeric>(value);
  if (!v.is_rational()) return std::nullopt;
  auto reduce = [](const numeric& integer) {
    const numeric modulus(static_cast<unsigned long>(P));
    numeric r = mod(integer, modulus);  // in [0, P)
    if (r.is_negative()) r += modulus;
    return static_cast<u64>(r.to_long());
  };
  u64 num = reduce(v.numer()), den = reduce(v.denom());
  if (den == 0) return std::nullopt;
  return mulmod(num, inverse(den));
}

std::optional<std::vector<u64>> field::tape_constants(const ExpressionTape& tape) {
  const auto& ops = tape.ops();
  std::vector<u64> constants(ops.size(), 0);
  for (std::size_t k = 0; k < ops.size(); ++k)
    if (ops[k].kind == TapeOp::Kind::constant) {
      auto c = to_field(ops[k].exact);
      if (!c) return std::nullopt;
      constants[k] = *c;
    }
  return constants;
}

namespace {

// Values and derivatives of every slot at one point: slot k holds value[k] and
// derivative[k * m + d] along direction d (m directions). False at a pole (a zero divisor).
class DualEvaluator {
 public:
  DualEvaluator(const ExpressionTape& tape, std::vector<u64> constants, std::size_t directions)
      : tape_(tape), constants_(std::move(constants)), m_(directions), value_(tape.size()),
        derivative_(tape.size() * directions) {}

  // inputs[i], input_derivatives[i * m + d]: the point and the derivatives of the inputs.
  bool run(const std::vector<u64>& inputs, const std::vector<u64>& input_derivatives) {
    const auto& ops = tape_.ops();
    for (std::size_t k = 0; k < ops.size(); ++k) {
      const TapeOp& op = ops[k];
      u64* dk = &derivative_[k * m_];
      switch (op.kind) {
        case TapeOp::Kind::constant:
          value_[k] = constants_[k];
          std::fill(dk, dk + m_, 0);
          break;
        case TapeOp::Kind::input:
          value_[k] = inputs[op.input];
          std::copy(&input_derivatives[op.input * m_], &input_derivatives[op.input * m_] + m_, dk);
          break;
        case TapeOp::Kind::add: {
          u64 v = 0;
          std::fill(dk, dk + m_, 0);
          for (int a : op.args) {
            v = addmod(v, value_[a]);
            const u64* da = &derivative_[a * m_];
            for (std::size_t d = 0; d < m_; ++d) dk[d] = addmod(dk[d], da[d]);
          }
          value_[k] = v;
          break;
        }
        case TapeOp::Kind::mul: {
          // (v, dv) *= (va, dva): dv <- dv va + v dva, then v <- v va.
          u64 v = 1;
          std::fill(dk, dk + m_, 0);
          for (int a : op.args) {
            const u64 va = value_[a];
            const u64* da = &derivative_[a * m_];
            for (std::size_t d = 0; d < m_; ++d) dk[d] = addmod(mulmod(dk[d], va), mulmod(v, da[d]));
            v = mulmod(v, va);
          }
          value_[k] = v;
          break;
        }
        case TapeOp::Kind::pow: {
          // d(b^e) = e b^(e-1) db, with b^(e-1) through the inverse for e - 1 < 0.
          const u64 b = value_[op.args[0]];
          const long e = op.exponent;
          if (e - 1 < 0 && b == 0) return false;
          const u64 below =
              e - 1 >= 0 ? powmod(b, static_cast<u64>(e - 1)) : powmod(inverse(b), static_cast<u64>(1 - e));
          value_[k] = mulmod(below, b);
          const u64 factor = mulmod(from_long(e), below);
          const u64* db = &derivative_[op.args[0] * m_];
          for (std::size_t d = 0; d < m_; ++d) dk[d] = mulmod(factor, db[d]);
          break;
        }
      }
    }
    return true;
  }
  u64 value(int slot) const { return value_[slot]; }
  u64 derivative(int slot, std::size_t d) const { return derivative_[slot * m_ + d]; }

 private:
  const ExpressionTape& tape_;
  std::vector<u64> constants_;
  std::size_t m_;
  std::vector<u64> value_, derivative_;
};

}  // namespace

std::optional<ModularDerivativeResult> modular_derivative_test(const std::vector<ex>& expressions,
                                                               const std::vector<Coordinate>& coordinates,
                                                               const std::vector<int>& directions, int points,
                                                               u64 seed) {
  for (int k : directions)
    if (coordinates.at(k).quasi) throw std::logic_error("modular_derivative_test: a quasi-velocity has no coordinate");
  ExpressionTape tape(coordinate_inputs(coordinates), expressions);
  std::optional<std::vector<u64>> constants = tape_constants(tape);
  if (!constants) return std::nullopt;
  const std::size_t m = directions.size(), n_out = expressions.size();
  DualEvaluator eval(tape, std::move(*constants), m);
  const auto& out = tape.output_slots();
  ModularDerivativeResult result;
  result.value_nonzero.assign(n_out, false);
  result.derivative_nonzero.assign(m, std::vector<bool>(n_out, false));
  result.points.assign(m, 0);
  // Round 1: one point for everything; round 2 (only if something is still zero): `points` points
  // from the same seed, so a zero is always decided on exactly `points` points.
  for (int round = 0; round < 2; ++round) {
    const int wanted = round == 0 ? 1 : points;
    std::vector<bool> open(m, false);
    bool any_open = round == 0;
    for (std::size_t d = 0; d < m && round == 1; ++d) {
      for (std::size_t i = 0; i < n_out; ++i) open[d] = open[d] || result.derivative_nonzero[d][i];
      open[d] = !open[d];
      any_open = any_open || open[d];
    }
    bool values_open = true;
    for (std::size_t i = 0; i < n_out; ++i) values_open = values_open && !result.value_nonzero[i];
    if (round == 1 && !any_open && !values_open) break;
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<u64> draw(1, P - 1);
    int used = 0;
    for (int attempt = 0; used < wanted && attempt < 10 * wanted + 10; ++attempt) {
      std::vector<u64> inputs, input_derivatives;
      bool bad = false;
      for (std::size_t j = 0; j < coordinates.size(); ++j) {
        const Coordinate& c = coordinates[j];
        const u64 t = draw(rng), t2 = mulmod(t, t), den = addmod(1, t2);
        if (den == 0) bad = true;
        const u64 inv = den ? inverse(den) : 0;
        auto along = [&](std::vector<u64> per_direction) {  // one input's derivative per direction
          input_derivatives.insert(input_derivatives.end(), per_direction.begin(), per_direction.end());
        };
        std::vector<u64> zero(m, 0), dc(m, 0), ds(m, 0), dq(m, 0);
        if (c.trigonometric()) {
          const u64 cv = mulmod(addmod(1, P - t2), inv), sv = mulmod(addmod(t, t), inv);
          for (std::size_t d = 0; d < m; ++d)
            if (directions[d] == static_cast<int>(j)) dc[d] = (P - sv) % P, ds[d] = cv;
          inputs.push_back(cv);
          along(dc);
          inputs.push_back(sv);
          along(ds);
        } else {
          for (std::size_t d = 0; d < m; ++d)
            if (directions[d] == static_cast<int>(j)) dq[d] = 1;
          inputs.push_back(t);
          along(dq);
        }
        inputs.push_back(draw(rng));  // the rate (H does not depend on it)
        along(zero);
      }
      if (bad || !eval.run(inputs, input_derivatives)) continue;
      ++used;
      for (std::size_t i = 0; i < n_out; ++i) {
        if (eval.value(out[i]) != 0) result.value_nonzero[i] = true;
        for (std::size_t d = 0; d < m; ++d)  // a direction decided on one point keeps that point's answer
          if ((round == 0 || open[d]) && eval.derivative(out[i], d) != 0) result.derivative_nonzero[d][i] = true;
      }
    }
    for (std::size_t d = 0; d < m; ++d)
      if (round == 0 || open[d]) result.points[d] = used;
    if (round == 0 || values_open) result.value_points = used;
  }
  return result;
}

}  // namespace recoverdyn::analysis
