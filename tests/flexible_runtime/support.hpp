// Shared helpers of the flexible-joint runtime tests: robot / scenario paths and the plant
// (generated kernels when they carry the flexible-joint fields, else the symbolic table).
#pragma once

#include "runtime/scenario/scenario.hpp"
#include "generated/registry.hpp"
#include "tests/flexible_runtime/symbolic_kernels.hpp"

#include <string>

namespace recoverdyn::testing {

inline std::string source_path(const std::string& relative) { return std::string(RECOVERDYN_SOURCE_DIR) + "/" + relative; }

// The generated table when it is linked and has the motor kernels; the symbolic one otherwise.
inline const runtime::KernelTable& flexible_plant(const std::string& robot_name, int slot = 0) {
  const runtime::KernelTable* generated = recoverdyn::generated::builtin_registry().find(robot_name);
  if (generated && generated->motor_count > 0 && generated->spring_force &&
      (generated->base != runtime::BaseKind::free_floating || generated->base_velocity))
    return *generated;
  return symbolic_kernel_table(source_path("robots/" + robot_name + ".yaml"), slot);
}

inline runtime::Scenario load_flexible_scenario(const std::string& name) {
  return runtime::load_scenario(source_path("robots/scenarios/" + name + ".yaml"), [](const std::string& robot) {
    return &flexible_plant(robot, robot == "np2015_flexible_planar_rw" ? 1 : 0);
  });
}

}  // namespace recoverdyn::testing
