// Robustness: the fuzz corpus (tests/data/fuzz/, with every input the fuzzers found)
// replays through the description, URDF, overlay and scenario readers without libFuzzer: each
// input is accepted or rejected with a user-input error (DescriptionError / ScenarioError),
// never anything else. The CLI rejects NaN / Inf states with exit status 2, and a failing
// `generate` or `simulate` leaves no temporary or partial file behind.
#include "fuzz/reader_entry_points.hpp"
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/urdf_reader.hpp"
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files_in(const std::string& folder) {
  std::vector<fs::path> out;
  if (!fs::is_directory(folder)) return out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

int run_cli(const std::string& arguments, const std::string& log) {
  std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments + " > " + log + " 2>&1";
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<fs::path> temporary_files(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path());
  return out;
}

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(RECOVERDYN_BINARY_DIR) / "inputs_test_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST_CASE("the fuzz corpus replays through the readers: only user-input errors", "[inputs][fuzz]") {
  struct Area {
    const char* folder;
    fuzz::ReaderVerdict (*reader)(const std::string& text, const std::string& file);
  };
  const Area areas[] = {{"tests/data/fuzz/description", fuzz::read_description_text},
                        {"tests/data/fuzz/urdf", fuzz::read_urdf_text},
                        {"tests/data/fuzz/scenario", fuzz::read_scenario_text},
                        {"tests/data/bad_robots", fuzz::read_description_text},
                        {"robots", fuzz::read_description_text}};
  std::size_t replayed = 0, accepted = 0;
  for (const Area& area : areas) {
    for (const fs::path& file : files_in(source_path(area.folder))) {
      if (area.reader == fuzz::read_description_text && file.extension() == ".urdf") continue;
      INFO(file.string());
      fuzz::ReaderVerdict verdict = area.reader(read_text(file.string()), file.string());
      CHECK(verdict != fuzz::ReaderVerdict::unexpected_exception);
      if (verdict == fuzz::ReaderVerdict::accepted) ++accepted;
      ++replayed;
    }
  }
  CHECK(replayed >= 20);
  CHECK(accepted >= 8);  // the shipped robots and seeds are valid
}

TEST_CASE("evaluate rejects NaN and Inf states with exit status 2", "[inputs][cli]") {
  fs::path dir = scratch("nan");
  std::string robot = source_path("robots/pd1991_fixed_2link.yaml");
  for (const char* bad : {"--q nan,0", "--q 0,inf", "--qd 0,-inf", "--q 0,1e999999", "--q 0,NaN"}) {
    INFO(bad);
    std::string log = (dir / "log.txt").string();
    CHECK(run_cli("evaluate " + robot + " " + bad, log) == 2);
    CHECK_THAT(read_text(log), Catch::Contains("--q") || Catch::Contains("--qd"));
  }
  CHECK(run_cli("evaluate " + robot + " --q 0.1,0.2", (dir / "ok.txt").string()) == 0);
}

TEST_CASE("a failing generate leaves no temporary or partial files", "[inputs][cli]") {
  fs::path dir = scratch("generate");
  // The output "directory" is a regular file: nothing can be written below it.
  std::ofstream(dir / "not_a_directory") << "x";
  CHECK(run_cli("generate " + source_path("robots/pd1991_fixed_2link.yaml") + " -o " + (dir / "not_a_directory").string(),
                (dir / "log1.txt").string()) != 0);
  // The robot is invalid: generate fails before writing anything.
  fs::path out = dir / "out";
  CHECK(run_cli("generate " + source_path("tests/data/bad_robots/negative_mass.yaml") + " -o " + out.string(),
                (dir / "log2.txt").string()) == 2);
  CHECK(temporary_files(dir).empty());
  CHECK((!fs::exists(out) || fs::is_empty(out)));
}

TEST_CASE("a failing simulate leaves no temporary or partial files", "[inputs][cli]") {
  fs::path dir = scratch("simulate");
  // A scenario whose initial state is NaN is rejected (exit 2) before any output.
  std::string scenario = read_text(source_path("tests/data/fuzz/scenario/pd1991_fig2_recovery.yaml"));
  auto at = scenario.find("q2_deg: 30");
  REQUIRE(at != std::string::npos);
  scenario.replace(at, 10, "q2_deg: .nan");
  // Keep the robot path valid from the scratch folder.
  auto robot_at = scenario.find("robot: ");
  scenario.replace(robot_at, scenario.find('\n', robot_at) - robot_at, "robot: " + source_path("robots/pd1991_fixed_2link.yaml"));
  std::ofstream(dir / "nan_state.yaml") << scenario;
  fs::path csv = dir / "nan_state.csv";
  CHECK(run_cli("simulate " + (dir / "nan_state.yaml").string() + " -o " + csv.string(), (dir / "log.txt").string()) == 2);
  CHECK_FALSE(fs::exists(csv));
  CHECK(temporary_files(dir).empty());
}

TEST_CASE("import and export write complete files or none", "[inputs][cli]") {
  fs::path dir = scratch("import");
  CHECK(run_cli("import " + source_path("robots/ur5.urdf") + " -o " + (dir / "ur5.yaml").string(), (dir / "log.txt").string()) == 0);
  CHECK(read_robot_description((dir / "ur5.yaml").string()).joint_count() == 6);
  CHECK(run_cli("export " + source_path("robots/iiwa7_fixed.yaml") + " --urdf " + (dir / "iiwa7.urdf").string(),
                (dir / "log2.txt").string()) == 0);
  // The exported pair reads back directly (the overlay names its URDF).
  CHECK(read_robot_description((dir / "iiwa7.overlay.yaml").string()).joint_count() == 7);
  // A URDF that is not valid: exit 2, no output file.
  std::ofstream(dir / "broken.urdf") << "<robot name='x'><link name='a'/>";
  CHECK(run_cli("import " + (dir / "broken.urdf").string() + " -o " + (dir / "broken.yaml").string(), (dir / "log3.txt").string()) == 2);
  CHECK_FALSE(fs::exists(dir / "broken.yaml"));
  CHECK(temporary_files(dir).empty());
}

TEST_CASE("a scenario with a NaN or Inf initial state or set point is rejected", "[inputs][fuzz]") {
  std::string base = read_text(source_path("tests/data/fuzz/scenario/pd1991_fig2_recovery.yaml"));
  std::string file = source_path("tests/data/fuzz/scenario/nan_probe.yaml");
  REQUIRE(fuzz::read_scenario_text(base, file) == fuzz::ReaderVerdict::accepted);
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"q2_deg: 30", "q2_deg: .nan"}, {"q2_deg: 30", "q2_deg: .inf"}, {"{q1_deg: 20}", "{q1_deg: -.inf}"}, {"kp: 4 ", "kp: .nan "}}) {
    std::string text = base;
    auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    INFO(to);
    CHECK(fuzz::read_scenario_text(text, file) == fuzz::ReaderVerdict::rejected);
  }
}

TEST_CASE("a URDF whose joints form a loop is rejected, not silently truncated", "[inputs][fuzz]") {
  // Fuzz finding: a joint whose parent is its own child. urdfdom accepts the file; the links
  // below the loop are not connected to the root, and the importer used to drop them (a 1-joint
  // robot from a 3-joint file). Every link must hang below the root.
  for (const char* name : {"joint_with_itself_as_parent.urdf", "joint_with_itself_as_parent_finding.urdf"}) {
    const std::string file = source_path(std::string("tests/data/fuzz/urdf/") + name);
    INFO(file);
    CHECK(fuzz::read_urdf_text(read_text(file), file) == fuzz::ReaderVerdict::rejected);
    try {
      parse_urdf_description(read_text(file), file);
      FAIL("accepted");
    } catch (const DescriptionError& e) {
      CHECK_THAT(e.what(), Catch::Contains("not connected to the root link"));
    }
  }
}
