// The runtime headers a generated <robot>_kernel_table.cpp includes (the KernelTable and its
// catalogue), as text embedded at configure time (cmake/EmbedFiles.cmake), so that a robot
// compiled at run time builds against exactly the table layout of this recoverdyn.
#pragma once

#include <vector>

namespace recoverdyn::compile {

struct EmbeddedFile {
  const char* path;  // relative to the project root, e.g. "runtime/model/kernel_table.hpp"
  const char* text;
};

const std::vector<EmbeddedFile>& embedded_runtime_headers();

}  // namespace recoverdyn::compile
