// The entry points that accept every kind of description file: a YAML description
// (description_reader.cpp), a URDF (urdf_reader.cpp, built in memory) and an overlay that
// completes a URDF (overlay.cpp). They sit above the three readers, so that none of them
// includes another's entry point.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/overlay.hpp"
#include "generator/description/urdf_reader.hpp"

#include <fstream>
#include <sstream>

namespace recoverdyn {

RobotDescription parse_robot_description(const std::string& yaml_text, const std::string& file_name) {
  // An overlay (a YAML file with a top-level `urdf:` key) completes a URDF (overlay.hpp).
  if (is_urdf_overlay(yaml_text)) return read_urdf_with_overlay_text(yaml_text, file_name);
  return parse_robot_description_yaml(yaml_text, file_name);
}

RobotDescription read_robot_description(const std::string& path) {
  if (is_urdf_path(path)) return read_urdf_description(path);
  std::ifstream in(path);
  if (!in) throw DescriptionError(path, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_robot_description(buffer.str(), path);
}

}  // namespace recoverdyn
