// The one printer for every expression recoverdyn shows: `derive` (text, --latex, --json), the
// `analyze` reports, CLI messages and comments in generated code.
//
// Why not GiNaC's own printing: GiNaC keeps the operands of a sum or product in the order of their
// hash values, and those hashes include the addresses of GiNaC's type-info objects, so with
// address-space randomization the same expression prints as `b+a` in one run and `a+b` in the
// next. normal() and factor() also pick the sign of a numerator, denominator or factor from the
// first variable met in that order ((a-b)/(c-d) in one run, (b-a)/(d-c) in the next). This printer
// makes the text a function of the expression's value structure alone:
//   - the terms of a sum are ordered by descending total degree, then by their printed text in
//     natural order (q2 before q10), the constant term last;
//   - a product prints its number first, then its factors ordered by kind (symbols and their
//     powers, functions, sums) and text; factors with a negative exponent form a denominator;
//   - every sum that is a factor of a product (or of a fraction) is printed with its leading term
//     positive: the sign moves to the product (odd integer power) or vanishes (even power).
// Text output is GiNaC-parsable (`a*b^2/(3*c)`, `sqrt(x)`, `cos(q1)`); LaTeX uses \frac, \sqrt,
// \cos, ... with the symbols' GiNaC LaTeX names.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn {

std::string to_text(const GiNaC::ex& e);
std::string to_latex(const GiNaC::ex& e);

// e or -e, whichever prints without a leading minus: for the left side of "... = 0" and for the
// factors of a zero set, whose sign is arbitrary (normal(), gcd() and factor() hand them over
// with a sign that depends on GiNaC's operand order).
GiNaC::ex sign_normalized(const GiNaC::ex& e);

// factor(e) with every factor expanded (exponents kept): GiNaC's factor() leaves its factors
// partly nested, in a way that depends on its operand order.
GiNaC::ex factor_expanded(const GiNaC::ex& e);

// Orders expressions by their canonical text (natural order for digit runs). Use it wherever the
// order of a list of expressions is shown or steers later choices; GiNaC's ex_is_less orders by
// address-dependent hashes.
bool canonical_less(const GiNaC::ex& a, const GiNaC::ex& b);
void sort_canonically(std::vector<GiNaC::ex>& expressions);

// a < b comparing runs of digits as numbers: "q2" < "q10", "m1" < "m2" < "mb".
bool natural_less(const std::string& a, const std::string& b);

}  // namespace recoverdyn
