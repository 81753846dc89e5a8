// Kinematics of the serial chain, symbolically, in the base (spacecraft) frame: rotations,
// CM positions and the Jacobians that map joint rates to CM and angular velocities. The base
// frame is the base CM frame; its motion (for floating and free-floating bases) enters the
// dynamics separately (generator/dynamics/mass_matrix).
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/symbolic/coordinates.hpp"
#include "generator/symbolic/rotation.hpp"  // rpy_rotation, skew, cross: used with the model

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn {

struct BodyKinematics {
  std::string name;
  GiNaC::ex mass;
  GiNaC::matrix rotation{3, 3};          // body frame -> base frame
  GiNaC::matrix origin{3, 1};            // body-frame origin, base frame
  GiNaC::matrix com{3, 1};               // CM, base frame
  GiNaC::matrix inertia{3, 3};           // about the CM, base-frame axes
  GiNaC::matrix linear_jacobian{3, 1};   // 3 x n: CM velocity per coordinate rate
  GiNaC::matrix angular_jacobian{3, 1};  // 3 x n: angular velocity per coordinate rate
  bool ignores_base_rotation = false;    // reduced-model rotors: spin n theta_m_dot only
};

struct KinematicModel {
  Geometry geometry = Geometry::spatial;
  BaseMode base_mode = BaseMode::fixed;
  std::vector<Coordinate> joints;      // joint coordinates q1..qN
  std::vector<Coordinate> motors;      // flexible joints: gear-output angles theta_m1..theta_mN
  std::vector<BodyKinematics> bodies;  // [0] = base, [k] = link k
  std::vector<BodyKinematics> rotors;  // flexible joints: rotor k drives joint k, sits on link k-1
  std::vector<GiNaC::matrix> joint_axes;     // unit axis of joint k, base frame
  std::vector<GiNaC::matrix> joint_origins;  // a point on joint k's axis, base frame
  GiNaC::matrix end_effector{3, 1};          // tip of the tip link (the last one), base frame
  GiNaC::matrix end_effector_jacobian{3, 1}; // 3 x N linear Jacobian of the tip (base at rest)
  // Kinematic tree (Featherstone's lambda): parents[k] is the link joint k is mounted on (-1:
  // the base); a serial chain has parents[k] = k - 1. Joint j moves body k iff j is k's ancestor.
  std::vector<int> parents;
  // Named end effectors of the description's end_effectors (empty without), base frame.
  struct Point {
    std::string name;
    int link = 0;
    GiNaC::matrix position{3, 1};
    GiNaC::matrix jacobian{3, 1};  // 3 x N, base at rest
  };
  std::vector<Point> end_effectors;
  GiNaC::ex total_mass;                      // base + links + rotors

  // Non-base coordinates in Jacobian column order: joints, then motors (paper 2 eq. 11a).
  std::vector<Coordinate> coordinates() const;
  // Is joint j on the path from the base to link k (j == k included)?
  bool supports(std::size_t j, std::size_t k) const;
  bool is_tree() const;
  // The branch of link k: its ancestor on the base (k itself for a link on the base).
  std::size_t branch_root(std::size_t k) const;
};

KinematicModel build_kinematics(const RobotDescription& robot);

}  // namespace recoverdyn
