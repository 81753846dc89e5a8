// What each design symbol of a description physically is (a mass, a CM offset, a product of
// inertia, a joint placement), read from where the description uses it. The analysis uses it
// to give a solved design condition its physical reading ("l2 = 0: link2's CM lies on joint q2's
// axis") and to flag degenerate solutions (a vanishing mass or inertia).
#pragma once

#include "generator/description/robot_description.hpp"

#include <map>
#include <string>

namespace recoverdyn::analysis {

enum class ParameterKind { mass, inertia, inertia_product, cm_offset, joint_offset, other };

struct ParameterRole {
  ParameterKind kind = ParameterKind::other;
  std::string body;     // link (or "base") it belongs to
  std::string joint;    // the body's joint (cm_offset, joint_offset)
  std::string what;     // e.g. "mass of link2", "CM offset of link2 along x"
  bool nonnegative() const { return kind == ParameterKind::mass || kind == ParameterKind::inertia; }
};

std::map<std::string, ParameterRole> parameter_roles(const RobotDescription& robot);

// The physical reading of "symbol = 0" (empty when there is none to give).
std::string reading_of_zero(const ParameterRole& role, const RobotDescription& robot);

}  // namespace recoverdyn::analysis
