// URDF -> recoverdyn description, through urdfdom (Debian liburdfdom-dev; no XML parsing here).
//
// What is read: links and their inertials (origin xyz/rpy, mass, inertia), revolute, continuous,
// prismatic and fixed joints (origin, axis, dynamics damping/friction). Fixed joints are merged:
// the child's mass, CM and inertia join its parent body (parallel-axis theorem, exact), and
// joints below it are placed through the fixed transform. The designated base link (default:
// the URDF root) becomes the spacecraft base. The joints below it may branch (a tree: several
// moving children on one link, e.g. two arms on a torso or two fingers on a hand); the links are
// then listed depth first in document order, each naming its parent, and every leaf of the tree
// gets an end effector. A mimic joint is an error unless the import is told to hold it fixed or
// to make it a coordinate of its own (MimicJoints). Visual and collision geometry (meshes),
// limits, safety and calibration data are ignored with a note.
//
// URDF files hold doubles; every number is taken as the shortest decimal that reads back to the
// same double (what the author wrote), and angles within 1e-9 rad of a multiple of pi/4 as that
// exact multiple, so a URDF written from exact decimals gives exactly the model of the YAML file.
// Rotations stay exact (rational points of the circle for angles that are not quarter turns,
// generator/symbolic/circle_point.hpp), also when composed through fixed joints. Every urdfdom
// complaint is an error at the URDF element's line (urdf_chain.hpp). The description is built in
// memory (`model`); the description tree beside it serves `recoverdyn import` and overlays.
#pragma once

#include "generator/description/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

// What a `<mimic joint= multiplier= offset=>` joint becomes. recoverdyn's coordinates are the
// joint variables themselves, so the constraint q = multiplier q_master + offset cannot be
// expressed yet; the import rejects it unless told to hold the joint at its offset (the
// configuration at q_master = 0, the joint then merged like a fixed one) or to give it its own,
// unconstrained coordinate (the multibody before the constraint: with q = T p + offset, T
// constant, the constrained dynamics is T^T H T p_dd + T^T c = T^T tau).
enum class MimicJoints { reject, fixed, independent };
// "reject" | "fixed" | "independent"; nullopt for anything else.
std::optional<MimicJoints> mimic_joints_from_text(const std::string& text);

struct UrdfImportOptions {
  std::optional<std::string> robot_name;         // default: the URDF robot name
  std::optional<std::string> base_link;          // default: the URDF root link
  std::optional<std::string> base_mode;          // fixed | floating | free-floating | attitude-controlled
  // Serial chain: the tool link fixed to the last moving link (default: its single fixed leaf).
  // Tree: a leaf link fixed to any moving link, the first end effector (default: one per leaf).
  std::optional<std::string> end_effector_link;
  MimicJoints mimic = MimicJoints::reject;
};

struct UrdfImport {
  // The description as a YAML tree (docs/description_format.md), for `recoverdyn import` and
  // for completing by an overlay: exact numbers where their text is short, else 17-digit
  // decimals; a rotation composed through fixed joints as its rpy angles (within 1e-15 rad).
  YAML::Node description;
  std::vector<std::string> notes;  // what was ignored, merged or approximated
  RobotDescription model;          // the exact description, built directly (no text)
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
