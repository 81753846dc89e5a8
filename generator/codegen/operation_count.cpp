#include "generator/codegen/operation_count.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

std::string OperationCount::to_string() const {
  return fmt::format("{} mul, {} add, {} div, {} calls", multiplications, additions, divisions, function_calls);
}

}  // namespace recoverdyn::codegen
