// Same input, same bytes: GiNaC orders the operands of sums and products by hashes that include
// object addresses; the printer (generator/symbolic/expression_printer.hpp) and the analysis
// order terms, factors and branches canonically, and the CLI still re-executes itself without
// address randomization (generator/cli/deterministic_process.cpp) for what follows GiNaC's
// order (tape evaluation, parts of the emitted code). Every command runs several times with
// randomization on and once with it off; all runs must print the same bytes (the analysis' own
// wall time, JSON key "seconds" and "analysis time" in the text report, excepted).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <sys/personality.h>
#include <unistd.h>

namespace {
namespace fs = std::filesystem;

// Children inherit the personality: set or clear ADDR_NO_RANDOMIZE around one command.
class AddressLayout {
 public:
  explicit AddressLayout(bool randomized) : saved_(personality(0xffffffff)) {
    REQUIRE(saved_ != -1);
    const unsigned long flags = randomized ? (saved_ & ~ADDR_NO_RANDOMIZE) : (saved_ | ADDR_NO_RANDOMIZE);
    REQUIRE(personality(flags) != -1);
  }
  ~AddressLayout() { personality(static_cast<unsigned long>(saved_)); }
  AddressLayout(const AddressLayout&) = delete;
  AddressLayout& operator=(const AddressLayout&) = delete;

 private:
  int saved_;
};

std::string run(const std::string& arguments, bool randomized) {
  AddressLayout layout(randomized);
  const std::string command =
      std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  out = std::regex_replace(out, std::regex("analysis time [0-9.]+ s"), "analysis time _ s");  // text report
  return std::regex_replace(out, std::regex("\"seconds\": [0-9.e+-]+"), "\"seconds\": _");
}

std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    out[entry.path().filename().string()] = s.str();
  }
  return out;
}

const std::string source = RECOVERDYN_SOURCE_DIR;
std::string robot(const std::string& name) { return "'" + source + "/robots/" + name + ".yaml'"; }

}  // namespace

TEST_CASE("derive and analyze print the same bytes on every run, whatever the address layout",
          "[analysis][cli][determinism]") {
  const std::string free_floating = robot("pd1991_free_floating"), flexible = robot("np2015_flexible_planar");
  for (const std::string& arguments :
       {"derive " + free_floating, "derive " + free_floating + " --latex", "derive " + free_floating + " --json",
        "analyze " + free_floating, "analyze " + free_floating + " --json", "analyze " + free_floating + " --markdown",
        "analyze " + robot("pd1991_fixed_2link") + " --markdown", "analyze " + flexible + " --json"}) {
    CAPTURE(arguments);
    const std::string first = run(arguments, true);
    CHECK(!first.empty());
    for (int again = 0; again < 3; ++again) CHECK(run(arguments, true) == first);
    CHECK(run(arguments, false) == first);
  }
}

TEST_CASE("generate emits the same files on every run, whatever the address layout", "[analysis][cli][determinism]") {
  const fs::path scratch = fs::temp_directory_path() / ("recoverdyn_determinism_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  for (const std::string name : {"pd1991_free_floating", "np2015_flexible_planar"}) {
    CAPTURE(name);
    std::map<std::string, std::string> first;
    for (int k = 0; k < 3; ++k) {
      const fs::path out = scratch / (name + std::to_string(k));
      run("generate " + robot(name) + " -o '" + out.string() + "'", k < 2);  // the last one not randomized
      auto files = files_in(out);
      CHECK(!files.empty());
      if (k == 0) first = files;
      else CHECK(files == first);
    }
  }
  fs::remove_all(scratch);
}
