// `recoverdyn evaluate --derivatives` and `recoverdyn linearize` on the command line: the JSON keys
// of their contracts, and bad input as `field: reason` with exit status 2.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Run {
  int status = -1;
  std::string out, err;
};

Run run_cli(const std::string& arguments) {
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  INFO("build the recoverdyn target first: " << cli.string());
  REQUIRE(fs::exists(cli));
  const fs::path dir = fs::temp_directory_path() /
                       ("recoverdyn_derivatives_cli_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(dir);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = "'" + cli.string() + "' " + arguments + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  Run r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove_all(dir);
  return r;
}

const std::string fig2 = "'" + std::string(RECOVERDYN_SOURCE_DIR) + "/robots/pd1991_fixed_2link.yaml'";

}  // namespace

TEST_CASE("CLI: evaluate --derivatives and linearize print their JSON keys", "[derivatives][cli]") {
  const Run evaluate = run_cli("evaluate " + fig2 + " --q 0.3,0.7 --qd 0.2,-0.4 --qdd 0.1,0.5 --tau 1,2 --derivatives --json");
  INFO(evaluate.err);
  REQUIRE(evaluate.status == 0);
  const auto j = nlohmann::json::parse(evaluate.out);
  for (const char* key : {"dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "dqdd_dtau", "H", "bias"}) {
    INFO(key);
    REQUIRE(j.contains(key));
  }
  CHECK(j["dqdd_dtau"].size() == 2);
  CHECK(j["dqdd_dtau"][0].size() == 2);

  const Run linearize = run_cli("linearize " + fig2 + " --q 0.4,1 --qd 0.1,0 --failed q1 --json");
  INFO(linearize.err);
  REQUIRE(linearize.status == 0);
  const auto l = nlohmann::json::parse(linearize.out);
  for (const char* key : {"state", "A", "B", "eigenvalues", "controllability_singular_values", "rank"}) {
    INFO(key);
    REQUIRE(l.contains(key));
  }
  CHECK(l["A"].size() == 4);
  CHECK(l["B"][0].size() == 1);  // q1's column removed
  CHECK(l["eigenvalues"][0].size() == 2);
  CHECK(l["rank"] == 4);
}

TEST_CASE("CLI: bad derivative and linearize options exit 2 with field: reason", "[derivatives][cli]") {
  const std::pair<std::string, std::string> cases[] = {
      {"evaluate " + fig2 + " --derivatives --qdd 1", "--qdd: expected 2 values"},
      {"evaluate " + fig2 + " --derivatives --tau 1,nan", "--tau: 'nan' is not a number"},
      {"evaluate " + fig2 + " --tau 1,2", "--qdd, --tau: only with --derivatives"},
      {"linearize " + fig2 + " --q 1,2,3", "--q: expected 2 values"},
      {"linearize " + fig2 + " --failed q9", "--failed: no coordinate named 'q9'"},
  };
  for (const auto& [arguments, message] : cases) {
    INFO(arguments);
    const Run r = run_cli(arguments);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(message));
  }
}

TEST_CASE("CLI: linearize SCENARIO --at T adds the closed loop and analyze's verdict", "[derivatives][cli][linearize]") {
  const std::string scenario = "'" + std::string(RECOVERDYN_SOURCE_DIR) + "/robots/scenarios/pd1991_fig2_recovery.yaml'";
  const Run r = run_cli("linearize " + scenario + " --at 0.5 --json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"state", "A", "B", "eigenvalues", "controllability_singular_values", "rank", "A_cl",
                          "closed_loop_eigenvalues", "closed_loop_state", "structural_verdict", "controller_jacobian"}) {
    INFO(key);
    REQUIRE(j.contains(key));
  }
  CHECK(j["at"] == 0.5);
  CHECK(j["B"][0].size() == 1);  // q1 failed: only q2's input
  CHECK(j["A_cl"].size() == 4);
  CHECK(j["structural_verdict"]["verdict"] == "recoverable_stable");
  CHECK(j["structural_verdict"]["method"]["coupling"] == "canonical form");

  const std::pair<std::string, std::string> bad[] = {
      {"linearize " + scenario + " --at 11", "pd1991_fig2_recovery.yaml:20: duration: --at 11 is beyond the scenario's end (10 s)"},
      {"linearize " + scenario + " --at -1", "pd1991_fig2_recovery.yaml:20: duration: --at -1 is negative"},
      {"linearize " + scenario + " --at 1,2", "--at: expected one time"},
      {"linearize " + scenario + " --at 1 --q 0,0", "--q: a scenario (--at) sets the state"},
  };
  for (const auto& [arguments, message] : bad) {
    INFO(arguments);
    const Run e = run_cli(arguments);
    CHECK(e.status == 2);
    CHECK(e.out.empty());
    CHECK_THAT(e.err, Catch::Contains(message));
  }
}
