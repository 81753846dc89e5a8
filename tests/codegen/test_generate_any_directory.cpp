// `recoverdyn generate` names the description relative to the project that holds it, not to
// the working directory: run from the checkout, from robots/ and from an unrelated directory
// (with relative and absolute paths), it writes byte-identical files.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;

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

}  // namespace

TEST_CASE("generate gives the same bytes from any working directory", "[codegen][cli]") {
  const fs::path root = RECOVERDYN_SOURCE_DIR;
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  REQUIRE(fs::exists(cli));
  const fs::path scratch = fs::temp_directory_path() / ("recoverdyn_any_directory_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "elsewhere");
  const std::string robot = "pd1991_fixed_2link.yaml";
  // (working directory, how the description is named there)
  const std::pair<fs::path, std::string> runs[] = {
      {root, "robots/" + robot},
      {root / "robots", robot},
      {scratch / "elsewhere", (root / "robots" / robot).string()},
      {scratch / "elsewhere", fs::relative(root / "robots" / robot, scratch / "elsewhere").string()},
  };
  std::map<std::string, std::string> first;
  int k = 0;
  for (const auto& [directory, description] : runs) {
    const fs::path out = scratch / ("out" + std::to_string(k));
    const std::string command = "cd '" + directory.string() + "' && '" + cli.string() + "' generate '" + description +
                                "' -o '" + out.string() + "' > /dev/null";
    INFO(command);
    REQUIRE(std::system(command.c_str()) == 0);
    auto files = files_in(out);
    REQUIRE(!files.empty());
    if (k++ == 0) {
      first = files;
      // The header names the description as the committed generated/ does.
      REQUIRE(files.count("pd1991_fixed_2link.hpp"));
      CHECK(files.at("pd1991_fixed_2link.hpp").find("robots/" + robot) != std::string::npos);
    } else {
      CHECK(files == first);
    }
  }
  fs::remove_all(scratch);
}

TEST_CASE("generate reports its steps on stderr and writes the same files", "[codegen][cli][progress]") {
  const fs::path root = RECOVERDYN_SOURCE_DIR;
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  const fs::path scratch = fs::temp_directory_path() / ("recoverdyn_generate_progress_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::string robot = "pd1991_fixed_2link";
  // RECOVERDYN_PROGRESS=always prints from the first step (normally only past 3 s); stdout and the
  // files stay what they are without it.
  const std::string command = "cd '" + root.string() + "' && RECOVERDYN_PROGRESS=always '" + cli.string() +
                              "' generate robots/" + robot + ".yaml -o '" + (scratch / "out").string() + "' > '" +
                              (scratch / "stdout.txt").string() + "' 2> '" + (scratch / "stderr.txt").string() + "'";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream in(scratch / "stderr.txt");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string log = s.str();
  CHECK(log.find("1/3 deriving the model") != std::string::npos);
  CHECK(log.find("2/3 building the kernels") != std::string::npos);
  CHECK(log.find("3/3 emitting the files") != std::string::npos);
  CHECK(log.find("done") != std::string::npos);
  CHECK(files_in(scratch / "out") == files_in(root / "generated" / robot));
  fs::remove_all(scratch);
}
