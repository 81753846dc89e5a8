// `generate --kernels dynamics` (the generator benchmark's like-for-like comparison with SymPy):
// only H and C qd, from the same recursions as the full library, so the two kernels are the same
// programs (same operation counts) and nothing else is emitted; robots the recursions cannot
// describe are refused with a usage error (exit status 2) and no files.
#include "generator/codegen/robot_library.hpp"
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;
using namespace recoverdyn;

const codegen::KernelStatistics* find(const codegen::GeneratedLibrary& lib, const std::string& name) {
  for (const auto& k : lib.kernels)
    if (k.name == name) return &k;
  return nullptr;
}
}  // namespace

TEST_CASE("generate --kernels dynamics emits H and C qd with the full library's programs", "[codegen]") {
  for (const char* robot_name : {"pd1991_fixed_2link", "pd1991_free_floating"}) {
    CAPTURE(robot_name);
    const RobotDescription robot =
        read_robot_description((fs::path(RECOVERDYN_SOURCE_DIR) / "robots" / (std::string(robot_name) + ".yaml")).string());
    codegen::GenerateOptions dynamics;
    dynamics.kernels = codegen::GenerateOptions::Kernels::dynamics;
    const codegen::GeneratedLibrary small = codegen::generate_robot_library(robot, "x.yaml", dynamics);
    const codegen::GeneratedLibrary full = codegen::generate_robot_library(robot, "x.yaml");
    REQUIRE(small.kernels.size() == 2);
    for (const char* kernel : {"mass_matrix", "bias"}) {
      CAPTURE(kernel);
      const auto* a = find(small, kernel);
      const auto* b = find(full, kernel);
      REQUIRE(a != nullptr);
      REQUIRE(b != nullptr);
      CHECK(a->count.multiplications == b->count.multiplications);
      CHECK(a->count.additions == b->count.additions);
      CHECK(a->count.divisions == b->count.divisions);
    }
    CHECK(small.timing.derive >= 0);
    CHECK(small.timing.cse >= 0);
  }
}

TEST_CASE("generate --kernels dynamics refuses a flexible-joint robot (exit 2, no files)", "[codegen]") {
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  REQUIRE(fs::exists(cli));
  const fs::path out = fs::temp_directory_path() / ("recoverdyn_dynamics_only_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = cli.string() + " generate " +
                              (fs::path(RECOVERDYN_SOURCE_DIR) / "robots" / "np2015_flexible_planar.yaml").string() +
                              " -o " + out.string() + " --kernels dynamics 2>/dev/null";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(!fs::exists(out));
}
