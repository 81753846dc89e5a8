// `recoverdyn analyze --json` on the paper 2 robot reports the decoupling structure under the key
// `decoupling` (issue contract: determinant, singular_set, a20, a21, a22), consistent with the
// exact analysis it comes from.
#include "generator/analysis/decoupling_matrix.hpp"
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

using namespace recoverdyn;

TEST_CASE("analyze --json has the decoupling key for flexible robots", "[flexible][cli]") {
  std::string robot = std::string(RECOVERDYN_SOURCE_DIR) + "/robots/np2015_flexible_planar.yaml";
  std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn analyze '" + robot + "' --json";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  nlohmann::json j = nlohmann::json::parse(out);
  REQUIRE(j.contains("decoupling"));
  const auto& d = j["decoupling"];
  for (const char* key : {"determinant", "singular_set", "a20", "a21", "a22"}) CHECK(d.contains(key));
  DecouplingAnalysis exact = analyze_decoupling(derive_dynamics(read_robot_description(robot)));
  CHECK(d["a20"].get<double>() == Approx(*exact.a20_value).epsilon(1e-12));
  CHECK(d["a21"].get<double>() == Approx(*exact.a21_value).epsilon(1e-12));
  CHECK(d["a22"].get<double>() == Approx(*exact.a22_value).epsilon(1e-12));
  CHECK_FALSE(d["coupling_strictly_upper_triangular"].get<bool>());  // free-floating: (31b)
  CHECK(j.contains("failures"));  // the paper 1 analysis is still there
}
