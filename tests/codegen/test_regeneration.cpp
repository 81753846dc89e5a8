// generated/ is committed so that the runtime builds without GiNaC: regenerating every robot
// in robots/ (and the registry) with the recoverdyn CLI must reproduce it byte for byte. Each
// generation runs in a fresh process, as it does for users (GiNaC orders terms by symbol
// creation, so a process that created other symbols first could print sums in another order).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace {
namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& command) { return std::system(command.c_str()); }
}  // namespace

TEST_CASE("committed generated/ is exactly what `recoverdyn generate` emits for robots/", "[codegen]") {
  const fs::path root = RECOVERDYN_SOURCE_DIR;
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  REQUIRE(fs::exists(cli));
  const fs::path scratch = fs::temp_directory_path() / ("recoverdyn_regeneration_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(root / "robots"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::string directories;
  for (const auto& file : files) {
    // Output directory named after the robot: the description's `robot` equals the file stem.
    const std::string name = file.stem().string();
    const fs::path out = scratch / name;
    const std::string command = "cd '" + root.string() + "' && '" + cli.string() + "' generate 'robots/" +
                                file.filename().string() + "' -o '" + out.string() + "' > /dev/null";
    INFO(command);
    REQUIRE(run(command) == 0);
    for (const auto& entry : fs::directory_iterator(out)) {
      fs::path committed = root / "generated" / name / entry.path().filename();
      INFO(committed.string() << " differs (regenerate: recoverdyn generate robots/" << file.filename().string()
                              << " -o generated/" << name << ")");
      REQUIRE(fs::exists(committed));
      CHECK(read_file(committed) == read_file(entry.path()));
    }
    directories += " '" + out.string() + "'";
  }
  REQUIRE(run("'" + cli.string() + "' generate --registry '" + (scratch / "registry.cpp").string() + "'" + directories +
              " > /dev/null") == 0);
  INFO("regenerate: recoverdyn generate --registry generated/registry.cpp generated/*/");
  CHECK(read_file(root / "generated" / "registry.cpp") == read_file(scratch / "registry.cpp"));
  fs::remove_all(scratch);
}
