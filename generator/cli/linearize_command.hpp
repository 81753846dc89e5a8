// `recoverdyn linearize` (generator/cli/linearize_command.cpp).
#pragma once

#include "generator/cli/cli_common.hpp"

namespace recoverdyn::cli {
void register_linearize(CLI::App& app, CommandRunner& run);
}  // namespace recoverdyn::cli
