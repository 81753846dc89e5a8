#include "generator/analysis/modular_torus.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/prime_field.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <random>

namespace recoverdyn::analysis {

using namespace GiNaC;

using namespace field;

std::optional<ModularTorusResult> modular_torus_test(const std::vector<ex>& expressions,
                                                     const std::vector<Coordinate>& coordinates,
                                                     const std::vector<symbol>& parameters, int points, u64 seed) {
  ExpressionTape tape(coordinate_inputs(coordinates, parameters), expressions);
  const auto& ops = tape.ops();
  const std::optional<std::vector<u64>> folded = tape_constants(tape);
  if (!folded) return std::nullopt;
  const std::vector<u64>& constants = *folded;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<u64> field(1, P - 1);
  ModularTorusResult result;
  result.nonzero.assign(expressions.size(), false);
  std::vector<u64> slot(ops.size());
  for (int attempt = 0; result.points < points && attempt < 10 * points + 10; ++attempt) {
    std::vector<u64> inputs;
    bool bad = false;
    for (const auto& c : coordinates) {
      u64 t = field(rng);
      u64 t2 = mulmod(t, t), den = addmod(1, t2);
      if (den == 0) bad = true;
      u64 inv = den ? inverse(den) : 0;
      if (c.trigonometric()) {
        inputs.push_back(mulmod(addmod(1, P - t2), inv));
        inputs.push_back(mulmod(addmod(t, t), inv));
      } else {
        inputs.push_back(t);
      }
      inputs.push_back(field(rng));
    }
    for (std::size_t i = 0; i < parameters.size(); ++i) inputs.push_back(field(rng));
    if (bad) continue;
    for (std::size_t k = 0; k < ops.size() && !bad; ++k) {
      const TapeOp& op = ops[k];
      switch (op.kind) {
        case TapeOp::Kind::constant: slot[k] = constants[k]; break;
        case TapeOp::Kind::input: slot[k] = inputs[op.input]; break;
        case TapeOp::Kind::add: {
          u64 s = 0;
          for (int a : op.args) s = addmod(s, slot[a]);
          slot[k] = s;
          break;
        }
        case TapeOp::Kind::mul: {
          u64 m = 1;
          for (int a : op.args) m = mulmod(m, slot[a]);
          slot[k] = m;
          break;
        }
        case TapeOp::Kind::pow: {
          u64 base = slot[op.args[0]];
          long e = op.exponent;
          if (e < 0) {
            if (base == 0) {
              bad = true;  // a pole at this point: draw another
              break;
            }
            base = inverse(base);
            e = -e;
          }
          slot[k] = powmod(base, static_cast<u64>(e));
          break;
        }
      }
    }
    if (bad) continue;
    ++result.points;
    const auto& out = tape.output_slots();
    for (std::size_t i = 0; i < out.size(); ++i)
      if (slot[out[i]] != 0) result.nonzero[i] = true;
  }
  return result;
}

}  // namespace recoverdyn::analysis
