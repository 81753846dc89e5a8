#include "generator/description/robot_description.hpp"

#include "generator/symbolic/rotation.hpp"

namespace recoverdyn {

const char* to_string(BaseMode mode) {
  switch (mode) {
    case BaseMode::fixed: return "fixed";
    case BaseMode::floating: return "floating";
    case BaseMode::free_floating: return "free-floating";
    case BaseMode::attitude_controlled: return "attitude-controlled";
  }
  return "?";
}

GiNaC::matrix placement_rotation(const JointPlacement& placement) {
  if (placement.rotation) return *placement.rotation;
  return rpy_rotation(placement.rpy[0].expr, placement.rpy[1].expr, placement.rpy[2].expr);
}

GiNaC::exmap RobotDescription::default_substitution(
    const std::map<std::string, GiNaC::ex>& overrides) const {
  GiNaC::exmap m;
  for (const auto& [name, sym] : symbols) {
    auto it = overrides.find(name);
    m[sym] = it != overrides.end() ? it->second : symbol_defaults.at(name);
  }
  return m;
}

bool RobotDescription::is_tree() const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (parent(k) != static_cast<int>(k) - 1) return true;
  return false;
}

}  // namespace recoverdyn
