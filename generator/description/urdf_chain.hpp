// A URDF read through urdfdom into the chain or tree recoverdyn models, with exact numbers:
// fixed joints merged (the child's mass, CM and inertia join its parent body by the
// parallel-axis theorem, joints below it placed through the fixed transform), every urdfdom
// complaint turned into a DescriptionError at the URDF element's line. urdf_reader.cpp turns
// the chain into a RobotDescription (in memory) and, for overlays and `recoverdyn import`, into
// a description tree.
#pragma once

#include "generator/description/urdf_reader.hpp"

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::urdf_chain {

struct Transform {  // x_parent = rotation x_child + translation
  GiNaC::matrix rotation = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));
  GiNaC::matrix translation{3, 1};
};

// An exact rotation and its rpy angles: exact quarter-turn multiples when the rotation is one
// (`exact`), else the angles as shortest decimals of doubles, for printing only.
struct ExactRotation {
  GiNaC::matrix rotation{3, 3};
  std::array<GiNaC::ex, 3> rpy;
  bool exact = true;
};

// Mass, first moment and inertia about the frame origin of a body, in one frame; exact.
struct MassProperties {
  GiNaC::ex mass = 0;
  GiNaC::matrix first_moment{3, 1};       // sum m c
  GiNaC::matrix inertia_at_origin{3, 3};  // sum (I_cm + m (|c|^2 1 - c c^T))
  bool any = false;

  void add(const GiNaC::ex& m, const GiNaC::matrix& com, const GiNaC::matrix& inertia_cm);
  GiNaC::matrix com() const;
  GiNaC::matrix inertia_about_com() const;
};

struct MovingBody {
  std::string link_name;
  std::string joint_name;
  std::string joint_type;  // revolute | prismatic
  int line = 0;            // the URDF line of the joint (the base: of the base link)
  ExactRotation placement_rotation;
  GiNaC::matrix placement_translation{3, 1};
  GiNaC::matrix axis{3, 1};
  MassProperties mass;
  std::optional<GiNaC::ex> damping, friction;
  std::vector<std::pair<std::string, Transform>> fixed_leaves;  // merged leaf links (tool frames)
  int parent = -1;  // index in Chain::bodies of the body this joint is mounted on; -1: the base
};

// A point of a body of a tree (end_effectors of the description).
struct EndEffectorPoint {
  std::string name;
  std::size_t body = 0;  // index in Chain::bodies
  GiNaC::matrix xyz{3, 1};
};

struct Chain {
  std::string file;
  std::string robot_name;  // a valid identifier
  std::string base_mode;   // as given (fixed, floating, free-floating, ...)
  bool moving_base = false;
  MovingBody base;
  std::vector<MovingBody> bodies;  // parents first (depth first, children in document order)
  bool tree = false;               // some body's parent is not the body before it
  std::optional<GiNaC::matrix> tool;  // end-effector point in the last body's frame (serial chains)
  std::vector<EndEffectorPoint> end_effectors;  // trees: one per leaf (the first is the tip)
  std::vector<std::string> notes;
};

// Throws DescriptionError (the URDF file, the element's line, the element, the reason).
Chain read_chain(const std::string& urdf_text, const std::string& file, const UrdfImportOptions& options);

std::string sanitized(const std::string& name);  // a URDF name as an identifier

}  // namespace recoverdyn::urdf_chain
