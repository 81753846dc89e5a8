// What the run-time compilation tests share: the CLI run as a user runs it, with the robot
// cache in a directory of the test's own, and a scratch directory removed afterwards.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace recoverdyn::test {

namespace fs = std::filesystem;

inline const fs::path source_root = RECOVERDYN_SOURCE_DIR;
inline const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

struct Run {
  int status;
  std::string err;
};

// Runs the CLI with the cache in `cache`; stderr captured.
inline Run run(const fs::path& cache, const std::string& arguments, const std::string& environment = "") {
  const fs::path err = cache.parent_path() / ("stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string command = "RECOVERDYN_CACHE_DIR='" + cache.string() + "' " + environment + " '" + cli.string() +
                              "' " + arguments + " > /dev/null 2> '" + err.string() + "'";
  int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(err)};
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("recoverdyn_compile_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

}  // namespace recoverdyn::test
