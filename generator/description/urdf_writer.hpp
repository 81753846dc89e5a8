// recoverdyn description -> URDF (+ an overlay YAML for what URDF cannot hold), so that
// `recoverdyn import` of the pair gives the same model back (tests/inputs: identical H).
//
// The URDF gets one link per body: `<robot>_base` (with the base inertia for a moving base; its
// frame is the base CM frame), one fixed joint `<robot>_mount` to a massless mount link when the
// mount is not the identity, one revolute/prismatic joint per link (placement xyz/rpy, axis), the
// link inertial at its CM (rpy 0, the inertia about the CM in link axes), friction as joint
// dynamics, and a massless `<robot>_tool` link on a fixed joint at the end-effector point.
// A tree: each joint on its parent link, a branch's own mount as a massless `<link>_mount` link on
// the base, every named end effector a massless link of its name on its link (the first named by
// the overlay's end_effector_link, so it stays the tip; the importer gives a leaf without one an
// end effector of its own, and drops the others' on links that carry joints).
// Numbers are the parameters' default values, written as exact decimals where they have one
// (multiples of pi as doubles: the importer snaps them back). The overlay carries the base mode,
// gravity, design symbols (bound to the URDF numbers they replace), motors, drive data and
// unactuated joints; parameters that are expressions of symbols (DH or link-origin forms) are
// exported at their values, with a note.
#pragma once

#include "generator/description/robot_description.hpp"

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

struct UrdfExport {
  std::string urdf;
  std::optional<std::string> overlay;  // YAML, when the description needs more than the URDF
  std::vector<std::string> notes;
};

// `urdf_file_name` is what the overlay's `urdf:` key names (relative to the overlay file).
UrdfExport export_urdf(const RobotDescription& robot, const std::string& urdf_file_name);

}  // namespace recoverdyn
