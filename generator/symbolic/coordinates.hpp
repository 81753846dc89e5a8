// Generalized coordinates and the symbols that stand for them in expressions. A revolute
// coordinate q_j never appears itself: kinematics are polynomials in c_j = cos q_j and
// s_j = sin q_j, which keeps every expression algebraic and gives an exact canonical form.
#pragma once

#include "generator/symbolic/dag_derivative.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn {

enum class CoordinateKind {
  revolute,      // joint angle: appears through c, s
  prismatic,     // joint displacement: appears as q
  base_linear,   // floating base translation (never appears: T is invariant)
  base_angular,  // floating base rotation; planar theta0 appears through c, s
  motor,         // gear-output angle theta_m of a flexible joint (paper 2): appears as q, in the
                 // elastic potential only (the rotor is axisymmetric)
};

struct Coordinate {
  std::string name;           // q1, theta0, ...
  CoordinateKind kind = CoordinateKind::revolute;
  bool actuated = true;
  bool is_base = false;
  bool quasi = false;         // a quasi-velocity (spatial base twist): no coordinate behind it
  GiNaC::symbol q, qd, c, s;  // q (prismatic/base), its rate, cos and sin (revolute)

  // Does this coordinate appear in expressions through c and s?
  bool trigonometric() const;
};

Coordinate make_coordinate(const std::string& name, CoordinateKind kind, bool is_base, bool actuated);

// d/dq of an expression in which q enters through (c, s) and/or directly (elastic potentials
// contain q itself): d/dq = -s d/dc + c d/ds + d/dq|explicit for a trigonometric coordinate. Reuse one object for many
// expressions that share subexpressions: its memo spans all of them.
class CoordinateDifferentiator {
 public:
  explicit CoordinateDifferentiator(const Coordinate& coordinate);
  GiNaC::ex operator()(const GiNaC::ex& e);

 private:
  Coordinate coordinate_;
  DagDifferentiator by_c_, by_s_, by_q_;
};

GiNaC::ex derivative_along(const GiNaC::ex& e, const Coordinate& coordinate);

}  // namespace recoverdyn
