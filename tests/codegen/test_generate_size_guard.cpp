// The size guard of `generate`: a full library beyond --max-joints (default 100) is refused
// before any derivation, with exit status 2, no files, and a message that names the size, the
// limit and the options that help (--kernels dynamics, --max-joints 0).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;

// A planar fixed-base chain of n identical links (numeric parameters).
void write_chain(const fs::path& path, int n) {
  std::ofstream out(path);
  out << "robot: chain" << n << "\ngeometry: planar\nbase:\n  mode: fixed\nlinks:\n";
  for (int i = 1; i <= n; ++i)
    out << "  - name: link" << i << "\n    joint: q" << i << "\n    l: 0.5\n    r: 0.5\n    m: 3\n    I: 0.25\n";
}
}  // namespace

TEST_CASE("generate refuses a full library over --max-joints with what would help (exit 2, no files)", "[codegen]") {
  const fs::path base = fs::temp_directory_path() / ("recoverdyn_size_guard_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  write_chain(base / "chain.yaml", 101);
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  auto run = [&](const std::string& flags) {
    const std::string command = cli.string() + " generate " + (base / "chain.yaml").string() + " -o " +
                                (base / "out").string() + " " + flags + " >/dev/null 2>" + (base / "err").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run("") == 2);
  CHECK(!fs::exists(base / "out"));
  std::ifstream in(base / "err");
  const std::string message(std::istreambuf_iterator<char>(in), {});
  CHECK(message.find("101 joints") != std::string::npos);
  CHECK(message.find("--max-joints 100") != std::string::npos);
  CHECK(message.find("--kernels dynamics") != std::string::npos);
  CHECK(message.find("--max-joints 0") != std::string::npos);
  CHECK(run("--max-joints -1") == 2);
  CHECK(!fs::exists(base / "out"));
  fs::remove_all(base);
}
