// Shared plumbing of the recoverdyn subcommands: loading a robot with --set overrides,
// reading value lists and writing output files atomically (expressions are printed by
// generator/symbolic/expression_printer.hpp).
#pragma once

#include "generator/description/robot_description.hpp"
#include "support/input_error.hpp"

#include <CLI/CLI.hpp>
#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace recoverdyn::cli {

// A user-input error found by the CLI itself (an option's value, a file it cannot write):
// printed as "recoverdyn: <what>", exit status 2 like every InputError.
struct UsageError : InputError {
  using InputError::InputError;
};

// --set name=value[,name=value...] (values exact, as in descriptions).
std::map<std::string, GiNaC::ex> parse_overrides(const std::vector<std::string>& items);
// Applies overrides to the description's defaults (unknown names are an error).
void apply_overrides(RobotDescription& robot, const std::map<std::string, GiNaC::ex>& overrides);
// "0.1,-0.2,3" -> doubles; every value finite.
std::vector<double> parse_value_list(const std::string& text, const std::string& option);

// Writes `content` to `path` through a temporary file and rename(): never a half-written file.
void write_file_atomically(const std::string& path, const std::string& content);
// Several files (path, content) as one unit: all are written to temporaries first and renamed
// into place only when every one is complete, so an error or an interrupt leaves the previous
// files untouched (a generated robot's four files never mix two generations).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

using CommandRunner = std::function<int()>;
void register_derive(CLI::App& app, CommandRunner& run);
void register_evaluate(CLI::App& app, CommandRunner& run);
void register_simulate(CLI::App& app, CommandRunner& run);
void register_plot(CLI::App& app, CommandRunner& run);
void register_analyze(CLI::App& app, CommandRunner& run);
void register_generate(CLI::App& app, CommandRunner& run);
void register_tune(CLI::App& app, CommandRunner& run);
void register_import(CLI::App& app, CommandRunner& run);
void register_export(CLI::App& app, CommandRunner& run);
// `compile` and `cache` (generator/cli/compile_command.cpp).
void register_compile(CLI::App& app, CommandRunner& run);

}  // namespace recoverdyn::cli
