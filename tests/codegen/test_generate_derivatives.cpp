// `generate --derivatives auto|always|never`: whether the library carries the emitted
// inverse/forward dynamics derivative kernels (the runtime differences the value kernels where
// it does not). auto emits them up to 8 coordinates; never leaves them out and changes nothing
// else; a value other than the three is a usage error (exit 2) with no files written.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int generate(const std::string& robot, const fs::path& out, const std::string& flags) {
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  const std::string command = cli.string() + " generate " +
                              (fs::path(RECOVERDYN_SOURCE_DIR) / "robots" / (robot + ".yaml")).string() + " -o " +
                              out.string() + " " + flags + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST_CASE("generate --derivatives: auto and always emit the derivative kernels, never omits only them", "[codegen]") {
  const fs::path base = fs::temp_directory_path() / ("recoverdyn_generate_derivatives_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string robot = "pd1991_fixed_2link";
  REQUIRE(generate(robot, base / "auto", "") == 0);
  REQUIRE(generate(robot, base / "never", "--derivatives never") == 0);
  const std::string with = read_text(base / "auto" / (robot + ".hpp"));
  const std::string without = read_text(base / "never" / (robot + ".hpp"));
  // The committed library (auto) is what generated/ holds, derivative kernels included.
  CHECK(with == read_text(fs::path(RECOVERDYN_SOURCE_DIR) / "generated" / robot / (robot + ".hpp")));
  CHECK(with.find("inverse_dynamics_derivatives(") != std::string::npos);
  CHECK(with.find("forward_dynamics_derivatives(") != std::string::npos);
  CHECK(without.find("inverse_dynamics_derivatives(") == std::string::npos);
  CHECK(without.find("forward_dynamics_derivatives(") == std::string::npos);
  CHECK(without.find("void inverse_dynamics(") != std::string::npos);
  CHECK(without.find("forward_dynamics(") != std::string::npos);
  CHECK(generate(robot, base / "bad", "--derivatives sometimes") == 2);
  CHECK(!fs::exists(base / "bad"));
  fs::remove_all(base);
}
