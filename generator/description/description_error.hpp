// Errors in a robot description (YAML, URDF, overlay): "file:line: field: reason". A user-input
// error (support/input_error.hpp): the CLI prints it and exits with status 2.
#pragma once

#include "support/input_error.hpp"

namespace recoverdyn {

class DescriptionError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace recoverdyn
