// recoverdyn compile ROBOT...: fills the run-time compilation cache ahead of time (generates the
// robot's kernels and compiles them into a shared library, generator/compile/robot_cache.hpp).
// recoverdyn cache list | clear: shows or empties that cache.
#include "generator/cli/cli_common.hpp"
#include "generator/compile/robot_cache.hpp"

#include <fmt/format.h>

#include <chrono>
#include <iostream>

namespace recoverdyn::cli {

namespace {

struct CompileOptions {
  std::vector<std::string> robots;
  bool quiet = false;
  bool print_library = false;
};

int run_compile(const CompileOptions& o) {
  compile::RobotCache cache;
  for (const auto& robot : o.robots) {
    const auto start = std::chrono::steady_clock::now();
    const bool cached = cache.contains(robot);
    const runtime::KernelTable& table =
        cache.load(robot, [&](const std::string& line) {
          if (!o.quiet) std::cerr << line << "\n";
        });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // For programs that load the library themselves (the Python module): its path alone.
    if (o.print_library)
      std::cout << (cache.directory() / cache.key(robot) / ("lib" + std::string(table.name) + ".so")).string() << "\n";
    else if (!o.quiet)
      std::cout << fmt::format("{}: {} ({} dof) {} in {:.2f} s; cache {}\n", robot, table.name, table.dof,
                               cached ? "found in the cache" : "compiled", seconds, cache.directory().string());
  }
  return 0;
}

struct CacheOptions {
  std::string action;
};

int run_cache(const CacheOptions& o) {
  compile::RobotCache cache;
  if (o.action == "list") {
    auto entries = cache.list();
    std::cout << fmt::format("cache: {} ({} entries)\n", cache.directory().string(), entries.size());
    for (const auto& e : entries)
      std::cout << fmt::format("  {:<28} {}  {:>8.1f} KiB  {}  {}\n", e.robot, e.key, e.bytes / 1024.0, e.created,
                               e.description);
    return 0;
  }
  if (o.action == "clear") {
    const std::size_t removed = cache.clear();
    std::cout << fmt::format("cache: {}: removed {} entries\n", cache.directory().string(), removed);
    return 0;
  }
  throw UsageError("cache: expected list or clear, got '" + o.action + "'");
}

}  // namespace

void register_compile(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<CompileOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compile", "Generate and compile robots into the run-time cache ($RECOVERDYN_CACHE_DIR) for simulate");
  cmd->add_option("robots", o->robots, "robot descriptions (.yaml, .urdf, overlays)")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "no progress or summary");
  cmd->add_flag("--print-library", o->print_library, "print each robot's library path instead of the summary");
  cmd->callback([o, &run] { run = [o] { return run_compile(*o); }; });

  auto c = std::make_shared<CacheOptions>();
  CLI::App* cache = app.add_subcommand("cache", "List or clear the run-time compilation cache");
  cache->add_option("action", c->action, "list | clear")->required()->check(CLI::IsMember({"list", "clear"}));
  cache->callback([c, &run] { run = [c] { return run_cache(*c); }; });
}

}  // namespace recoverdyn::cli
