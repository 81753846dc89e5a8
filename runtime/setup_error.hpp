// A simulation the runtime cannot run as asked: a robot and a controller, reference or base it
// does not support together (a spatial floating base, a Cartesian circle for a one-link arm).
// A user-input error (support/input_error.hpp: exit status 2 in the CLI), without a file
// position: the scenario reader reports what it can check at its line (ScenarioError) first.
// Sizes and indices that do not match the robot are the caller's bug (std::invalid_argument).
#pragma once

#include "support/input_error.hpp"

namespace recoverdyn::runtime {

class SetupError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace recoverdyn::runtime
