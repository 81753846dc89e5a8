// Output controllability of the linearised failed system (paper 1 eqs. 2-6). With the failed
// (and any unactuated) coordinates Z torque-free and W the working ones, the linearisation
// H(q_des) dqdd = [0 | 1_W] u has controllability matrix F (eq. 4); with the failed coordinates F
// as output, F_F = [[0, G], [G, 0]] where G = (H^-1)_{F,W} (eq. 6 for k = 1, its generalisation
// for k > 1), so rank F_F = 2 rank G and the failed coordinates are output controllable where
// rank G = k. When Z = F, G = -S^-1 H_FW H_WW^-1 (S the Schur complement of H_WW, H positive
// definite), so rank G = rank H_FW: it drops exactly where the coupling block H_FW loses rank
// (k = 1: where every h_ij, j working, vanishes - paper 1 eq. 7).
#pragma once

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/coupling.hpp"
#include "generator/analysis/exact_zero.hpp"

#include <string>
#include <vector>

namespace recoverdyn::analysis {

struct OutputControllability {
  int failed_count = 0;
  int rank_generic = 0;  // generic rank of F_F (<= 2k)
  int rank_full = 0;     // 2k
  std::string matrix;    // which matrix G was ranked
  std::string method;
  bool drops_somewhere = false;
  std::vector<std::string> drops_where;        // conditions (conjunction) where the rank drops
  std::vector<std::string> drops_where_latex;
};

// failed: indices of the failed coordinates; working: actuated, not failed; couplings: the
// CouplingResults of the failed coordinate (k = 1) against every working one.
OutputControllability analyze_output_controllability(const AnalysisModel& model, const ExactZeroTester& tester,
                                                     const std::vector<int>& failed, const std::vector<int>& working,
                                                     const std::vector<int>& passive,
                                                     const std::vector<CouplingResult>& couplings);

}  // namespace recoverdyn::analysis
