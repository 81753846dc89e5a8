#include "generator/analysis/trig_zero_set.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <fmt/format.h>

#include <cmath>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

// The coordinates whose variables occur in e.
std::vector<const Coordinate*> occurring(const ex& e, const std::vector<Coordinate>& coordinates) {
  std::vector<const Coordinate*> out;
  for (const auto& c : coordinates)
    if (e.has(c.c) || e.has(c.s) || e.has(c.q)) out.push_back(&c);
  return out;
}

bool free_of_coordinates(const ex& e, const std::vector<Coordinate>& coordinates) {
  return occurring(e, coordinates).empty();
}

double to_double(const ex& e) { return ex_to<numeric>(e.evalf()).to_double(); }

double wrap_degrees(double deg) {
  while (deg <= -180) deg += 360;
  while (deg > 180) deg -= 360;
  if (std::abs(deg) < 1e-12) deg = 0;
  return deg;
}

// "-(n)/(d)" with factored numerator and denominator. normal() and factor() choose the signs of
// the parts from GiNaC's operand order, so each part is printed with its leading term positive
// and the signs they gave up are pulled out in front.
std::pair<std::string, std::string> ratio(const ex& value) {
  ex nd = value.normal().numer_denom();
  ex num = factor_expanded(nd.op(0)), den = factor_expanded(nd.op(1));
  bool negative = false;
  for (ex* part : {&num, &den}) {
    ex positive = sign_normalized(*part);
    if (!positive.is_equal(*part)) negative = !negative;
    *part = positive;
  }
  const std::string sign = negative ? "-" : "";
  if (den.is_equal(1)) return {sign + "(" + to_text(num) + ")", sign + to_latex(num)};
  return {sign + "(" + to_text(num) + ")/(" + to_text(den) + ")",
          sign + "\\frac{" + to_latex(num) + "}{" + to_latex(den) + "}"};
}

}  // namespace

std::string format_degrees(double degrees) { return fmt::format("{:.2f} deg", degrees); }

std::string ZeroSet::summary() const {
  switch (kind) {
    case Kind::never:
      return "never (nonzero for every configuration)";
    case Kind::everywhere:
      return "identically zero";
    case Kind::angles: {
      std::string s = exact_form + ": " + coordinate + " = ";
      for (std::size_t k = 0; k < angles_deg.size(); ++k) s += (k ? ", " : "") + format_degrees(angles_deg[k]);
      if (!symbolic_form.empty()) s += "  [" + symbolic_form + "]";
      return s;
    }
    case Kind::equation:
      return "where " + equation;
    case Kind::not_computed:
      return equation.empty() ? "not computed" : equation;
  }
  return "";
}

ZeroSet zero_set_of(const ex& numerator, const std::optional<ex>& symbolic_numerator,
                    const std::vector<Coordinate>& coordinates) {
  ZeroSet z;
  // Only the zero set matters, not the sign, which canonical_numerator() leaves to GiNaC.
  ex p = sign_normalized(numerator.expand());
  if (p.is_zero()) {
    z.kind = ZeroSet::Kind::everywhere;
    return z;
  }
  auto vars = occurring(p, coordinates);
  if (vars.empty()) {
    z.kind = ZeroSet::Kind::never;
    return z;
  }
  TrigCanonicalizer canon(coordinates);
  auto as_equation = [&] {
    z.kind = ZeroSet::Kind::equation;
    ex shown = canon.to_trig_functions(p);
    z.equation = to_text(shown) + " = 0";
    z.equation_latex = to_latex(shown) + " = 0";
    return z;
  };
  if (vars.size() != 1 || !vars.front()->trigonometric()) return as_equation();
  const Coordinate& q = *vars.front();
  z.coordinate = q.name;
  const int dc = p.degree(q.c), ds = p.degree(q.s);
  ex b = p.coeff(q.s, 1), rest = p.coeff(q.s, 0);
  if (!free_of_coordinates(b, coordinates) || !is_a<numeric>(b)) return as_equation();
  // rest is a polynomial in c only
  if (ds == 0 && dc == 2) {
    // quadratic in cos q: A c^2 + B c + D = 0
    ex A = rest.coeff(q.c, 2), B = rest.coeff(q.c, 1), D = rest.coeff(q.c, 0);
    if (!is_a<numeric>(A) || !is_a<numeric>(B) || !is_a<numeric>(D)) return as_equation();
    numeric disc = ex_to<numeric>(B * B - 4 * A * D);
    z.kind = ZeroSet::Kind::angles;
    z.exact_form = to_text(canon.to_trig_functions(p)) + " = 0";
    z.exact_form_latex = to_latex(canon.to_trig_functions(p)) + " = 0";
    if (disc.is_negative()) {
      z.kind = ZeroSet::Kind::never;
      return z;
    }
    double a = to_double(A), bb = to_double(B), sq = std::sqrt(disc.to_double());
    for (double root : {(-bb + sq) / (2 * a), (-bb - sq) / (2 * a)}) {
      if (root < -1 || root > 1) continue;
      double deg = std::acos(root) * 180 / M_PI;
      for (double d : {deg, -deg}) {
        d = wrap_degrees(d);
        bool seen = false;
        for (double o : z.angles_deg) seen = seen || std::abs(o - d) < 1e-9;
        if (!seen) z.angles_deg.push_back(d);
      }
    }
    if (z.angles_deg.empty()) z.kind = ZeroSet::Kind::never;
    return z;
  }
  if (dc > 1) return as_equation();
  ex a = rest.coeff(q.c, 1), d = rest.coeff(q.c, 0);
  if (!is_a<numeric>(a) || !is_a<numeric>(d)) return as_equation();
  const numeric A = ex_to<numeric>(a), B = ex_to<numeric>(b), D = ex_to<numeric>(d);
  z.kind = ZeroSet::Kind::angles;
  const std::string cq = "cos(" + q.name + ")", sq = "sin(" + q.name + ")";
  const std::string cl = "\\cos " + to_latex(q.q), sl = "\\sin " + to_latex(q.q);
  if (B.is_zero()) {
    ex value = -D / A;
    z.exact_form = cq + " = " + to_text(value);
    z.exact_form_latex = cl + " = " + to_latex(value);
    numeric v = ex_to<numeric>(value);
    if (abs(v) > 1) {
      z.kind = ZeroSet::Kind::never;
    } else {
      double deg = std::acos(v.to_double()) * 180 / M_PI;
      z.angles_deg.push_back(wrap_degrees(deg));
      if (std::abs(wrap_degrees(-deg) - wrap_degrees(deg)) > 1e-9) z.angles_deg.push_back(wrap_degrees(-deg));
    }
  } else if (A.is_zero()) {
    ex value = -D / B;
    z.exact_form = sq + " = " + to_text(value);
    z.exact_form_latex = sl + " = " + to_latex(value);
    numeric v = ex_to<numeric>(value);
    if (abs(v) > 1) {
      z.kind = ZeroSet::Kind::never;
    } else {
      double deg = std::asin(v.to_double()) * 180 / M_PI;
      z.angles_deg.push_back(wrap_degrees(deg));
      if (std::abs(wrap_degrees(180 - deg) - wrap_degrees(deg)) > 1e-9) z.angles_deg.push_back(wrap_degrees(180 - deg));
    }
  } else {
    ex lhs = a * cos(q.q) + b * sin(q.q);
    z.exact_form = to_text(lhs) + " = " + to_text(-d);
    z.exact_form_latex = to_latex(lhs) + " = " + to_latex(-d);
    numeric R2 = A * A + B * B;
    if (D * D > R2) {
      z.kind = ZeroSet::Kind::never;
    } else {
      double R = std::sqrt(R2.to_double()), phi = std::atan2(B.to_double(), A.to_double());
      double delta = std::acos(-D.to_double() / R);
      for (double t : {phi + delta, phi - delta}) {
        double deg = wrap_degrees(t * 180 / M_PI);
        bool seen = false;
        for (double o : z.angles_deg) seen = seen || std::abs(o - deg) < 1e-9;
        if (!seen) z.angles_deg.push_back(deg);
      }
    }
  }
  // The same condition with the design symbols kept: a(params) cos q + d(params) = 0.
  if (symbolic_numerator && z.kind != ZeroSet::Kind::equation) {
    ex ps = symbolic_numerator->expand();
    auto svars = occurring(ps, coordinates);
    if (svars.size() == 1 && svars.front()->name == q.name && ps.degree(q.c) == 1 && ps.degree(q.s) == 0) {
      auto [t, l] = ratio(-ps.coeff(q.c, 0) / ps.coeff(q.c, 1));
      z.symbolic_form = cq + " = " + t;
      z.symbolic_form_latex = cl + " = " + l;
    } else if (svars.size() == 1 && svars.front()->name == q.name && ps.degree(q.s) == 1 && ps.degree(q.c) == 0) {
      auto [t, l] = ratio(-ps.coeff(q.s, 0) / ps.coeff(q.s, 1));
      z.symbolic_form = sq + " = " + t;
      z.symbolic_form_latex = sl + " = " + l;
    }
  }
  return z;
}

}  // namespace recoverdyn::analysis
