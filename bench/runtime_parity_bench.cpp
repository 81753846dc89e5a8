// Speed parity of a robot compiled at run time with the same robot built in: the kernels of
// iiwa7_free_floating from the built-in table (generated/, compiled with the project) and from
// a shared library that generator/compile builds into a robot cache, as `recoverdyn simulate`
// and `recoverdyn compile` do for a robot that is not built in, timed in one process on the
// same states. The library is built from a copy of robots/iiwa7_free_floating.yaml under
// another name (its symbols then cannot collide with the built-in ones); the generated code is
// the same when this generator writes what generated/ holds (the program says whether it does;
// the `committed` source compiles generated/'s own code the same way, for a comparison of the
// same code in any case). Names: <kernel>/<source>, source = builtin | runtime | committed.
// See bench/README.md.
//
// The cache is $RECOVERDYN_CACHE_DIR when set (a second run then loads the library at once),
// else a temporary directory removed at the end.
#include "generated/registry.hpp"
#include "generator/compile/robot_cache.hpp"
#include "runtime/model/kernel_table.hpp"
#include "runtime/model/robot_model.hpp"
#include "runtime/model/shared_library_robot.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using recoverdyn::runtime::KernelTable;
using recoverdyn::runtime::RobotModel;
using recoverdyn::runtime::Vector;

constexpr const char* robot_name = "iiwa7_free_floating";
constexpr int state_count = 16;

struct States {
  std::vector<Vector> q, qd, tau;
};

States make_states(int n) {
  States s;
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.0, 1.0);
  for (int k = 0; k < state_count; ++k) {
    Vector q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      tau[i] = 10 * rate(rng);
    }
    s.q.push_back(q);
    s.qd.push_back(qd);
    s.tau.push_back(tau);
  }
  return s;
}

template <class Body>
void run_loop(benchmark::State& st, Body body) {
  int k = 0;
  for (auto _ : st) {
    body(k);
    k = (k + 1) % state_count;
  }
}

using Source = std::pair<std::string, const KernelTable*>;

// The three calls compared, each from every source back to back (under the same machine load):
// the raw forward-dynamics kernel, the fused H and h kernel, and the simulator's right-hand side
// through RobotModel (Eigen, the call the integrator makes).
void register_all(const std::vector<Source>& sources, const States& s) {
  for (const auto& [source, table] : sources) {
    const KernelTable& t = *table;
    const int n = t.dof;
    benchmark::RegisterBenchmark(("forward_dynamics/" + source).c_str(), [&t, &s, n](benchmark::State& st) {
      std::vector<double> qdd(n);
      run_loop(st, [&](int k) {
        benchmark::DoNotOptimize(t.forward_dynamics(s.q[k].data(), s.qd[k].data(), s.tau[k].data(), qdd.data(), nullptr));
        benchmark::DoNotOptimize(qdd.data());
      });
    });
  }
  for (const auto& [source, table] : sources) {
    const KernelTable& t = *table;
    const int n = t.dof;
    if (!t.dynamics) continue;
    benchmark::RegisterBenchmark(("dynamics/" + source).c_str(), [&t, &s, n](benchmark::State& st) {
      std::vector<double> H(n * n), h(n);
      run_loop(st, [&](int k) {
        t.dynamics(s.q[k].data(), s.qd[k].data(), H.data(), h.data(), nullptr);
        benchmark::DoNotOptimize(H.data());
        benchmark::DoNotOptimize(h.data());
      });
    });
  }
  for (const auto& [source, table] : sources) {
    const KernelTable& t = *table;
    benchmark::RegisterBenchmark(("model_forward_dynamics/" + source).c_str(), [&t, &s](benchmark::State& st) {
      const RobotModel model(t);
      run_loop(st, [&](int k) { benchmark::DoNotOptimize(model.forward_dynamics(s.q[k], s.qd[k], s.tau[k])); });
    });
  }
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}


// The committed generated/ sources of the robot, renamed, compiled into a shared library with
// the robot cache's compiler and flags (compile::compiler_command, compiler_flags) and loaded
// like a cache entry: the same code as the built-in table whatever this generator writes, so
// that this comparison isolates the shared library (PIC, dlopen) from the generation.
const KernelTable& compile_committed_sources(const fs::path& dir) {
  const fs::path source = fs::path(RECOVERDYN_SOURCE_DIR) / "generated" / robot_name;
  const std::string renamed = std::string(robot_name) + "_committed";
  fs::create_directories(dir);
  for (const char* suffix : {".cpp", ".hpp", "_eigen.hpp", "_kernel_table.cpp"}) {
    std::ofstream out(dir / (renamed + suffix));
    out << std::regex_replace(read_text(source / (std::string(robot_name) + suffix)), std::regex(robot_name), renamed);
  }
  std::ofstream(dir / "entry.cpp") << "#include \"runtime/model/kernel_table.hpp\"\n"
                                      "namespace recoverdyn::generated::" << renamed
                                   << " { const runtime::KernelTable& kernel_table(); }\n"
                                      "extern \"C\" const recoverdyn::runtime::KernelTable* recoverdyn_kernel_table() {\n"
                                      "  return &recoverdyn::generated::" << renamed << "::kernel_table();\n}\n";
  std::string command = "cd '" + dir.string() + "' && " + recoverdyn::compile::compiler_command();
  for (const auto& flag : recoverdyn::compile::compiler_flags()) command += " " + flag;
  command += " -I'" + std::string(RECOVERDYN_SOURCE_DIR) + "' -I. " + renamed + ".cpp " + renamed +
             "_kernel_table.cpp entry.cpp -o lib" + renamed + ".so > build.log 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("compiling the committed sources failed: " + (dir / "build.log").string());
  return recoverdyn::runtime::load_robot_library((dir / ("lib" + renamed + ".so")).string());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const KernelTable* builtin = recoverdyn::generated::builtin_registry().find(robot_name);
  if (!builtin) {
    std::fprintf(stderr, "no built-in kernels for %s\n", robot_name);
    return 1;
  }
  const char* given = std::getenv("RECOVERDYN_CACHE_DIR");
  const bool temporary = !(given && *given);
  const fs::path cache_dir = temporary ? fs::temp_directory_path() / ("recoverdyn_parity_" + std::to_string(::getpid()))
                                       : fs::path(given);
  const fs::path copy = cache_dir / "descriptions" / "iiwa7_free_floating_runtime.yaml";
  fs::create_directories(copy.parent_path());
  {
    std::ofstream out(copy);
    out << std::regex_replace(read_text(fs::path(RECOVERDYN_SOURCE_DIR) / "robots" / (std::string(robot_name) + ".yaml")),
                              std::regex("robot: iiwa7_free_floating"), "robot: iiwa7_free_floating_runtime");
  }
  recoverdyn::compile::RobotCache cache(cache_dir);
  const auto start = std::chrono::steady_clock::now();
  const KernelTable& runtime = cache.load(copy.string(), [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "run-time table of %s ready in %.2f s (cache %s)\n", runtime.name, seconds, cache_dir.c_str());
  if (runtime.dof != builtin->dof) {
    std::fprintf(stderr, "dof mismatch: %d vs %d\n", runtime.dof, builtin->dof);
    return 1;
  }
  // The comparison is of the same code only when this generator writes what generated/ holds.
  const std::string key = cache.key(copy.string());
  for (const auto& entry : cache.list()) {
    if (entry.key != key) continue;
    const std::string committed = std::regex_replace(
        read_text(fs::path(RECOVERDYN_SOURCE_DIR) / "generated" / robot_name / (std::string(robot_name) + ".cpp")),
        std::regex("iiwa7_free_floating"), "iiwa7_free_floating_runtime");
    const bool same = committed == read_text(entry.directory / "iiwa7_free_floating_runtime.cpp");
    std::fprintf(stderr, "generated code of the run-time library %s generated/%s (up to the name)\n",
                 same ? "is identical to" : "DIFFERS from", robot_name);
  }
  const States states = make_states(builtin->dof);
  // Same results bit for bit: the same generated code, the same compiler and flags.
  {
    std::vector<double> a(builtin->dof), b(builtin->dof);
    for (int k = 0; k < state_count; ++k) {
      builtin->forward_dynamics(states.q[k].data(), states.qd[k].data(), states.tau[k].data(), a.data(), nullptr);
      runtime.forward_dynamics(states.q[k].data(), states.qd[k].data(), states.tau[k].data(), b.data(), nullptr);
      if (a != b) std::fprintf(stderr, "note: forward_dynamics differs in the last bits at state %d\n", k);
    }
  }
  const auto compile_start = std::chrono::steady_clock::now();
  const KernelTable& committed = compile_committed_sources(cache_dir / "committed");
  std::fprintf(stderr, "committed sources compiled into a shared library in %.2f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - compile_start).count());
  // Sources: builtin (linked into this program), runtime (the robot cache's library, generated
  // by this generator), committed (generated/'s code as a shared library).
  register_all({{"builtin", builtin}, {"runtime", &runtime}, {"committed", &committed}}, states);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (temporary) {
    std::error_code ec;
    fs::remove_all(cache_dir, ec);
  }
  return 0;
}
