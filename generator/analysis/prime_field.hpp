// Arithmetic in the prime field F_p, p = 2^61 - 1 (a Mersenne prime: reduction by shift and add),
// shared by the exact modular identity tests (modular_torus.hpp, modular_derivatives.hpp).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace recoverdyn {
class ExpressionTape;
}  // namespace recoverdyn

namespace recoverdyn::analysis::field {

using u64 = unsigned long long;
using u128 = unsigned __int128;
constexpr u64 P = (1ULL << 61) - 1;

inline u64 mulmod(u64 a, u64 b) {
  u128 x = static_cast<u128>(a) * b;
  u64 lo = static_cast<u64>(x & P), hi = static_cast<u64>(x >> 61);
  u64 r = lo + hi;
  return r >= P ? r - P : r;
}
inline u64 addmod(u64 a, u64 b) {
  u64 r = a + b;
  return r >= P ? r - P : r;
}
inline u64 powmod(u64 a, u64 e) {
  u64 r = 1;
  while (e) {
    if (e & 1) r = mulmod(r, a);
    a = mulmod(a, a);
    e >>= 1;
  }
  return r;
}
inline u64 inverse(u64 a) { return powmod(a, P - 2); }
// A signed integer (an exponent) as a field element.
inline u64 from_long(long v) { return v >= 0 ? static_cast<u64>(v) % P : P - static_cast<u64>(-v) % P; }

// A rational constant mod p (nullopt: not rational, or its denominator is divisible by p).
std::optional<u64> to_field(const GiNaC::ex& value);
// The tape's constant slots mod p (0 in the other slots); nullopt when one is not representable.
std::optional<std::vector<u64>> tape_constants(const ExpressionTape& tape);

}  // namespace recoverdyn::analysis::field
