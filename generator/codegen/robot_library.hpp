// `recoverdyn generate`: the files of one robot's generated library,
//   NAME.hpp               documented API (namespace recoverdyn::generated::NAME), standard
//                          library only, with std::array overloads
//   NAME.cpp               the kernels
//   NAME_eigen.hpp         optional Eigen::Matrix overloads (include after Eigen)
//   NAME_kernel_table.cpp  the runtime's KernelTable for this robot (kernel_table_emitter.hpp)
// Deterministic: the same description and generator give byte-identical files.
#pragma once

#include "generator/codegen/kernel_builders.hpp"
#include "generator/description/robot_description.hpp"

#include <string>
#include <vector>

namespace recoverdyn::codegen {

struct GeneratedFile {
  std::string name;  // file name inside the output directory
  std::string content;
};

struct KernelStatistics {
  std::string name;
  OperationCount count;
};

struct GeneratedLibrary {
  std::string robot;  // namespace name
  std::vector<GeneratedFile> files;
  std::vector<KernelStatistics> kernels;  // public kernels in header order
  std::size_t failure_pairs = 0;
  // Wall seconds of generate_robot_library: the symbolic model and the kernels' recursions
  // (derive), the programs' construction (CSE, see ProgramTiming) and the text of the files
  // (emission).
  struct Timing {
    double derive = 0, cse = 0, emission = 0;
  } timing;
};

// `source_label`: how the header names the description (e.g. "robots/x.yaml"); keep it free of
// machine-specific paths so that output does not depend on where the generator runs.
GeneratedLibrary generate_robot_library(const RobotDescription& robot, const std::string& source_label,
                                        const GenerateOptions& options = {});

// generated/registry.cpp: recoverdyn::generated::builtin_robots() (generated/registry.hpp) over
// the given robots (sorted by name, duplicates removed).
std::string registry_source(std::vector<std::string> robot_names);

}  // namespace recoverdyn::codegen
