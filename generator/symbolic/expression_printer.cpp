#include "generator/symbolic/expression_printer.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <unordered_map>

namespace recoverdyn {

using namespace GiNaC;

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])), db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      std::size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
      std::size_t si = i, sj = j;  // skip leading zeros: compare the numbers by length, then digits
      while (si + 1 < ei && a[si] == '0') ++si;
      while (sj + 1 < ej && b[sj] == '0') ++sj;
      if (ei - si != ej - sj) return ei - si < ej - sj;
      const int c = a.compare(si, ei - si, b, sj, ej - sj);
      if (c != 0) return c < 0;
      i = ei;
      j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  if (i < a.size() || j < b.size()) return a.size() - i < b.size() - j;
  return a < b;  // equal as numbers ("q01", "q1"): still a strict order
}

namespace {

enum class Format { text, latex };

// How tightly a printed piece binds, to decide parentheses.
enum Level { sum_level = 1, product_level = 2, power_level = 3, atom_level = 4 };

struct Piece {
  std::string s;
  int level = atom_level;
};

// base^exponent inside a product; the exponent is a number or an expression.
struct Factor {
  ex base, exponent;
};

// One term of a sum after sign normalization: coefficient * product of factors.
struct Term {
  numeric coefficient;
  std::vector<Factor> factors;
  std::string key;  // canonical text of the factors (coefficient 1)
  double degree = 0;
};

bool is_odd_integer(const ex& e) { return is_a<numeric>(e) && ex_to<numeric>(e).is_odd(); }
bool is_integer_exponent(const ex& e) { return is_a<numeric>(e) && ex_to<numeric>(e).is_integer(); }
bool negative_number(const ex& e) { return is_a<numeric>(e) && ex_to<numeric>(e).is_negative(); }

// Kind order of a product's factors: numbers under roots, symbols, functions, the rest, sums.
int factor_rank(const ex& base) {
  if (is_a<numeric>(base)) return 0;
  if (is_a<symbol>(base) || is_a<constant>(base)) return 1;
  if (is_a<function>(base)) return 2;
  if (is_a<add>(base)) return 4;
  return 3;
}

std::string join(const std::vector<Piece>& parts, const std::string& separator, int parenthesize_below,
                 const std::string& open, const std::string& close) {
  std::string out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string sep = separator;
    // LaTeX juxtaposition of two numbers would read as one number.
    if (k && separator == " " && !parts[k].s.empty() && std::isdigit(static_cast<unsigned char>(parts[k].s[0])))
      sep = " \\cdot ";
    if (k) out += sep;
    out += parts[k].level < parenthesize_below ? open + parts[k].s + close : parts[k].s;
  }
  return out;
}

class Printer {
 public:
  Piece print(const ex& e, Format f) {
    auto& cache = cache_[f == Format::text ? 0 : 1];
    auto it = cache.find(e);
    if (it != cache.end()) return it->second;
    Piece p = compute(e, f);
    cache.emplace(e, p);
    return p;
  }
  std::string key(const ex& e) { return print(e, Format::text).s; }

  // The terms of a sum in canonical order (cached: nested products ask for them repeatedly).
  const std::vector<Term>& terms_of(const ex& sum) {
    auto cached = terms_.find(sum);
    if (cached != terms_.end()) return cached->second;
    std::vector<Term> terms;
    for (const auto& t : sum) {
      Term term;
      term.factors = factors_of(t, term.coefficient);
      normalize_signs(term.coefficient, term.factors);
      term.key = product(numeric(1), term.factors, Format::text).s;
      for (const auto& f : term.factors)
        term.degree += is_a<numeric>(f.exponent) ? ex_to<numeric>(f.exponent).to_double() : 1.0;
      terms.push_back(std::move(term));
    }
    std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
      if (a.factors.empty() != b.factors.empty()) return b.factors.empty();  // the constant last
      if (a.degree != b.degree) return a.degree > b.degree;
      if (a.key != b.key) return natural_less(a.key, b.key);
      return natural_less(ginac_text(a.coefficient, Format::text), ginac_text(b.coefficient, Format::text));
    });
    return terms_.emplace(sum, std::move(terms)).first->second;
  }

 private:
  Piece compute(const ex& e, Format f) {
    if (is_a<numeric>(e)) return number(ex_to<numeric>(e), f);
    if (is_a<symbol>(e) || is_a<constant>(e)) return {ginac_text(e, f), atom_level};
    if (is_a<add>(e)) return sum(e, f);
    // An integer power of a sum goes through product() too, for the sign of the sum.
    if (is_a<mul>(e) || (is_a<power>(e) && (negative_number(e.op(1)) || is_integer_exponent(e.op(1))))) {
      numeric coefficient(1);
      std::vector<Factor> factors = factors_of(e, coefficient);
      return product(coefficient, factors, f);
    }
    if (is_a<power>(e)) return power_of(e.op(0), e.op(1), f);
    if (is_a<function>(e)) return function_call(e, f);
    return {ginac_text(e, f), atom_level};  // relations, lists, matrices: not printed by recoverdyn
  }

  static std::string ginac_text(const ex& e, Format f) {
    std::ostringstream s;
    if (f == Format::latex) s << latex;
    s << e;
    return s.str();
  }

  static Piece number(const numeric& n, Format f) {
    if (!n.is_real()) return {ginac_text(n, f), sum_level};  // a+b*I
    const bool plain = n.is_integer() ? !n.is_negative() : (n.is_real() && !n.is_rational() && !n.is_negative());
    return {ginac_text(n, f), plain ? atom_level : product_level};
  }

  static Factor factor_of(const ex& e) {
    if (is_a<power>(e)) return {e.op(0), e.op(1)};
    return {e, 1};
  }

  static std::vector<Factor> factors_of(const ex& e, numeric& coefficient) {
    coefficient = 1;
    std::vector<Factor> out;
    auto take = [&](const ex& x) {
      if (is_a<numeric>(x)) coefficient *= ex_to<numeric>(x);
      else out.push_back(factor_of(x));
    };
    if (is_a<mul>(e)) {
      for (const auto& x : e) take(x);
    } else {
      take(e);
    }
    return out;
  }

  // Each sum raised to an integer power gets its leading term positive; the sign it gave up goes
  // to the coefficient when the power is odd.
  void normalize_signs(numeric& coefficient, std::vector<Factor>& factors) {
    for (auto& f : factors) {
      if (!is_a<add>(f.base) || !is_integer_exponent(f.exponent)) continue;
      if (!terms_of(f.base).front().coefficient.is_negative()) continue;
      f.base = -f.base;  // GiNaC distributes the number over the sum
      if (is_odd_integer(f.exponent)) coefficient = -coefficient;
    }
  }

  bool factor_less(const Factor& a, const Factor& b) {
    const int ra = factor_rank(a.base), rb = factor_rank(b.base);
    if (ra != rb) return ra < rb;
    const std::string ka = key(a.base), kb = key(b.base);
    if (ka != kb) return natural_less(ka, kb);
    return natural_less(key(a.exponent), key(b.exponent));
  }

  Piece product(numeric coefficient, std::vector<Factor> factors, Format f) {
    normalize_signs(coefficient, factors);
    std::vector<Factor> upper, lower;
    for (const auto& x : factors) {
      if (negative_number(x.exponent)) lower.push_back({x.base, -x.exponent});
      else upper.push_back(x);
    }
    auto by_key = [this](const Factor& a, const Factor& b) { return factor_less(a, b); };
    std::sort(upper.begin(), upper.end(), by_key);
    std::sort(lower.begin(), lower.end(), by_key);
    const bool negative = coefficient.is_negative();  // false for a complex number: printed as is
    const numeric magnitude = negative ? -coefficient : coefficient;
    std::vector<Piece> top, bottom;
    if (magnitude.is_rational()) {
      if (!magnitude.numer().is_equal(1) || upper.empty()) top.push_back(number(magnitude.numer(), f));
      if (!magnitude.denom().is_equal(1)) bottom.push_back(number(magnitude.denom(), f));
    } else {
      top.push_back(number(magnitude, f));
    }
    for (const auto& x : upper) top.push_back(power_of(x.base, x.exponent, f));
    for (const auto& x : lower) bottom.push_back(power_of(x.base, x.exponent, f));
    if (!negative && bottom.empty() && top.size() == 1) return top.front();
    const std::string sign = negative ? "-" : "";
    if (f == Format::text) {
      std::string s = join(top, "*", product_level, "(", ")");
      if (!bottom.empty()) {
        const bool bare = bottom.size() == 1 && bottom.front().level >= power_level;
        const std::string below = bottom.size() == 1 ? bottom.front().s : join(bottom, "*", product_level, "(", ")");
        s += "/" + (bare ? below : "(" + below + ")");
      }
      return {sign + s, product_level};
    }
    // In a fraction a lone sum needs no parentheses: \frac{a}{b+c}.
    const int top_parens = top.size() == 1 ? 0 : product_level, bottom_parens = bottom.size() == 1 ? 0 : product_level;
    std::string s = join(top, " ", bottom.empty() ? product_level : top_parens, "\\left(", "\\right)");
    if (!bottom.empty()) s = "\\frac{" + s + "}{" + join(bottom, " ", bottom_parens, "\\left(", "\\right)") + "}";
    return {sign + s, negative ? product_level : (bottom.empty() ? product_level : atom_level)};
  }

  Piece power_of(const ex& base, const ex& exponent, Format f) {
    if (exponent.is_equal(1)) return print(base, f);
    const Piece b = print(base, f);
    if (exponent.is_equal(numeric(1, 2)))
      return {f == Format::text ? "sqrt(" + b.s + ")" : "\\sqrt{" + b.s + "}", atom_level};
    const Piece x = print(exponent, f);
    if (f == Format::text) {
      const std::string bs = b.level < atom_level ? "(" + b.s + ")" : b.s;
      const bool plain = x.level == atom_level && !is_a<function>(exponent);
      return {bs + "^" + (plain ? x.s : "(" + x.s + ")"), power_level};
    }
    const std::string bs = b.level < atom_level ? "\\left(" + b.s + "\\right)" : b.s;
    return {bs + "^{" + x.s + "}", power_level};
  }

  Piece sum(const ex& e, Format f) {
    std::string s;
    bool first = true;
    for (const Term& t : terms_of(e)) {
      const bool negative = t.coefficient.is_negative();
      s += negative ? "-" : (first ? "" : "+");
      s += product(negative ? -t.coefficient : t.coefficient, t.factors, f).s;
      first = false;
    }
    return {s, sum_level};
  }

  Piece function_call(const ex& e, Format f) {
    const std::string name = ex_to<function>(e).get_name();
    std::vector<Piece> args;
    for (const auto& a : e) args.push_back(print(a, f));
    const std::string list = join(args, ",", 0, "", "");
    if (f == Format::text) return {name + "(" + list + ")", atom_level};
    if (name == "abs") return {"\\left|" + list + "\\right|", atom_level};
    static const std::map<std::string, std::string> named = {
        {"sin", "\\sin"},       {"cos", "\\cos"},       {"tan", "\\tan"},       {"asin", "\\arcsin"},
        {"acos", "\\arccos"},   {"atan", "\\arctan"},   {"sinh", "\\sinh"},     {"cosh", "\\cosh"},
        {"tanh", "\\tanh"},     {"exp", "\\exp"},       {"log", "\\ln"}};
    auto it = named.find(name);
    const std::string head = it != named.end() ? it->second : "\\operatorname{" + name + "}";
    return {head + "\\left(" + list + "\\right)", atom_level};
  }

  std::unordered_map<ex, Piece, std::hash<ex>, ex_is_equal> cache_[2];
  std::unordered_map<ex, std::vector<Term>, std::hash<ex>, ex_is_equal> terms_;
};

}  // namespace

std::string to_text(const ex& e) { return Printer().print(e, Format::text).s; }

std::string to_latex(const ex& e) { return Printer().print(e, Format::latex).s; }

ex sign_normalized(const ex& e) {
  const std::string text = to_text(e);
  return !text.empty() && text[0] == '-' ? ex(-e) : e;
}

ex factor_expanded(const ex& e) {
  auto expanded = [](const ex& f) { return is_a<power>(f) ? pow(f.op(0).expand(), f.op(1)) : f.expand(); };
  const ex f = factor(e);
  if (!is_a<mul>(f)) return expanded(f);
  exvector factors;
  for (const auto& x : f) factors.push_back(expanded(x));
  return mul(factors);
}

bool canonical_less(const ex& a, const ex& b) { return natural_less(to_text(a), to_text(b)); }

void sort_canonically(std::vector<ex>& expressions) {
  Printer printer;
  std::vector<std::pair<std::string, ex>> keyed;
  for (const auto& e : expressions) keyed.emplace_back(printer.key(e), e);
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return natural_less(a.first, b.first); });
  for (std::size_t k = 0; k < keyed.size(); ++k) expressions[k] = keyed[k].second;
}

}  // namespace recoverdyn
