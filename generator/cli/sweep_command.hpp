// `recoverdyn sweep SPEC.yaml -o OUT/` (docs/sweep_format.md) and `recoverdyn plot-sweep OUT/`.
#pragma once

#include "generator/cli/cli_common.hpp"

namespace recoverdyn::cli {

void register_sweep(CLI::App& app, CommandRunner& run);
void register_plot_sweep(CLI::App& app, CommandRunner& run);

}  // namespace recoverdyn::cli
