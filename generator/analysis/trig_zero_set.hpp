// Where does an expression of the configuration vanish? From its canonical numerator (reduced
// modulo s^2 + c^2 - 1, so s_j has degree <= 1): a nonzero constant never vanishes; a condition
// on one angle  a cos q + b sin q + d = 0  (a, b, d exact numbers) is solved in closed form,
// R cos(q - phi) = -d with R = sqrt(a^2 + b^2), phi = atan2(b, a), giving 0, 1 or 2 angles;
// a polynomial in cos q alone (degree <= 2) is solved for cos q; anything else is printed as an
// equation. Paper 1 Fig. 2: h12 = 0 at cos q2 = -(I2 + m2 l2^2)/(m2 l2 (l1 + r1)), two angles.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::analysis {

struct ZeroSet {
  enum class Kind { never, everywhere, angles, equation, not_computed };
  Kind kind = Kind::not_computed;
  std::string coordinate;            // Kind::angles: the one angle the condition is on
  std::vector<double> angles_deg;    // in (-180, 180]
  std::string exact_form;            // e.g. "cos(q2) = -2/3"
  std::string exact_form_latex;
  std::string symbolic_form;         // with the design symbols kept, when the condition solves
  std::string symbolic_form_latex;   //   the same way (e.g. "cos(q2) = -(I2+m2*l2^2)/(...)")
  std::string equation;              // Kind::equation: "<expr> = 0" (cos/sin form)
  std::string equation_latex;
  std::string summary() const;       // one line for the text report
};

// numerator: canonical numerator at the parameter values (no design symbols);
// symbolic_numerator: the same with the design symbols kept (optional).
ZeroSet zero_set_of(const GiNaC::ex& numerator, const std::optional<GiNaC::ex>& symbolic_numerator,
                    const std::vector<Coordinate>& coordinates);

std::string format_degrees(double degrees);

}  // namespace recoverdyn::analysis
