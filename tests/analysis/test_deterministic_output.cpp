// Same input, same bytes, with address-space randomization on: GiNaC orders the operands of sums
// and products by hashes that include object addresses, and picks the signs of sums from that
// order, so the printer (generator/symbolic/expression_printer.hpp), the expression tape
// (generator/symbolic/expression_tape_order.cpp), the emitted code's canonical form
// (generator/codegen/straight_line_program.hpp) and the analysis order terms, factors and
// branches canonically instead. Every command runs several times with randomization explicitly
// on (each run another address layout) and once with it off; all runs must print the same bytes
// (the analysis' own wall time, JSON key "seconds" and "analysis time" in the text report,
// excepted).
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
        "analyze " + robot("pd1991_fixed_2link") + " --markdown", "analyze " + flexible + " --json",
        "derive " + robot("pd1991_decoupled_axis")}) {  // prints the sizes of its large entries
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
  // ur5: the spatial-recursion kernels (bindings of link-frame quantities, whose sums GiNaC
  // hands over with either sign); two randomized runs only, it takes a second each.
  for (const auto& [name, runs] : {std::pair<std::string, int>{"pd1991_free_floating", 3},
                                   {"np2015_flexible_planar", 3}, {"ur5", 2}}) {
    CAPTURE(name);
    std::map<std::string, std::string> first;
    for (int k = 0; k < runs; ++k) {
      const fs::path out = scratch / (name + std::to_string(k));
      run("generate " + robot(name) + " -o '" + out.string() + "'", k < 2);  // a third run not randomized
      auto files = files_in(out);
      CHECK(!files.empty());
      if (k == 0) first = files;
      else CHECK(files == first);
    }
  }
  fs::remove_all(scratch);
}
