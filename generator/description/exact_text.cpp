#include "generator/description/exact_text.hpp"

#include "generator/description/exact_number.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace recoverdyn {

namespace {

std::string integer_text(const GiNaC::numeric& n) {
  std::ostringstream s;
  s << n;
  return s.str();
}

// p/q with q = 2^a 5^b as a finite decimal; nullopt otherwise.
std::optional<std::string> finite_decimal(const GiNaC::numeric& r) {
  GiNaC::numeric den = r.denom();
  int twos = 0, fives = 0;
  while (GiNaC::irem(den, 2).is_zero()) { den = den / 2; ++twos; }
  while (GiNaC::irem(den, 5).is_zero()) { den = den / 5; ++fives; }
  if (den != 1) return std::nullopt;
  int digits = std::max(twos, fives);
  if (digits > 40) return std::nullopt;
  GiNaC::numeric scaled = r * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(digits));  // an integer
  bool negative = scaled < 0;
  std::string text = integer_text(GiNaC::abs(scaled));
  if (digits > 0) {
    if (static_cast<int>(text.size()) <= digits) text = std::string(digits - text.size() + 1, '0') + text;
    text.insert(text.size() - digits, ".");
  }
  return (negative ? "-" : "") + text;
}

std::string rational_text(const GiNaC::numeric& r) {
  if (auto d = finite_decimal(r)) return *d;
  return integer_text(r.numer()) + "/" + integer_text(r.denom());
}

}  // namespace

std::optional<std::string> exact_number_text(const GiNaC::ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(value);
    if (!n.is_rational()) return std::nullopt;
    return rational_text(n);
  }
  GiNaC::ex k = GiNaC::normal(value / GiNaC::Pi);
  if (!GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_rational()) return std::nullopt;
  const auto& r = GiNaC::ex_to<GiNaC::numeric>(k);
  std::string sign = r < 0 ? "-" : "";
  GiNaC::numeric a = GiNaC::abs(r);
  std::string num = a.numer() == 1 ? "pi" : integer_text(a.numer()) + "*pi";
  std::string text = sign + num + (a.denom() == 1 ? "" : "/" + integer_text(a.denom()));
  return text;
}

std::string shortest_double_text(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::optional<GiNaC::numeric> exact_decimal_of_double(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  auto parsed = parse_exact_number(shortest_double_text(value));
  if (!parsed || !GiNaC::is_a<GiNaC::numeric>(*parsed)) return std::nullopt;
  return GiNaC::ex_to<GiNaC::numeric>(*parsed);
}

}  // namespace recoverdyn
