// The robot descriptions the dynamics tests iterate over: every robots/*.yaml (so a new robot is
// tested without editing a test) and the floating-base test robots in tests/data/.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace recoverdyn::testing {

inline std::vector<std::string> yaml_files_in(const std::string& folder) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(folder)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::vector<std::string> robot_files() { return yaml_files_in(std::string(RECOVERDYN_SOURCE_DIR) + "/robots"); }

inline std::vector<std::string> floating_test_robot_files() {
  return yaml_files_in(std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/floating_robots");
}

inline std::vector<std::string> all_dynamics_test_robots() {
  std::vector<std::string> out = robot_files();
  for (const auto& f : floating_test_robot_files()) out.push_back(f);
  return out;
}

}  // namespace recoverdyn::testing
