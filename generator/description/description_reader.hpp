// Reads and validates a robot description (YAML). Every rejection names file, line, field and
// reason (DescriptionError); nothing is written anywhere while reading.
#pragma once

#include "generator/description/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace recoverdyn {

RobotDescription read_robot_description(const std::string& path);
RobotDescription parse_robot_description(const std::string& yaml_text,
                                         const std::string& file_name = "<string>");
// The same for a YAML tree built in code (URDF import, overlays): nodes copied from a parsed file
// keep their line numbers for messages; generated nodes have none.
RobotDescription parse_robot_description_node(const YAML::Node& root, const std::string& file_name);
// A YAML description only (parse_robot_description without the overlay dispatch).
RobotDescription parse_robot_description_yaml(const std::string& yaml_text, const std::string& file_name);
// read_robot_description and parse_robot_description also accept a .urdf file and an overlay YAML
// (a top-level `urdf:` key) that completes one: generator/description/urdf_reader.hpp and
// overlay.hpp; they are defined in description_file.cpp, above both readers.

}  // namespace recoverdyn
