// Branches of a kinematic tree in the failure analysis. A branch is the subtree of one child of
// the base (Featherstone's lambda(i) = -1): the links below it and their joints. Paper 1's
// eqs. (2)-(16) are stated for any H(q), so a failed joint may be driven through a joint of
// another branch wherever h_ij is not identically zero between them.
//
// Fixed base: no body is moved by joints of two branches, and H = sum_k J_k^T M_k J_k with
// body k's Jacobian zero in the columns of joints that do not move it, so h_ij = 0 identically
// across branches - a structural fact that the exact zero test of every such h_ij confirms.
// Floating and free-floating bases: the base's elimination (paper 1 eqs. A2-A4) adds
// -H_q0 H_00^-1 H_0q to the (structurally block-diagonal) joint block, so the branches couple
// through the spacecraft's reaction; the coupling vanishes in the limit of an immovable base
// (H_00^-1 -> 0). Which finite design values (base mass and inertia, mounting distances) make it
// vanish is solved exactly: h_ij must vanish at every configuration, so it must at K exact
// rational torus points, where each h_ij is a rational function of the design symbols alone; the
// polynomial system of those numerators is solved (parameter_conditions.hpp), and each solution
// is then checked on h_ij(q) itself by the exact torus test (sufficiency).
#pragma once

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/coupling.hpp"
#include "generator/analysis/exact_zero.hpp"
#include "generator/analysis/parameter_conditions.hpp"

#include <string>
#include <vector>

namespace recoverdyn::analysis {

struct Branch {
  std::string name;              // its leaf's end effector (when one), else its first link
  std::string root_link;         // the base child it descends from
  std::vector<int> coordinates;  // the coordinates of its joints (and their motors)
};

// One failed coordinate against the joints of another branch.
struct CrossBranchCoupling {
  int failed = -1;
  int branch = -1;                 // the other branch (index in BranchStructure::branches)
  std::vector<int> coupled;        // its working coordinates with h_ij not identically 0
  std::vector<int> decoupled;      // ... with h_ij = 0 identically (exact)
  ParameterConditions conditions;  // coupled: design values making every such h_ij vanish
  std::string conditions_method;
  // coupled: each design symbol alone (the others at their values): the values that make every
  // such h_ij vanish identically, or "never" (exact: no common root of the point conditions).
  std::vector<std::pair<std::string, std::string>> per_symbol;
};

struct BranchStructure {
  std::vector<Branch> branches;
  std::vector<int> branch_of;        // per coordinate: its branch, -1 for base coordinates
  bool fixed_base = false;
  std::string statement;             // what the reports say about the branches (empty: one branch)
  std::vector<std::string> notes;

  bool several() const { return branches.size() > 1; }
  std::string branch_name(int coordinate) const;  // "" for base coordinates
};

BranchStructure branch_structure(const AnalysisModel& model);

// The couplings of a failure with every other branch, from the exact couplings already decided
// (one CouplingResult per failed/working pair), with the design conditions on a moving base.
std::vector<CrossBranchCoupling> cross_branch_couplings(const AnalysisModel& model, const ExactZeroTester& tester,
                                                         const BranchStructure& branches, int failed,
                                                         const std::vector<CouplingResult>& couplings);

// Fixed base: confirms the structural decoupling with the exact couplings of every failure
// (every cross-branch h_ij identically 0) and writes the statement. Throws std::logic_error when
// the exact test contradicts the tree structure (a derivation bug, not user input).
void confirm_branch_decoupling(BranchStructure& branches, const std::vector<CrossBranchCoupling>& all);

}  // namespace recoverdyn::analysis
