// Deciding exactly whether an expression in the coordinates vanishes identically on the torus.
// Small expressions: the canonical form (TrigCanonicalizer, reduction modulo s^2 + c^2 - 1) -
// its numerator is zero exactly when the expression is. Expressions too large to canonicalise
// (spatial free-floating models): exact rational evaluation at random torus points
// (modular_torus_test, or torus_identity_test). One nonzero value certifies "not identically zero"; k zero values
// leave a Schwartz-Zippel error bound. Never floating point.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::analysis {

// Canonical forms of rational functions (normal(): multivariate GCDs) are affordable through
// fewer angles than those of polynomials (reduction only): through at most this many. Measured on
// the free-floating planar chains (bench/README.md): 3 angles take a fraction of a second, 4
// angles seconds per entry and tens of seconds for the design conditions.
constexpr int kMaxAnglesRational = 3;

struct ZeroDecision {
  bool identically_zero = false;
  std::string method;                  // "canonical form" or "exact torus evaluation, k points"
  std::optional<GiNaC::ex> numerator;  // canonical numerator (canonical form only)
  std::optional<GiNaC::ex> canonical;  // canonical rational form (canonical form only)
  std::vector<bool> nonzero;           // decide_all: per expression, certified nonzero
};

// What the canonical form's cost depends on, read from one straight-line program of e.
struct ExpressionFacts {
  std::size_t nodes = 0;  // operations (shared DAG nodes)
  int angles = 0;         // trigonometric coordinates e runs through
  bool rational = false;  // a division: canonicalising needs GCDs
};
ExpressionFacts expression_facts(const GiNaC::ex& e, const std::vector<Coordinate>& coordinates,
                                 const std::vector<GiNaC::symbol>& parameters);

class ExactZeroTester {
 public:
  // max_nodes: the largest expression (shared DAG nodes) that is canonicalised.
  ExactZeroTester(std::vector<Coordinate> coordinates, std::vector<GiNaC::symbol> parameters,
                  std::size_t max_nodes = 1500, int torus_points = 8);
  ZeroDecision decide(const GiNaC::ex& e) const;
  // Whether every one of `expressions` vanishes identically (one shared tape for the torus test).
  // Only a yes/no per expression is asked here, so the canonical form is used only where it is
  // cheap: small polynomials. A rational function (the free-floating H* of paper 1 eq. A4, whose
  // entries share the denominator of the spacecraft's eliminated block) needs polynomial GCDs to
  // canonicalise, which grow far faster than evaluation on the torus (linear in the DAG size).
  ZeroDecision decide_all(const std::vector<GiNaC::ex>& expressions) const;
  bool small_enough(const GiNaC::ex& e) const;
  std::size_t nodes(const std::vector<GiNaC::ex>& expressions) const;
  bool divides(const std::vector<GiNaC::ex>& expressions) const;  // a negative power on their tape
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  const std::vector<GiNaC::symbol>& parameters() const { return parameters_; }
  std::size_t max_nodes() const { return max_nodes_; }
  int torus_points() const { return torus_points_; }

 private:
  std::vector<Coordinate> coordinates_;
  std::vector<GiNaC::symbol> parameters_;
  std::size_t max_nodes_;
  int torus_points_;
  int max_angles_ = 4;
};

}  // namespace recoverdyn::analysis
