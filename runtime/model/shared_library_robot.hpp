// Robots compiled at run time (generator/compile/robot_cache.hpp): a shared library holding one
// generated robot and the entry point
//   extern "C" const recoverdyn::runtime::KernelTable* recoverdyn_kernel_table();
// The runtime is handed its table like a built-in robot's.
#pragma once

#include "runtime/model/kernel_table.hpp"

#include <stdexcept>
#include <string>

namespace recoverdyn::runtime {

class RobotLibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads (once per path; the library then stays loaded for the life of the process) and returns
// its table. Throws RobotLibraryError naming the file and dlerror() when it cannot.
const KernelTable& load_robot_library(const std::string& path);

}  // namespace recoverdyn::runtime
