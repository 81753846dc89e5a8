// Same input, same bytes: `derive` and `analyze` print GiNaC expressions whose operand order
// depends on object addresses; the CLI re-executes itself without address randomization
// (generator/cli/deterministic_process.cpp), so repeated runs give identical reports (the
// analysis' own wall time, JSON key "seconds", excepted).
#include <catch2/catch.hpp>

#include <cstdio>
#include <regex>
#include <string>

namespace {

std::string run(const std::string& arguments) {
  const std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  return std::regex_replace(out, std::regex("\"seconds\": [0-9.e+-]+"), "\"seconds\": _");
}

}  // namespace

TEST_CASE("derive and analyze print the same bytes on every run", "[analysis][cli][determinism]") {
  const std::string robot = std::string(RECOVERDYN_SOURCE_DIR) + "/robots/pd1991_free_floating.yaml";
  for (const std::string& arguments : {"derive '" + robot + "'", "derive '" + robot + "' --latex",
                                      "analyze '" + robot + "' --json", "analyze '" + robot + "' --markdown"}) {
    const std::string first = run(arguments);
    CAPTURE(arguments);
    CHECK(!first.empty());
    for (int again = 0; again < 3; ++again) CHECK(run(arguments) == first);
  }
}
