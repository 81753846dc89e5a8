// A runtime KernelTable evaluated straight from the symbolic model (DynamicsEvaluator and
// ExpressionTapes of the derivation), independent of the code generator: the reference the
// generated flexible-joint kernels are compared with, and a fallback plant for the closed-loop
// tests when generated/ lacks a robot. One robot per process slot (function pointers, no state).
#pragma once

#include "runtime/model/kernel_table.hpp"

#include <string>

namespace recoverdyn::testing {

// slot 0 or 1: two robots can be loaded at once. Returns a table valid for the process lifetime.
const runtime::KernelTable& symbolic_kernel_table(const std::string& robot_file, int slot = 0);

}  // namespace recoverdyn::testing
