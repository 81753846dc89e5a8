// Interrupted output (fault handling): `generate` and `simulate` write each output file
// as name.tmp.PID and rename it into place (generator/cli/cli_common.cpp). A SIGINT / SIGTERM
// while the temporary exists must leave neither the temporary nor a partial output file.
//
// To interrupt provably mid-write (not at a lucky moment), the test creates the temporary's
// name as a FIFO before the CLI starts (the PID is known after fork(), before exec()), keeps its
// read end open with a one-page pipe buffer and waits until the first bytes arrive: the CLI is
// then blocked inside the write of a file larger than a page, with the temporary open. The
// signal comes at exactly that point.
//
// Also: a run that stops early at a singular configuration still writes a valid CSV (exit 3).
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace recoverdyn::inputs_testing;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(RECOVERDYN_BINARY_DIR) / "inputs_test_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<fs::path> temporary_files(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path());
  return out;
}

struct InterruptedRun {
  bool reached_write = false;  // the CLI opened the temporary and wrote into it
  std::string first_bytes;     // what it had written when the signal came
  int wait_status = 0;
};

// Runs `recoverdyn arguments...` (stdout/stderr to `log`), with the temporary it will write
// first — `first_output` + ".tmp." + PID — pre-created as a FIFO; sends `signal_number` as soon
// as the CLI has written into it.
InterruptedRun interrupt_mid_write(const std::vector<std::string>& arguments, const fs::path& first_output,
                                   const fs::path& log, int signal_number) {
  InterruptedRun run;
  int release[2];
  REQUIRE(::pipe(release) == 0);
  std::vector<std::string> argv_text{std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn"};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log_path = log.string();

  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // Wait until the parent has prepared the FIFO, then become the CLI.
    ::close(release[1]);
    char go;
    if (::read(release[0], &go, 1) != 1) ::_exit(120);
    ::close(release[0]);
    const int out = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0) ::_exit(121);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execv(argv[0], argv.data());
    ::_exit(122);
  }
  ::close(release[0]);
  const std::string fifo = first_output.string() + ".tmp." + std::to_string(child);
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  // Read end open before the CLI starts (its open() for writing then succeeds at once), and a
  // one-page buffer so that any file over 4 KiB blocks the CLI inside write().
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  REQUIRE(::fcntl(reader, F_SETPIPE_SZ, 4096) >= 0);
  REQUIRE(::write(release[1], "g", 1) == 1);
  ::close(release[1]);

  // Wait for the first bytes (derivation and simulation come first: allow minutes under ASan).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(8);
  bool exited = false;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{reader, POLLIN, 0};
    if (::poll(&p, 1, 200) > 0 && (p.revents & POLLIN)) {
      char buffer[256];
      const ssize_t got = ::read(reader, buffer, sizeof buffer);
      if (got > 0) {
        run.first_bytes.assign(buffer, static_cast<std::size_t>(got));
        run.reached_write = true;
        break;
      }
    }
    if (::waitpid(child, &run.wait_status, WNOHANG) == child) {
      exited = true;
      break;
    }
  }
  if (!exited) {
    ::kill(child, signal_number);
    ::waitpid(child, &run.wait_status, 0);
  }
  ::close(reader);
  return run;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("simulate interrupted by SIGINT while writing its CSV leaves no temporary and no CSV", "[inputs][cli][signal]") {
  fs::path dir = scratch("interrupt_simulate");
  fs::path csv = dir / "run.csv";
  InterruptedRun run = interrupt_mid_write(
      {"simulate", source_path("robots/scenarios/pd1991_fig2_recovery.yaml"), "-o", csv.string(), "--quiet"}, csv,
      dir / "log.txt", SIGINT);
  INFO(read_text((dir / "log.txt").string()));
  REQUIRE(run.reached_write);
  CHECK(run.first_bytes.rfind("t,", 0) == 0);  // the CSV header had started
  REQUIRE(WIFSIGNALED(run.wait_status));
  CHECK(WTERMSIG(run.wait_status) == SIGINT);  // it died of the signal, after cleaning up
  CHECK(temporary_files(dir).empty());
  CHECK_FALSE(fs::exists(csv));
}

TEST_CASE("generate interrupted by SIGTERM while writing a kernel file leaves no temporary and no output", "[inputs][cli][signal]") {
  fs::path dir = scratch("interrupt_generate");
  fs::path out = dir / "out";
  fs::create_directories(out);
  // The header is the first file written (generator/codegen/robot_library.cpp) and is > 4 KiB.
  fs::path header = out / "pd1991_fixed_2link.hpp";
  InterruptedRun run = interrupt_mid_write(
      {"generate", source_path("robots/pd1991_fixed_2link.yaml"), "-o", out.string()}, header, dir / "log.txt", SIGTERM);
  INFO(read_text((dir / "log.txt").string()));
  REQUIRE(run.reached_write);
  CHECK(run.first_bytes.rfind("//", 0) == 0);
  REQUIRE(WIFSIGNALED(run.wait_status));
  CHECK(WTERMSIG(run.wait_status) == SIGTERM);
  CHECK(temporary_files(dir).empty());
  CHECK(fs::is_empty(out));  // nothing of the interrupted file, nothing after it
}

TEST_CASE("generate interrupted while writing its second file keeps the previous generation whole", "[inputs][cli][signal]") {
  // The four files of a generated robot are written to temporaries and renamed only when all are
  // complete: an interrupt while the .cpp (the second file) is being written must leave the
  // previous generation's four files exactly as they were, the header included.
  fs::path dir = scratch("interrupt_generate_second");
  fs::path out = dir / "out";
  fs::create_directories(out);
  const std::vector<std::string> names{"pd1991_fixed_2link.hpp", "pd1991_fixed_2link.cpp", "pd1991_fixed_2link_eigen.hpp",
                                       "pd1991_fixed_2link_kernel_table.cpp"};
  for (const auto& name : names) std::ofstream(out / name) << "// previous generation of " << name << "\n";
  InterruptedRun run = interrupt_mid_write({"generate", source_path("robots/pd1991_fixed_2link.yaml"), "-o", out.string()},
                                           out / "pd1991_fixed_2link.cpp", dir / "log.txt", SIGINT);
  INFO(read_text((dir / "log.txt").string()));
  REQUIRE(run.reached_write);
  REQUIRE(WIFSIGNALED(run.wait_status));
  CHECK(WTERMSIG(run.wait_status) == SIGINT);
  CHECK(temporary_files(dir).empty());
  for (const auto& name : names) CHECK(read_text((out / name).string()) == "// previous generation of " + name + "\n");
}

TEST_CASE("simulate stopped at a singular configuration writes a complete, valid CSV and exits 3", "[inputs][cli]") {
  // tests/runtime: driving q1 of the Fig. 2 arm by 90 deg forces q2 through h12 = 0 (paper 1
  // eq. 22), where the recovery law (20) is singular. Through the CLI, the rows so far must be
  // a well-formed CSV (header, equal column counts, finite numbers, increasing t).
  fs::path dir = scratch("singular_simulate");
  std::string scenario = read_text(source_path("robots/scenarios/pd1991_fig2_recovery.yaml"));
  auto at = scenario.find("set_points: {q1_deg: 20}");
  REQUIRE(at != std::string::npos);
  scenario.replace(at, std::string("set_points: {q1_deg: 20}").size(), "set_points: {q1_deg: 90}\n  singular_threshold: 1e-2");
  auto robot_at = scenario.find("robot: ");
  scenario.replace(robot_at, scenario.find('\n', robot_at) - robot_at, "robot: " + source_path("robots/pd1991_fixed_2link.yaml"));
  std::ofstream(dir / "singular.yaml") << scenario;
  fs::path csv = dir / "singular.csv";
  const std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn simulate " + (dir / "singular.yaml").string() +
                              " -o " + csv.string() + " --quiet > " + (dir / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  INFO(read_text((dir / "log.txt").string()));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  CHECK_THAT(read_text((dir / "log.txt").string()), Catch::Contains("singular"));
  CHECK(temporary_files(dir).empty());
  auto rows = csv_rows(csv);
  REQUIRE(rows.size() > 3);
  REQUIRE(rows[0].size() > 2);
  CHECK(rows[0][0] == "t");
  double previous_t = -1;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    REQUIRE(rows[r].size() == rows[0].size());
    for (const auto& cell : rows[r]) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      REQUIRE(end != cell.c_str());
      REQUIRE(*end == '\0');
      REQUIRE(std::isfinite(v));
    }
    const double t = std::stod(rows[r][0]);
    CHECK(t > previous_t);
    previous_t = t;
  }
  CHECK(previous_t < 10.0);  // stopped before the scenario's duration
}
