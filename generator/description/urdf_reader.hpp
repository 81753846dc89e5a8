// URDF -> recoverdyn description, through urdfdom (Debian liburdfdom-dev; no XML parsing here).
//
// What is read: links and their inertials (origin xyz/rpy, mass, inertia), revolute, continuous,
// prismatic and fixed joints (origin, axis, dynamics damping/friction). Fixed joints are merged:
// the child's mass, CM and inertia join its parent body (parallel-axis theorem, exact), and
// joints below it are placed through the fixed transform. The designated base link (default:
// the URDF root) becomes the spacecraft base; the chain from it must be serial. Visual and
// collision geometry (meshes), limits, mimic, safety and calibration data are ignored with a note.
//
// URDF files hold doubles; every number is taken as the shortest decimal that reads back to the
// same double (what the author wrote), and angles within 1e-9 rad of a multiple of pi/4 as that
// exact multiple, so a URDF written from exact decimals gives exactly the model of the YAML file.
// The result is a YAML description tree (exact numbers as text), which the YAML reader validates.
#pragma once

#include "generator/description/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

struct UrdfImportOptions {
  std::optional<std::string> robot_name;         // default: the URDF robot name
  std::optional<std::string> base_link;          // default: the URDF root link
  std::optional<std::string> base_mode;          // fixed | floating | free-floating | attitude-controlled
  std::optional<std::string> end_effector_link;  // default: the single fixed leaf below the last link
};

struct UrdfImport {
  YAML::Node description;          // a recoverdyn robot description (docs/description_format.md)
  std::vector<std::string> notes;  // what was ignored, merged or approximated
};

// Throws DescriptionError (file, field, reason) for anything recoverdyn cannot model.
UrdfImport import_urdf(const std::string& urdf_text, const std::string& file, const UrdfImportOptions& options = {});

// The description tree as YAML text, with a comment header naming the source.
std::string description_yaml_text(const UrdfImport& imported, const std::string& source);

bool is_urdf_path(const std::string& path);  // "*.urdf"
// read_robot_description() for a .urdf path: a fixed base at the root link, no symbols.
RobotDescription read_urdf_description(const std::string& path);
RobotDescription parse_urdf_description(const std::string& urdf_text, const std::string& file,
                                        const UrdfImportOptions& options = {});

}  // namespace recoverdyn
