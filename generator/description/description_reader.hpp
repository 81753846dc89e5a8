// Reads and validates a robot description (YAML). Every rejection names file, line, field and
// reason (DescriptionError); nothing is written anywhere while reading.
#pragma once

#include "generator/description/robot_description.hpp"

#include <string>

namespace recoverdyn {

RobotDescription read_robot_description(const std::string& path);
RobotDescription parse_robot_description(const std::string& yaml_text,
                                         const std::string& file_name = "<string>");

}  // namespace recoverdyn
