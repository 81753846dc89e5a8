// `recoverdyn sweep` (docs/sweep_format.md) on the command line: a small sweep of paper 1's Fig. 4
// scenario (shortened to 2 s) over l2 and random initial angles. Its rows are the cases simulated
// one by one, bit for bit; the bytes of cases.csv do not depend on the thread count, on MPI ranks
// or on an interruption and --resume; the exact verdicts agree with `analyze --set`; bad specs
// are `file:line: field: reason` with exit status 2.
#include "generated/registry.hpp"
#include "generator/cli/sweep_case.hpp"
#include "generator/cli/sweep_output.hpp"
#include "generator/cli/sweep_spec.hpp"
#include "runtime/scenario/scenario.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Run {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path cli() { return fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn"; }

// A fresh folder for one test.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       fmt::format("recoverdyn_sweep_{}_{}", name, std::chrono::steady_clock::now().time_since_epoch().count());
  fs::create_directories(dir);
  return dir;
}

Run run_command(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int status = std::system((command + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
  Run r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

Run run_cli(const std::string& arguments, const fs::path& dir) {
  INFO("build the recoverdyn target first: " << cli().string());
  REQUIRE(fs::exists(cli()));
  return run_command("'" + cli().string() + "' " + arguments, dir);
}

// Paper 1 Fig. 4 (joint 2 failed, PD law 23), 2 s: l2 in {0, 1/4}, two random initial states.
std::string small_sweep() {
  return fmt::format(R"(sweep: small
scenario:
  robot: {}/robots/pd1991_free_floating.yaml
  failed_joints: [q2]
  controller:
    law: pd
    terms:
      - {{torque: q1, error: q2, kp: 50, kd: 45, set_point_deg: 0, sign: -1}}
  initial: {{theta0_deg: 39.6, q1_deg: -134.2, q2_deg: 134.4}}
  duration: 2
  output_period: 0.05
  integrator: {{method: dopri5, abs_tol: 1e-8, rel_tol: 1e-8}}
vary:
  parameters:
    l2: {{from: 0, to: 0.25, count: 2}}
  initial:
    q1_deg: {{random: [-180, 180]}}
    q2_deg: {{random: [90, 150]}}
draws: 2
seed: 7
tolerance_deg: 60
)",
                     RECOVERDYN_SOURCE_DIR);
}

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::stringstream in(csv);
  std::string line;
  while (std::getline(in, line)) out.push_back(recoverdyn::cli::split_csv_line(line));
  return out;
}

bool mpi_built(const fs::path& dir) {
  return run_cli("sweep --help", dir).out.find("built with MPI") != std::string::npos &&
         std::system("command -v mpirun > /dev/null 2>&1") == 0;
}

}  // namespace

TEST_CASE("sweep: every row equals its case simulated alone", "[sweep][cli]") {
  using namespace recoverdyn;
  const fs::path dir = scratch("alone");
  const fs::path spec_file = write(dir / "small.yaml", small_sweep());
  const Run r = run_cli("sweep '" + spec_file.string() + "' -o '" + (dir / "out").string() + "' --threads 1 -q --write-scenarios '" +
                            (dir / "cases").string() + "'",
                        dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto table = rows(slurp(dir / "out" / "cases.csv"));
  REQUIRE(table.size() == 5);
  const cli::SweepSpec spec = cli::read_sweep_spec(spec_file.string());
  const std::size_t first_metric = 2 + spec.inputs.size() + 2;
  auto lookup = [](const runtime::RobotReference& robot) { return generated::builtin_registry().find(robot.name); };
  for (std::size_t k = 0; k < 4; ++k) {
    // The scenario `simulate` would run, run the way it runs it.
    const fs::path file = dir / "cases" / fmt::format("case_{:06d}.yaml", k);
    runtime::Scenario scenario = runtime::load_scenario(file.string(), lookup);
    runtime::RobotModel model(*scenario.kernels);
    runtime::apply_parameters(scenario, model);
    auto controller = runtime::make_controller(scenario, model);
    runtime::Simulator simulator(model, *controller, scenario.setup);
    const std::vector<std::string> metrics = cli::run_metrics(spec, scenario, model, simulator.run());
    const auto& row = table[k + 1];
    REQUIRE(row.size() == first_metric + metrics.size());
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      INFO("case " << k << " column " << table[0][first_metric + m]);
      CHECK(row[first_metric + m] == metrics[m]);
    }
  }
  // The command itself on case 3: its torque history's peak is the row's (12 digits, simulate's CSV).
  const Run s = run_cli("simulate '" + (dir / "cases" / "case_000003.yaml").string() + "' -q -o '" + (dir / "run.csv").string() + "'", dir);
  REQUIRE(s.status == 0);
  const auto run = rows(slurp(dir / "run.csv"));
  const auto column = std::find(run[0].begin(), run[0].end(), "tau_q1") - run[0].begin();
  double peak = 0;
  for (std::size_t k = 1; k < run.size(); ++k) peak = std::max(peak, std::abs(std::stod(run[k][column])));
  const auto torque = std::find(table[0].begin(), table[0].end(), "max_abs_torque_q1") - table[0].begin();
  CHECK(fmt::format("{:.12g}", peak) == fmt::format("{:.12g}", std::stod(table[4][torque])));
  fs::remove_all(dir);
}

TEST_CASE("sweep: cases.csv has the same bytes for 1 and 2 threads and 2 MPI ranks", "[sweep][cli]") {
  const fs::path dir = scratch("threads");
  const fs::path spec = write(dir / "small.yaml", small_sweep());
  const std::string base = "sweep '" + spec.string() + "' -q -o '";
  REQUIRE(run_cli(base + (dir / "one").string() + "' --threads 1", dir).status == 0);
  REQUIRE(run_cli(base + (dir / "two").string() + "' --threads 2", dir).status == 0);
  const std::string one = slurp(dir / "one" / "cases.csv");
  CHECK(one == slurp(dir / "two" / "cases.csv"));
  CHECK(slurp(dir / "one" / "summary.json") == slurp(dir / "two" / "summary.json"));
  // The figures of one of them (gnuplot).
  const Run plot = run_cli("plot-sweep '" + (dir / "one").string() + "'", dir);
  INFO(plot.err);
  CHECK(plot.status == 0);
  for (const char* figure : {"success_map.png", "success_rate.png", "histograms.png"}) CHECK(fs::exists(dir / "one" / figure));
  if (mpi_built(dir)) {
    // Open MPI refuses root without these (CI containers run as root).
    const Run mpi = run_command("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 --oversubscribe '" +
                                    cli().string() + "' " + base + (dir / "mpi").string() + "'",
                                dir);
    INFO(mpi.err);
    REQUIRE(mpi.status == 0);
    CHECK(one == slurp(dir / "mpi" / "cases.csv"));
  } else {
    WARN("recoverdyn built without MPI or no mpirun: the MPI case is skipped");
  }
  fs::remove_all(dir);
}

TEST_CASE("sweep --resume completes an interrupted sweep to the same cases.csv", "[sweep][cli]") {
  const fs::path dir = scratch("resume");
  std::string text = small_sweep();
  text.replace(text.find("draws: 2"), 8, "draws: 8");
  const fs::path spec = write(dir / "s.yaml", text);
  const std::string base = "sweep '" + spec.string() + "' -q --threads 1 -o '";
  REQUIRE(run_cli(base + (dir / "whole").string() + "'", dir).status == 0);
  const std::string whole = slurp(dir / "whole" / "cases.csv");
  SECTION("a half-written last row is dropped and recomputed") {
    REQUIRE(run_cli(base + (dir / "cut").string() + "'", dir).status == 0);
    const std::size_t header = whole.find('\n') + 1;
    const std::size_t cut = whole.find('\n', whole.find('\n', header) + 1) + 15;  // two rows and part of a third
    fs::remove(dir / "cut" / "cases.csv");
    write(dir / "cut" / "cases.csv.partial", whole.substr(0, cut));
    REQUIRE(run_cli(base + (dir / "cut").string() + "' --resume", dir).status == 0);
    CHECK(slurp(dir / "cut" / "cases.csv") == whole);
    CHECK_FALSE(fs::exists(dir / "cut" / "cases.csv.partial"));
  }
  SECTION("SIGTERM mid-sweep, then --resume") {
    const fs::path out = dir / "killed";
    // Started as a child of this test, so that it is waited for (never left a zombie).
    const std::string spec_arg = spec.string(), out_arg = out.string(), program = cli().string();
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      execl(program.c_str(), program.c_str(), "sweep", spec_arg.c_str(), "-q", "--threads", "1", "-o", out_arg.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait for the first rows (at most 60 s), then stop it.
    const auto t0 = std::chrono::steady_clock::now();
    auto rows_written = [&] {
      const std::string partial = slurp(out / "cases.csv.partial");
      return std::count(partial.begin(), partial.end(), '\n');
    };
    while (rows_written() < 3 && !fs::exists(out / "cases.csv") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    if (fs::exists(out / "cases.csv")) WARN("the sweep finished before SIGTERM reached it");
    REQUIRE(run_cli(base + out.string() + "' --resume", dir).status == 0);
    CHECK(slurp(out / "cases.csv") == whole);
  }
  fs::remove_all(dir);
}

TEST_CASE("sweep: the exact verdict per case agrees with analyze --set", "[sweep][cli]") {
  const fs::path dir = scratch("verdict");
  const fs::path spec = write(dir / "small.yaml", small_sweep());
  REQUIRE(run_cli("sweep '" + spec.string() + "' -q -o '" + (dir / "out").string() + "'", dir).status == 0);
  const auto table = rows(slurp(dir / "out" / "cases.csv"));
  const auto verdict = std::find(table[0].begin(), table[0].end(), "verdict") - table[0].begin();
  // Cases 0 and 2: l2 = 0 (Figs. 6-7, q2 ignorable) and l2 = 1/4 (drift).
  for (const auto& [row, l2] : std::vector<std::pair<std::size_t, std::string>>{{1, "0"}, {3, "1/4"}}) {
    const Run a = run_cli("analyze '" + std::string(RECOVERDYN_SOURCE_DIR) + "/robots/pd1991_free_floating.yaml' --failed q2 --set l2=" + l2 + " --json", dir);
    REQUIRE(a.status == 0);
    CHECK(table[row][verdict] == nlohmann::json::parse(a.out)["failures"][0]["verdict"].get<std::string>());
  }
  CHECK(table[1][verdict] == "recoverable_stable");
  CHECK(table[3][verdict] == "recoverable_drift");
  fs::remove_all(dir);
}

TEST_CASE("sweep: bad specs are file:line: field: reason, exit status 2", "[sweep][cli]") {
  const fs::path dir = scratch("bad");
  const std::string head = fmt::format("sweep: bad\nscenario: {}/robots/scenarios/pd1991_fig4_drift.yaml\n", RECOVERDYN_SOURCE_DIR);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"vary:\n  parameters:\n    l9: [1]\n", ":5: vary.parameters.l9: unknown parameter 'l9'"},
      {"vary:\n  parameters:\n    l2: {from: 0, to: 1, count: 0}\n", ":5: vary.parameters.l2.count: empty range"},
      {"vary:\n  failed: [q1, q7]\n", ":4: vary.failed[1]: 'q7' is not a joint of robot pd1991_free_floating"},
      {"max_cases: 100\nvary:\n  parameters:\n    l2: {from: 0, to: 1, count: 11}\n    m2: {from: 1, to: 2, count: 11}\n",
       ":3: max_cases: 121 cases, more than the limit 100"},
  };
  for (const auto& [body, expected] : cases) {
    const fs::path spec = write(dir / "bad.yaml", head + body);
    const Run r = run_cli("sweep '" + spec.string() + "' -o '" + (dir / "out").string() + "'", dir);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(spec.string() + expected) != std::string::npos);
  }
  // --max-cases replaces the stated limit.
  const fs::path limited = write(dir / "limited.yaml", small_sweep() + "max_cases: 3\n");
  const Run refused = run_cli("sweep '" + limited.string() + "' -q -o '" + (dir / "out").string() + "'", dir);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("max_cases: 4 cases, more than the limit 3") != std::string::npos);
  CHECK(run_cli("sweep '" + limited.string() + "' --max-cases 4 -q -o '" + (dir / "out").string() + "'", dir).status == 0);
  fs::remove_all(dir);
}
