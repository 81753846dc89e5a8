// A request the analysis cannot answer for this robot: a failure set that makes no sense (an
// unknown name, a base coordinate of a fixed or free-floating base, a coordinate named twice) or
// a tuning request that cannot be met. A user-input error: exit status 2 in the CLI.
#pragma once

#include "support/input_error.hpp"

namespace recoverdyn::analysis {

struct AnalysisInputError : InputError {
  using InputError::InputError;
};

// A request too large to answer in reasonable time (what was asked, the size reached, the option
// that would let it run anyway): also the user's to decide, exit status 2.
struct AnalysisSizeError : AnalysisInputError {
  using AnalysisInputError::AnalysisInputError;
};

}  // namespace recoverdyn::analysis
