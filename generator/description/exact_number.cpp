#include "generator/description/exact_number.hpp"

#include <cctype>
#include <cmath>

namespace recoverdyn {

namespace {

// [sign] digits [. digits] [e|E [sign] digits]
std::optional<GiNaC::numeric> parse_decimal(const std::string& s) {
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  int fraction_digits = 0;
  bool seen_digit = false;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    digits += s[i++];
    seen_digit = true;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      digits += s[i++];
      ++fraction_digits;
      seen_digit = true;
    }
  }
  if (!seen_digit) return std::nullopt;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    std::string exp_digits;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) exp_digits += s[i++];
    if (exp_digits.empty() || exp_digits.size() > 4) return std::nullopt;
    exponent = std::stol(exp_digits);
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return std::nullopt;
  std::size_t first = digits.find_first_not_of('0');
  GiNaC::numeric mantissa = first == std::string::npos ? GiNaC::numeric(0)
                                                       : GiNaC::numeric(digits.substr(first).c_str());
  long scale = exponent - fraction_digits;
  GiNaC::numeric ten(10);
  GiNaC::numeric value = scale >= 0 ? mantissa * GiNaC::pow(ten, GiNaC::numeric(scale))
                                    : mantissa / GiNaC::pow(ten, GiNaC::numeric(-scale));
  return negative ? -value : value;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::optional<GiNaC::ex> parse_exact_number(const std::string& raw) {
  std::string text = trim(raw);
  if (text.empty() || text.size() > 200) return std::nullopt;
  if (auto d = parse_decimal(text)) return GiNaC::ex(*d);
  // a/b, [k*]pi[/b], -pi ...: split on '/' (at most one) and '*' (at most one).
  std::string numerator = text, denominator;
  if (auto slash = text.find('/'); slash != std::string::npos) {
    numerator = trim(text.substr(0, slash));
    denominator = trim(text.substr(slash + 1));
    // "pi/" or "1/" (nothing after the slash) is not a number
    if (denominator.empty() || denominator.find('/') != std::string::npos) return std::nullopt;
  }
  GiNaC::ex value;
  std::string factor = numerator;
  bool negative = false;
  if (!factor.empty() && (factor[0] == '-' || factor[0] == '+')) {
    negative = factor[0] == '-';
    factor = trim(factor.substr(1));
  }
  if (factor == "pi") {
    value = GiNaC::Pi;
  } else if (auto star = factor.find('*'); star != std::string::npos) {
    auto k = parse_decimal(trim(factor.substr(0, star)));
    if (!k || trim(factor.substr(star + 1)) != "pi") return std::nullopt;
    value = GiNaC::ex(*k) * GiNaC::Pi;
  } else if (auto k = parse_decimal(factor)) {
    value = *k;
  } else {
    return std::nullopt;
  }
  if (negative) value = -value;
  if (!denominator.empty()) {
    auto d = parse_decimal(denominator);
    if (!d || d->is_zero()) return std::nullopt;
    value = value / GiNaC::ex(*d);
  }
  return value;
}

GiNaC::ex snap_angle_to_pi_multiple(const GiNaC::ex& angle) {
  if (!GiNaC::is_a<GiNaC::numeric>(angle)) return angle;
  double x = GiNaC::ex_to<GiNaC::numeric>(angle).to_double();
  double k = std::round(x / (M_PI / 4));
  if (k == 0.0 || std::abs(k) > 64) return angle;
  double nearest = k * (M_PI / 4);
  // The decimal is a double's shortest round trip (17 significant digits at most).
  if (std::abs(x - nearest) <= 4e-16 * std::abs(nearest)) {
    return GiNaC::numeric(static_cast<long>(k), 4) * GiNaC::Pi;
  }
  return angle;
}

bool is_exact_real(const GiNaC::ex& value) {
  GiNaC::ex q = value / GiNaC::Pi;
  if (GiNaC::is_a<GiNaC::numeric>(value)) return GiNaC::ex_to<GiNaC::numeric>(value).is_rational();
  return GiNaC::is_a<GiNaC::numeric>(q) && GiNaC::ex_to<GiNaC::numeric>(q).is_rational();
}

}  // namespace recoverdyn
