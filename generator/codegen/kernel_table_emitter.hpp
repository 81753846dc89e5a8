// <robot>_kernel_table.cpp: the adapter from one robot's generated kernels to the runtime's
// KernelTable, printed from the catalogue rows (runtime/model/kernel_catalogue.def): one
// wrapper per table kernel the robot has, taking the design parameters as `const double* p`
// and building the generated Parameters from them, plus the parameters' names and defaults
// and the failure-recovery kernels of every coupled pair.
#pragma once

#include "generator/codegen/catalogue.hpp"
#include "generator/description/robot_description.hpp"

#include <string>

namespace recoverdyn::codegen {

// The dimensions of `robot`'s catalogue arguments (its kernels as built).
RobotSizes robot_sizes(const RobotDescription& robot, const RobotKernels& kernels, int dof, int link_count);

std::string kernel_table_source(const RobotDescription& robot, const RobotKernels& kernels, const std::string& ns,
                                const std::string& label);

}  // namespace recoverdyn::codegen
