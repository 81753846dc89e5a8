// Rendering an AnalysisReport: text (a short table, then details), Markdown with LaTeX formulas
// (GiNaC's LaTeX printer), and JSON with a stable schema.
//
// JSON schema "recoverdyn.analyze/1" (keys are stable; new keys may be added):
// {
//   "schema": "recoverdyn.analyze/1",
//   "robot": str, "base_mode": "fixed" | "floating" | "free-floating", "geometry": "planar" | "spatial",
//   "coordinates": [str], "actuated": [bool],
//   "parameters": {symbol: exact value str},          // the values verdicts are decided at
//   "ignorable_coordinates": [str],                   // dH/dq = 0 identically at the values
//   "ignorability_survey": [{"coordinate", "ignorable": bool, "method"}],
//   "notes": [str],
//   "branches": [{"name", "root_link", "coordinates": [str]}],   // trees: one per base child
//   "coordinate_branches": [str | null],              // per coordinate (null: base coordinate)
//   "branch_notes": [str],                            // decoupled (fixed base) or coupled through the base
//   "failures": [{
//     "failed": [str], "working": [str], "passive": [str],
//     "coupled_with": [str],                          // working j with h_ij not identically 0
//     "coupling": [{"failed", "working", "coupled": bool, "branch", "method", "h": str,
//                   "vanishes": {"kind": "never"|"everywhere"|"angles"|"equation"|"not_computed",
//                                "coordinate", "angles_deg": [num], "exact": str, "symbolic": str,
//                                "equation": str},
//                   "breaking_symbols": [{"symbol", "h"}],      // only when not coupled
//                   "decoupling_conditions": [str]}],           // only when not coupled
//     "coupling_vanishes": [str],                     // one line per coupled working joint
//     "output_controllability": {"rank": int, "full_rank": int, "matrix", "method",
//                                "drops_where": [str]},
//     "ignorable": bool,
//     "ignorability_method": str,
//     "ignorability_conditions": [str],               // solved design conditions ("l2 = 0")
//     "ignorability_solutions": [{"failed", "condition", "readings": [str], "degenerate": bool}],
//     "ignorability_conditions_status": str,          // e.g. "not computed: expression too large"
//     "verdict": "recoverable_stable" | "recoverable_drift" | "not_recoverable",
//     "verdict_reason": str,
//     "method": {"coupling": str, "ignorability": str},   // "canonical form" or
//                                                         // "exact torus evaluation, k points"
//     "equations": [str],                             // paper 1 equation numbers
//     "sacrifice": str | null, "sacrifice_reason": str,
//     "sacrifice_ranking": [{"joints": [str], "sampled_min_abs": num, "sampled_mean_abs": num,
//                            "branches": [str]}],
//     "cross_branch": [{"failed", "branch", "coupled_with": [str], "not_coupled": [str],
//                       "vanishing_conditions": [str], "vanishing_status", "vanishing_method",
//                       "vanishing_per_symbol": {symbol: str}}],   // one symbol free: "never" or values
//     "notes": [str]
//   }],
//   "seconds": num
// }
#pragma once

#include "generator/analysis/failure_analysis.hpp"

#include <string>

namespace recoverdyn::analysis {

std::string render_text(const AnalysisReport& report);
std::string render_markdown(const AnalysisReport& report);
std::string render_json(const AnalysisReport& report);

}  // namespace recoverdyn::analysis
