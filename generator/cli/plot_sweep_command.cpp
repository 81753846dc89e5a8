// recoverdyn plot-sweep OUT/ (placeholder until the figures land).
#include "generator/cli/sweep_command.hpp"

namespace recoverdyn::cli {

void register_plot_sweep(CLI::App&, CommandRunner&) {}

}  // namespace recoverdyn::cli
