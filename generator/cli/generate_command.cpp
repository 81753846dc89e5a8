// recoverdyn generate ROBOT.yaml -o DIR [--stats] [--christoffel auto|always|never] [--set ...]
//   [--kernels all|dynamics] [--derivatives auto|always|never] [--max-joints N] [--timing]:
// a small C++ library for one robot (see generator/codegen/robot_library.hpp). --kernels dynamics
// emits mass_matrix and bias only (H and C qd, derived by the recursions from the kinematic
// model); --timing prints the seconds of reading, derivation, CSE and emission (files written
// included) to stderr, measured inside the process (no start-up, no re-execution).
// recoverdyn generate --registry generated/registry.cpp generated/*/ : the runtime's list of
// every generated robot (one directory per robot, named after it).
#include "generator/cli/cli_common.hpp"
#include "generator/codegen/robot_library.hpp"
#include "generator/description/description_reader.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

namespace recoverdyn::cli {

namespace {

struct GenerateCommandOptions {
  std::vector<std::string> inputs;
  std::string output_directory;
  std::string registry;
  std::string christoffel = "auto";
  std::string derivatives = "auto";
  std::string kernels = "all";
  int max_joints = 100;
  bool timing = false;
  std::string label;
  std::vector<std::string> set;
  bool stats = false;
};

// The description as the generated files name it, independent of the working directory (so
// `generate` gives the same bytes wherever it runs): relative to the project that holds it - the
// nearest enclosing directory with a `.git` entry (checkout, worktree or submodule), else the
// outermost enclosing directory with a CMakeLists.txt (a source tree without git) - and the file
// name alone when neither encloses it. The committed generated/ headers thus say
// `robots/ur5.yaml`; --label overrides.
std::string description_label(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path absolute = fs::absolute(path).lexically_normal();
  std::error_code ignored;
  auto relative_to = [&](const fs::path& root) { return absolute.lexically_relative(root).generic_string(); };
  for (fs::path dir = absolute.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / ".git", ignored)) return relative_to(dir);
    if (dir == dir.root_path()) break;
  }
  fs::path cmake_top;
  for (fs::path dir = absolute.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / "CMakeLists.txt", ignored)) cmake_top = dir;
    if (dir == dir.root_path()) break;
  }
  if (!cmake_top.empty()) return relative_to(cmake_top);
  return absolute.filename().generic_string();
}

int run_registry(const GenerateCommandOptions& o) {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const auto& dir : o.inputs) {
    fs::path p = fs::path(dir);
    if (p.filename().empty()) p = p.parent_path();  // "generated/x/"
    std::string name = p.filename().string();
    if (!fs::exists(p / (name + "_kernel_table.cpp")))
      throw UsageError(fmt::format("{}: not a generated robot directory (no {}_kernel_table.cpp)", dir, name));
    names.push_back(name);
  }
  write_file_atomically(o.registry, codegen::registry_source(names));
  std::cout << fmt::format("wrote {} ({} robots)\n", o.registry, names.size());
  return 0;
}

// The size guard. The full library's cost grows about as n^3.7 in the joints (measured on
// planar chains: 30 joints 3.8 s and 120 MB, 60 joints 51 s and 0.96 GB), so a few hundred joints
// would run for hours and exhaust memory; --kernels dynamics (H and C qd by the recursions) stays
// near O(n^2) (200 joints: 9 s, 0.35 GB). A request over the limit says so before any work.
void check_size(const RobotDescription& robot, const codegen::GenerateOptions& options,
                const GenerateCommandOptions& o) {
  const int joints = static_cast<int>(robot.joint_count());
  if (o.max_joints < 0) throw UsageError("--max-joints: expected a count >= 0 (0: no limit)");
  if (o.max_joints == 0 || joints <= o.max_joints || options.kernels == codegen::GenerateOptions::Kernels::dynamics)
    return;
  throw UsageError(fmt::format(
      "generate: {}: the full kernel library of {} joints is over the size guard --max-joints {} "
      "(its derivation grows about as n^3.7: 60 joints take ~50 s and ~1 GB, so {} joints would take "
      "~{:.0f} min and ~{:.0f} GB); use --kernels dynamics (H and C qd by the recursions, O(n^2)), or "
      "--max-joints 0 to generate anyway",
      o.inputs[0], joints, o.max_joints, joints, 50.0 / 60.0 * std::pow(joints / 60.0, 3.7),
      std::pow(joints / 60.0, 3.7)));
}

int run_generate(const GenerateCommandOptions& o) {
  if (!o.registry.empty()) return run_registry(o);
  if (o.inputs.size() != 1) throw UsageError("generate: expected exactly one robot description");
  if (o.output_directory.empty()) throw UsageError("generate: -o DIR is required");
  codegen::GenerateOptions options;
  if (o.christoffel == "always")
    options.christoffel = codegen::GenerateOptions::Christoffel::always;
  else if (o.christoffel == "never")
    options.christoffel = codegen::GenerateOptions::Christoffel::never;
  else if (o.christoffel != "auto")
    throw UsageError("--christoffel: expected auto, always or never");

  if (o.derivatives == "always")
    options.derivatives = codegen::GenerateOptions::Derivatives::always;
  else if (o.derivatives == "never")
    options.derivatives = codegen::GenerateOptions::Derivatives::never;
  else if (o.derivatives != "auto")
    throw UsageError("--derivatives: expected auto, always or never");

  if (o.kernels == "dynamics")
    options.kernels = codegen::GenerateOptions::Kernels::dynamics;
  else if (o.kernels != "all")
    throw UsageError("--kernels: expected all or dynamics");

  auto start = std::chrono::steady_clock::now();
  RobotDescription robot = read_robot_description(o.inputs[0]);
  apply_overrides(robot, parse_overrides(o.set));
  if (options.kernels == codegen::GenerateOptions::Kernels::dynamics && !codegen::dynamics_only_applies(robot))
    throw UsageError(fmt::format("--kernels dynamics: {} is not a rigid chain on a fixed or free-floating base",
                                 o.inputs[0]));
  check_size(robot, options, o);
  auto read = std::chrono::steady_clock::now();
  std::string label = o.label.empty() ? description_label(o.inputs[0]) : o.label;
  codegen::GeneratedLibrary lib = codegen::generate_robot_library(robot, label, options);
  auto generated = std::chrono::steady_clock::now();
  std::filesystem::create_directories(o.output_directory);
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const auto& file : lib.files)
    outputs.emplace_back((std::filesystem::path(o.output_directory) / file.name).string(), file.content);
  write_files_atomically(outputs);
  auto end = std::chrono::steady_clock::now();
  auto between = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  double seconds = between(start, end);
  if (o.timing)
    std::cerr << fmt::format("timing: read {:.4f} s, derive {:.4f} s, cse {:.4f} s, emission {:.4f} s, total {:.4f} s\n",
                             between(start, read), lib.timing.derive, lib.timing.cse,
                             lib.timing.emission + between(generated, end), seconds);
  if (o.stats) {
    std::cout << fmt::format("{}: {} kernels, {} failure-recovery pairs, generated in {:.2f} s\n", lib.robot,
                             lib.kernels.size(), lib.failure_pairs, seconds);
    std::cout << fmt::format("  {:<56} {:>8} {:>8} {:>6} {:>6}\n", "kernel", "mul", "add", "div", "calls");
    for (const auto& k : lib.kernels)
      std::cout << fmt::format("  {:<56} {:>8} {:>8} {:>6} {:>6}\n", k.name, k.count.multiplications,
                               k.count.additions, k.count.divisions, k.count.function_calls);
  } else {
    std::cout << fmt::format("wrote {} files for {} to {}\n", lib.files.size(), lib.robot, o.output_directory);
  }
  return 0;
}

}  // namespace

void register_generate(CLI::App& app, CommandRunner& run) {
  auto options = std::make_shared<GenerateCommandOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "emit a C++ kernel library for a robot (or the runtime registry)");
  cmd->add_option("inputs", options->inputs, "ROBOT.yaml, or with --registry the generated robot directories")
      ->required();
  cmd->add_option("-o,--output", options->output_directory, "output directory (e.g. generated/NAME)");
  cmd->add_option("--registry", options->registry, "write the kernel registry source to this file");
  cmd->add_option("--christoffel", options->christoffel, "emit christoffel(): auto (dof <= 4), always, never");
  cmd->add_option("--derivatives", options->derivatives,
                  "emit inverse/forward_dynamics_derivatives: auto (dof <= 8), always, never");
  cmd->add_option("--max-joints", options->max_joints,
                  "size guard of the full library (default 100; 0: no limit; --kernels dynamics has none)");
  cmd->add_option("--label", options->label, "how the generated files name the description");
  cmd->add_option("--set", options->set, "override design-parameter defaults: name=value[,name=value]");
  cmd->add_flag("--stats", options->stats, "print the operation count of every kernel");
  cmd->add_option("--kernels", options->kernels,
                  "all (default), or dynamics: mass_matrix and bias only (H, C qd; rigid fixed/free-floating chains)");
  cmd->add_flag("--timing", options->timing,
                "print read / derive / CSE / emission seconds to stderr (in-process, no start-up)");
  cmd->callback([&run, options] { run = [options] { return run_generate(*options); }; });
}

}  // namespace recoverdyn::cli
