// Layer-check fixture: the runtime builds without GiNaC, so it may not include the generator,
// nor test code.
#pragma once
#include "runtime/model/kernel_table.hpp"
#include "generator/symbolic/rotation.hpp"
#include "tests/runtime/hand_kernels.hpp"
