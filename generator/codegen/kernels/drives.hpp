// Khalil's inverse dynamics with the drive and load data of a description (SYMORO's parameter
// set), for descriptions that carry such data; see drives.cpp.
#pragma once

#include "generator/codegen/kernels/kernel_context.hpp"

namespace recoverdyn::codegen {

// inverse_dynamics_with_drives, when some link has rotor inertia, friction or an external wrench.
void drive_inverse_dynamics(KernelContext& c, const std::vector<GiNaC::ex>& base_acceleration,
                            const std::vector<ProgramInput>& accelerations, const std::vector<GiNaC::ex>& qdd);

}  // namespace recoverdyn::codegen
