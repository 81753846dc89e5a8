// Ignorability of a failed coordinate (paper 1 eqs. 14-16): q_i is ignorable when the inertia
// matrix does not depend on it, dH/dq_i = 0 identically. Then eq. 14 is an integral of motion,
// sum_m h_im qd_m = 0 from rest (eq. 15, cf. 21-22), and eq. 16 gives qd_j -> 0: the controller
// of eq. 12 is stable. The verdict is decided at the parameter values; with the design symbols
// kept, every coefficient of the canonical form of every entry of dH/dq_i must vanish, and the
// analysis solves that system for the designs that make q_i ignorable (Fig. 3: l2 = 0).
#pragma once

#include "generator/analysis/analysis_model.hpp"
#include "generator/analysis/exact_zero.hpp"
#include "generator/analysis/parameter_conditions.hpp"

#include <functional>
#include <string>
#include <vector>

namespace recoverdyn::analysis {

struct IgnorabilityResult {
  int coordinate = -1;
  bool applicable = true;   // false for a quasi-velocity (a spatial base rotation)
  bool ignorable = false;
  std::string method;
  std::string note;
  std::vector<std::string> nonzero_entries;  // e.g. "dh_q1q1/dq2", certified nonzero (either method)
  ParameterConditions conditions;            // designs under which it is ignorable
};

// with_conditions: also solve for the design conditions (skipped for the quick survey).
IgnorabilityResult analyze_ignorability(const AnalysisModel& model, const ExactZeroTester& tester, int coordinate,
                                        bool with_conditions);

// The survey: is each coordinate ignorable at all (only a yes/no each)? A small polynomial H
// (fixed bases) is decided per coordinate as above, by canonical forms; a rational H (the
// free-floating H*, the system-CM rebased floating base) or a large one by one modular pass that
// carries the derivatives along every coordinate (modular_derivatives.hpp): no derivative
// expression is built and nothing is canonicalised. `progress` (may be empty) hears each step.
std::vector<IgnorabilityResult> survey_ignorability(const AnalysisModel& model, const ExactZeroTester& tester,
                                                    const std::function<void(const std::string&)>& progress);

// The designs under which the coordinate is ignorable (needs the canonical symbolic H).
ParameterConditions ignorability_conditions(const AnalysisModel& model, int coordinate);

}  // namespace recoverdyn::analysis
