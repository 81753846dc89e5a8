// Structure of flexible-joint space manipulators (paper 2, sections 2.5 and 4): the link-motor
// coupling block H_q,theta_m of the inertia matrix, its (strict) upper triangularity (31a, 31b),
// the decoupling matrix A(q) = -S^-1 H_q,theta_m H_theta_m,theta_m^-1 (44a, 44c) and the
// configurations where det A = 0, where the static feedback linearization (45) fails (47).
#pragma once

#include "generator/dynamics/symbolic_dynamics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

struct FlexibleStructure {
  GiNaC::matrix link_block;          // H_qq (N x N)
  GiNaC::matrix coupling_block;      // H_q,theta_m (N x N)
  GiNaC::matrix motor_block;         // H_theta_m,theta_m (N x N)
  bool coupling_strictly_upper_triangular = false;  // exact verdict (31a holds)
  std::string triangularity_method;
};

struct DecouplingAnalysis {
  FlexibleStructure structure;
  GiNaC::ex determinant;        // det A(q), exact (canonical form where it stays small)
  std::string determinant_method;
  // Factors of det A's numerator that depend on the configuration: det A = 0 on their zero sets.
  std::vector<GiNaC::ex> singular_factors;
  std::string singular_set;     // "a20*cos(q1+q2)+a21*cos(q2)+a22 = 0" style text
  // Planar two-link free-floating systems: 0D2* = a20 cos(q1+q2) + a21 cos q2 + a22 (eq. 47).
  std::optional<GiNaC::ex> a20, a21, a22;  // exact, with the design symbols
  std::optional<double> a20_value, a21_value, a22_value;
  std::optional<GiNaC::ex> d2_star;        // 0D2* itself (angular-momentum coefficient of q2_dot)
};

// Requires flexible joints (motors on every joint).
FlexibleStructure flexible_structure(const SymbolicDynamics& dynamics);
DecouplingAnalysis analyze_decoupling(const SymbolicDynamics& dynamics);

}  // namespace recoverdyn
