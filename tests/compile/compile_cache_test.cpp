// Robots compiled at run time (generator/compile/robot_cache.hpp): a robot that is not built in
// simulates with no rebuild, the second run finds the cache, a renamed copy of a built-in robot
// gives the built-in robot's CSV byte for byte (same kernels, same compiler flags), concurrent
// first runs share one entry, and a missing compiler is a clear input error.
#include <catch2/catch.hpp>

#include "tests/compile/cli_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;
using namespace recoverdyn::test;
const fs::path& root = source_root;

// A robot no build contains: three links on a free-floating spacecraft (plausible values: a
// 100 kg spacecraft, 1 m links of 5-8 kg).
const char* arm3_ff = R"(robot: test_arm3_ff
description: three-link planar arm on a free-floating spacecraft (written by the test)
geometry: planar
base: {mode: free-floating, m: 100, I: 16.7, r0: 0.6}
links:
  - {name: link1, joint: q1, l: 0.5, r: 0.5, m: 8, I: 0.67}
  - {name: link2, joint: q2, l: 0.5, r: 0.5, m: 6, I: 0.5}
  - {name: link3, joint: q3, l: 0.3, r: 0.3, m: 5, I: 0.15}
)";

const char* arm3_scenario = R"(scenario: test_arm3_recovery
robot: arm3_ff.yaml
failed_joints: [q2]
controller:
  law: recovery
  sacrificed: q1
  kp: 4
  kd: 4
  set_points: {q2_deg: 30}
initial: {q1_deg: 10, q2_deg: 0, q3_deg: 40}
duration: 2
output_period: 0.1
integrator: {method: dopri5, abs_tol: 1e-10, rel_tol: 1e-10}
)";

}  // namespace

TEST_CASE("a robot that is not built in simulates with no rebuild; the second run finds the cache", "[compile]") {
  Scratch s;
  write_file(s.dir / "arm3_ff.yaml", arm3_ff);
  write_file(s.dir / "arm3.yaml", arm3_scenario);
  const fs::path cache = s.dir / "cache";
  const std::string simulate = "simulate '" + (s.dir / "arm3.yaml").string() + "' -o '" + (s.dir / "a.csv").string() + "'";
  Run first = run(cache, simulate);
  INFO(first.err);
  REQUIRE(first.status == 0);
  CHECK(first.err.find("generating") != std::string::npos);
  CHECK(first.err.find("compiling") != std::string::npos);
  Run second = run(cache, "simulate '" + (s.dir / "arm3.yaml").string() + "' -o '" + (s.dir / "b.csv").string() + "'");
  INFO(second.err);
  REQUIRE(second.status == 0);
  CHECK(second.err.find("compiling") == std::string::npos);
  CHECK(read_file(s.dir / "a.csv") == read_file(s.dir / "b.csv"));
  // Law (12) with q2 failed and q1 sacrificed makes the closed loop of z = (q2, q3) exactly
  // zdd = Kp (z_des - z) - Kd zd; with Kp = Kd = 4 (a double pole at -2), from rest at q2 = 0:
  // q2(t) = q2_des (1 - e^{-2t} (1 + 2t)). tau_q2 = 0 in every row.
  std::istringstream csv(read_file(s.dir / "a.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> columns;
  for (std::istringstream h(line); std::getline(h, line, ',');) columns.push_back(line);
  auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const std::size_t t_col = index("t"), q2_col = index("q2"), tau2_col = index("tau_q2");
  REQUIRE(q2_col < columns.size());
  REQUIRE(tau2_col < columns.size());
  const double q2_des = 30.0 * M_PI / 180.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    for (std::istringstream r(line); std::getline(r, line, ',');) v.push_back(std::stod(line));
    const double t = v[t_col];
    CHECK(v[tau2_col] == 0.0);
    CHECK(v[q2_col] == Approx(q2_des * (1 - std::exp(-2 * t) * (1 + 2 * t))).margin(1e-7));
    ++rows;
  }
  CHECK(rows == 21);
  // One entry, listed; clear removes it.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(cache))
    if (fs::exists(e.path() / "entry.txt")) ++entries;
  CHECK(entries == 1);
  REQUIRE(run(cache, "cache clear").status == 0);
  CHECK_FALSE(fs::exists(cache / "entry.txt"));
  entries = 0;
  for (const auto& e : fs::directory_iterator(cache))
    if (fs::exists(e.path() / "entry.txt")) ++entries;
  CHECK(entries == 0);
}

TEST_CASE("a renamed copy of a built-in robot, compiled at run time, gives the built-in CSV byte for byte", "[compile]") {
  Scratch s;
  std::string robot = read_file(root / "robots/pd1991_fixed_2link.yaml");
  robot = std::regex_replace(robot, std::regex("robot: pd1991_fixed_2link"), "robot: copy_of_fixed_2link");
  write_file(s.dir / "copy_of_fixed_2link.yaml", robot);
  std::string scenario = read_file(root / "robots/scenarios/pd1991_fig2_recovery.yaml");
  scenario = std::regex_replace(scenario, std::regex("robot: \\.\\./pd1991_fixed_2link.yaml"),
                                "robot: copy_of_fixed_2link.yaml");
  write_file(s.dir / "copy.yaml", scenario);
  const fs::path cache = s.dir / "cache";
  Run builtin = run(cache, "simulate '" + (root / "robots/scenarios/pd1991_fig2_recovery.yaml").string() + "' -o '" +
                               (s.dir / "builtin.csv").string() + "'");
  REQUIRE(builtin.status == 0);
  CHECK_FALSE(fs::exists(cache));  // a built-in robot needs no compiler and no cache
  Run copy = run(cache, "simulate '" + (s.dir / "copy.yaml").string() + "' -o '" + (s.dir / "copy.csv").string() + "'");
  INFO(copy.err);
  REQUIRE(copy.status == 0);
  CHECK(read_file(s.dir / "builtin.csv") == read_file(s.dir / "copy.csv"));
}

TEST_CASE("concurrent first runs of one robot share one complete cache entry", "[compile]") {
  Scratch s;
  write_file(s.dir / "arm3_ff.yaml", arm3_ff);
  const fs::path cache = s.dir / "cache";
  const std::string compile = "RECOVERDYN_CACHE_DIR='" + cache.string() + "' '" + cli.string() + "' compile -q '" +
                              (s.dir / "arm3_ff.yaml").string() + "'";
  const std::string both = "(" + compile + " & " + compile + " & wait) && " + compile;
  REQUIRE(std::system(both.c_str()) == 0);
  int entries = 0, leftovers = 0;
  for (const auto& e : fs::directory_iterator(cache)) {
    if (fs::exists(e.path() / "entry.txt")) ++entries;
    if (e.path().filename().string().rfind(".build-", 0) == 0) ++leftovers;
  }
  CHECK(entries == 1);
  CHECK(leftovers == 0);
}

TEST_CASE("a missing compiler is an input error naming the build log (exit 2)", "[compile]") {
  Scratch s;
  write_file(s.dir / "arm3_ff.yaml", arm3_ff);
  Run r = run(s.dir / "cache", "compile '" + (s.dir / "arm3_ff.yaml").string() + "'", "CXX=/nonexistent/c++");
  CHECK(r.status == 2);
  CHECK(r.err.find("compiler") != std::string::npos);
  CHECK(r.err.find("build.log") != std::string::npos);
  CHECK(r.err.find("internal error") == std::string::npos);
}
