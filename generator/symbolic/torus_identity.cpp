#include "generator/symbolic/torus_identity.hpp"

#include "generator/symbolic/expression_tape.hpp"

#include <random>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

std::string TorusIdentityResult::method() const {
  return "exact rational evaluation at " + std::to_string(points) +
         " random torus points (Schwartz-Zippel)";
}

TorusIdentityResult torus_identity_test(const std::vector<ex>& expressions,
                                        const std::vector<Coordinate>& coordinates,
                                        const std::vector<symbol>& symbols_to_sample, int points,
                                        std::uint64_t seed) {
  std::vector<symbol> inputs;
  for (const auto& c : coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);  // q, cos q, sin q are algebraically independent but for c^2+s^2=1
    inputs.push_back(c.qd);
  }
  for (const auto& s : symbols_to_sample) inputs.push_back(s);
  ExpressionTape tape(inputs, expressions);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<long> numerator(-(1L << 31), 1L << 31), denominator(1, 1L << 31);
  auto random_rational = [&] { return numeric(numerator(rng)) / numeric(denominator(rng)); };

  TorusIdentityResult result;
  result.nonzero.assign(expressions.size(), false);
  int attempts = 0;
  while (result.points < points) {
    if (++attempts > 10 * points + 10) throw std::runtime_error("torus identity test: too many singular sample points");
    std::vector<ex> values;
    for (const auto& c : coordinates) {
      if (c.trigonometric()) {
        numeric t = random_rational();
        numeric d = 1 + t * t;
        values.push_back((1 - t * t) / d);
        values.push_back(2 * t / d);
      }
      values.push_back(random_rational());
      values.push_back(random_rational());
    }
    for (std::size_t i = 0; i < symbols_to_sample.size(); ++i) values.push_back(abs(random_rational()) + 1);
    std::vector<ex> out;
    try {
      out = tape.evaluate_exact(values);
    } catch (const std::domain_error&) {
      continue;  // a pole: draw another point
    }
    ++result.points;
    for (std::size_t i = 0; i < out.size(); ++i) {
      ex v = out[i];
      if (!is_a<numeric>(v)) v = v.expand().normal();
      if (!v.is_zero()) result.nonzero[i] = true;
    }
  }
  for (bool nz : result.nonzero) result.identically_zero = result.identically_zero && !nz;
  return result;
}

}  // namespace recoverdyn
