// Design conditions: for which values of the declared design symbols does an expression vanish
// identically in the configuration (paper 1 Sec. III: "the invariance of the inertia matrix can
// be obtained by design", e.g. l2 = 0 for Fig. 3)? The canonical numerator is a polynomial in
// the coordinate variables (c_j, s_j with s_j of degree <= 1, prismatic q_j) whose monomials are
// linearly independent functions on the torus, so the expression vanishes identically exactly
// when every coefficient - a polynomial in the design symbols - vanishes. That polynomial system
// is solved by factoring (GiNaC factor()) and branching over the irreducible factors, solving a
// factor that is linear in a symbol for that symbol and substituting.
#pragma once

#include "generator/analysis/parameter_roles.hpp"
#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace recoverdyn::analysis {

// Coefficients (polynomials in the design symbols) of the monomials in the coordinate variables
// of a reduced polynomial (TrigCanonicalizer::canonical_numerator).
std::vector<GiNaC::ex> coordinate_coefficients(const GiNaC::ex& reduced_polynomial,
                                               const std::vector<Coordinate>& coordinates);

struct ParameterSolution {
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> assignments;  // symbol = value
  std::vector<GiNaC::ex> unsolved;      // remaining conditions p = 0 that were not solved
  std::vector<std::string> readings;    // physical reading of each assignment, where recognisable
  bool degenerate = false;              // needs a vanishing (or negative) mass or inertia
  std::string text() const;             // "l2 = 0"
  std::string latex() const;
};

struct ParameterConditions {
  enum class Status { solved, holds_always, no_solution, not_computed, no_symbols };
  Status status = Status::not_computed;
  std::string status_text;  // e.g. "not computed: expression too large"
  std::vector<ParameterSolution> solutions;
};

// Solves {p = 0 for p in polynomials} over `symbols` (the declared design symbols). A solution
// that makes one of `denominators` (reduced polynomials in the coordinates) vanish identically
// is dropped: there the expression whose numerator gave the system is not defined.
ParameterConditions solve_polynomial_system(const std::vector<GiNaC::ex>& polynomials,
                                            const std::vector<GiNaC::symbol>& symbols,
                                            const RobotDescription& robot,
                                            const std::vector<GiNaC::ex>& denominators = {},
                                            const std::vector<Coordinate>& coordinates = {});

// The branch search is exponential in the number of symbols; above this many design symbols the
// conditions are reported as not computed (the verdicts are unaffected).
constexpr std::size_t kMaxConditionSymbols = 14;

// A ParameterConditions with the given non-computed status.
ParameterConditions conditions_not_computed(ParameterConditions::Status status, std::string why);

}  // namespace recoverdyn::analysis
