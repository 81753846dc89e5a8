// Overlay: a YAML file that completes a URDF into a recoverdyn description. A URDF knows links,
// joints and inertials; the overlay adds what it cannot say: the base mode (and which link is
// the base), gravity, design symbols bound to URDF numbers, motors (flexible joints), drive data
// and failed joints. An overlay is accepted wherever a robot description is (it is recognized by
// its top-level `urdf:` key). Format: docs/description_format.md, "URDF and overlays".
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/description/urdf_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace recoverdyn {

struct Overlay {
  std::string file;       // the overlay file (for messages)
  std::string urdf_path;  // resolved relative to the overlay file
  UrdfImportOptions options;
  YAML::Node root;
};

// True when the text is a YAML mapping with a top-level `urdf` key.
bool is_urdf_overlay(const std::string& yaml_text);

// Parses and checks an overlay (DescriptionError with the overlay's file and line).
Overlay parse_overlay(const std::string& yaml_text, const std::string& file);
// Overlay options without a `urdf` key (the import command's --overlay may name the URDF itself).
Overlay parse_overlay_for(const std::string& yaml_text, const std::string& file, const std::string& urdf_path);

// Imports the overlay's URDF (with its base link / mode) and merges the overlay into the result.
UrdfImport import_with_overlay(const Overlay& overlay, const std::string& urdf_text);
void apply_overlay(const Overlay& overlay, UrdfImport& imported);

RobotDescription read_urdf_with_overlay_text(const std::string& yaml_text, const std::string& file);

}  // namespace recoverdyn
