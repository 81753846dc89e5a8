#include "tests/peers/support/reference_robot.hpp"
#include "generated/registry.hpp"

#include "generator/description/description_reader.hpp"

#include <filesystem>
#include <map>
#include <mutex>

namespace recoverdyn::peers {

ReferenceRobot::ReferenceRobot(const std::string& yaml_path)
    : description_(std::make_unique<RobotDescription>(read_robot_description(yaml_path))),
      dynamics_(std::make_unique<SymbolicDynamics>(derive_dynamics(*description_))),
      evaluator_(std::make_unique<DynamicsEvaluator>(*dynamics_)),
      peer_model_(peer_robot_from_description(*description_)),
      kernels_(generated::builtin_registry().find(description_->name)) {}

const ReferenceRobot& reference_robot(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<ReferenceRobot>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  const std::filesystem::path source(RECOVERDYN_SOURCE_DIR);
  std::filesystem::path path = source / "robots" / (name + ".yaml");
  if (!std::filesystem::exists(path)) path = source / "tests" / "peers" / "data" / (name + ".yaml");
  return *cache.emplace(name, std::make_unique<ReferenceRobot>(path.string())).first->second;
}

}  // namespace recoverdyn::peers
