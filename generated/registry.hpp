// The robots committed in generated/ (their kernel tables), for the top layer to hand to the
// runtime: the CLI and the tests pass builtin_registry() (or a lookup into it) to the scenario
// reader; the runtime itself never includes this file. Defined in generated/registry.cpp,
// which `recoverdyn generate --registry` emits.
#pragma once

#include "runtime/model/kernel_registry.hpp"
#include "runtime/model/kernel_table.hpp"

#include <vector>

namespace recoverdyn::generated {

// Every committed robot, sorted by name.
const std::vector<const runtime::KernelTable*>& builtin_robots();
// The same robots as a registry.
const runtime::KernelRegistry& builtin_registry();

}  // namespace recoverdyn::generated
