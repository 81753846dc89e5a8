// A robot description evaluated to doubles, in the conventions every peer engine shares
// (shared/reference/peer_models.yaml header): joint k sits at a fixed transform (xyz, then
// R = Rz(yaw) Ry(pitch) Rx(roll)) in its parent's frame and turns about its local axis
// (revolute) or slides along it (prismatic); link k's frame is the joint frame after that
// motion; inertia is about the CM in the link frame.
// Built from the very RobotDescription recoverdyn derives from (design symbols at their
// defaults), so that a disagreement is a disagreement about dynamics, not about data.
#pragma once

#include "generator/description/robot_description.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::peers {

struct PeerBody {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       // CM in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the CM, body-frame axes
};

struct PeerLink {
  std::string body_name;
  std::string joint_name;
  // The link this joint is mounted on (-1: the base, or the world for a fixed base); unset, the
  // previous link (a serial chain). Links are listed parents first (a kinematic tree's lambda).
  std::optional<int> parent;
  // Parent frame -> joint frame (before the joint rotation). For a link on the base the mount
  // (its branch's own, else the description's) is folded in (base frame, or world for a fixed
  // base -> the joint).
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit axis in the joint frame
  // Revolute: link frame = joint frame * Rot(axis, q); prismatic: joint frame * Trans(q axis).
  bool prismatic = false;
  PeerBody body;
};

struct PeerRobot {
  std::string name;
  BaseMode base_mode = BaseMode::fixed;
  bool planar = false;  // planar descriptions become 3-D models with z axes
  PeerBody base;        // moving bases: the base frame origin is the base CM (com = 0)
  std::vector<PeerLink> links;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // world frame
  bool moving_base() const { return base_mode != BaseMode::fixed; }
  int joint_count() const { return static_cast<int>(links.size()); }
  int parent(std::size_t k) const { return links[k].parent.value_or(static_cast<int>(k) - 1); }
};

// Planar descriptions only carry izz; the 3-D peer model uses diag(0.6 izz, 0.6 izz, izz) as
// peer_models.yaml R1 does (the x/y moments never enter planar motion, the 0.6 keeps the
// tensors physical for MuJoCo/DART).
constexpr double planar_inplane_inertia_fraction = 0.6;

PeerRobot peer_robot_from_description(const RobotDescription& robot);

// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention of the description.
Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw);

}  // namespace recoverdyn::peers
