// Exact verdicts over a sweep's design parameters, without re-running the analysis per case.
// For each failure set the conditions `analyze` rests on are derived once with every design
// symbol kept (paper 1 Secs. II-III): the coefficients - polynomials in the design symbols - of
// the monomials in the coordinates of
//   the coupling h_ij (k = 1) or the k x k minors of H_FW (k = 2): the failure is output
//     controllable (eqs. 6-7) exactly when one coefficient is nonzero at the case's values;
//   dH/dq_i for each failed i: q_i is ignorable (eqs. 14-16) exactly when all vanish.
// Each case substitutes its exact rational values (parameter_conditions.hpp: the monomials are
// independent on the torus, so a polynomial vanishes identically exactly when its coefficients
// do). GiNaC is not thread-safe: every call holds one lock, and results are cached per
// (failure set, parameter values), so a grid over few designs costs one evaluation per design.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace recoverdyn::cli {

class ExactVerdicts {
 public:
  // robot_file: the YAML description; fixed: exact texts of design parameters that no case
  // varies (the template's parameters:), over the description's defaults.
  ExactVerdicts(std::string robot_file, std::map<std::string, std::string> fixed);
  ~ExactVerdicts();

  // recoverable_stable | recoverable_drift | not_recoverable, or not_computed (a URDF, a
  // failure with unactuated coordinates or more than two failed joints, entries too large for
  // the symbolic canonical form) - the reason is kept for the summary.
  std::string verdict(const std::vector<std::string>& failed, const std::vector<std::pair<std::string, std::string>>& values);
  std::string not_computed_reason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::mutex mutex_;
};

}  // namespace recoverdyn::cli
