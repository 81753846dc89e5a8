// Operation counts of emitted kernels: what the header comment of every kernel and
// `recoverdyn generate --stats` report. Counted on the emitted statements themselves
// (after common-subexpression elimination, constant folding and pow -> multiplications),
// plus the fixed-size numeric blocks (LDL^T, Schur complement) counted by their loop bounds.
#pragma once

#include <string>

namespace recoverdyn::codegen {

struct OperationCount {
  long multiplications = 0;
  long additions = 0;  // additions and subtractions
  long divisions = 0;
  long function_calls = 0;  // std::sin, std::cos, std::sqrt, std::abs

  OperationCount& operator+=(const OperationCount& o) {
    multiplications += o.multiplications;
    additions += o.additions;
    divisions += o.divisions;
    function_calls += o.function_calls;
    return *this;
  }
  friend OperationCount operator+(OperationCount a, const OperationCount& b) { return a += b; }
  long total() const { return multiplications + additions + divisions + function_calls; }
  // "123 mul, 45 add, 0 div, 4 calls"
  std::string to_string() const;
};

}  // namespace recoverdyn::codegen
