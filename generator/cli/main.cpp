// recoverdyn: symbolic dynamics, exact failure-recoverability analysis and code generation
// for space manipulators. Each subcommand lives in its own *_command.cpp.
#include "generator/cli/cli_common.hpp"
#include "generator/cli/linearize_command.hpp"
#include "generator/cli/sweep_command.hpp"
#include "support/input_error.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace recoverdyn;
  CLI::App app{"recoverdyn - failure-recovery dynamics for space manipulators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "recoverdyn 0.1.0");
  cli::CommandRunner run;
  cli::register_derive(app, run);
  cli::register_evaluate(app, run);
  cli::register_simulate(app, run);
  cli::register_plot(app, run);
  cli::register_analyze(app, run);
  cli::register_generate(app, run);
  cli::register_tune(app, run);
  cli::register_import(app, run);
  cli::register_export(app, run);
  cli::register_compile(app, run);
  cli::register_linearize(app, run);
  cli::register_sweep(app, run);
  cli::register_plot_sweep(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // The exit status follows the error's type: any InputError (a description, a scenario, an
  // option, an analysis request: the user's to fix) is 2, anything else is a bug, 1.
  try {
    return run ? run() : 0;
  } catch (const InputError& e) {
    std::cerr << "recoverdyn: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "recoverdyn: internal error: " << e.what() << "\n";
    return 1;
  }
}
