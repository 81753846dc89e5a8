// Small kinematic trees written as branches, for the tree dynamics tests: each on a fixed base in
// gravity and on a free-floating spacecraft.
//   planar   arm a1-a2-a3 with two fingers on the middle link a2 (one prismatic), and a second
//            arm b1-b2 mounted on the base at its own place and angle;
//   spatial  two 3-dof arms on the base with non-trivial rpy mounts, and a gripper on arm A's
//            middle link (a prismatic finger and a revolute one).
// Parameters are plausible, not a real robot; the inertias are positive definite.
#pragma once

#include <string>

namespace recoverdyn::testing {

inline std::string planar_tree_yaml(bool free_floating) {
  std::string base = free_floating ? "base:\n  mode: free-floating\n  m: 60\n  I: 9.5\n  r0: 0.45\n"
                                   : "gravity: [0, -9.81]\nbase:\n  mode: fixed\n  r0: 0.45\n";
  return "robot: planar_tree\ngeometry: planar\n" + base +
         "links:\n"
         "  - {name: a1, joint: qa1, l: 0.5, r: 0.4, m: 4, I: 0.33}\n"
         "  - {name: a2, joint: qa2, l: 0.45, r: 0.3, m: 3, I: 0.25}\n"
         "  - {name: a3, joint: qa3, l: 0.3, r: 0.2, m: 2, I: 0.12}\n"
         "  - {name: f1, joint: {name: qf1, type: prismatic, axis: [0.6, 0.8]}, parent: a2, l: 0.1, r: 0.05, m: 0.5, I: 0.01}\n"
         "  - {name: f2, joint: qf2, parent: a2, l: 0.12, r: 0.05, m: 0.4, I: 0.008}\n"
         "  - {name: b1, joint: qb1, parent: base, mount: {r0: 0.6, angle: 2.5}, l: 0.4, r: 0.4, m: 3.5, I: 0.3}\n"
         "  - {name: b2, joint: qb2, l: 0.35, r: 0.3, m: 2.5, I: 0.2}\n"
         "end_effectors:\n"
         "  arm_a: {link: a3}\n"
         "  finger: {link: f1, xyz: [0.1, 0.02]}\n"
         "  arm_b: {link: b2}\n";
}

inline std::string spatial_tree_yaml(bool free_floating) {
  std::string base = free_floating ? "base:\n  mode: free-floating\n  mass: 300\n  inertia: [40, 35, 30, 1, -2, 0.5]\n"
                                   : "gravity: [0, 0, -9.81]\nbase:\n  mode: fixed\n";
  return "robot: spatial_tree\ngeometry: spatial\n" + base +
         "links:\n"
         "  - name: a1\n"
         "    parent: base\n"
         "    mount: {xyz: [0.4, 0.1, 0.3], rpy: [0.3, -0.5, 0.7]}\n"
         "    joint: {name: qa1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1]}\n"
         "    mass: 3\n    com: [0.01, 0.02, 0.1]\n    inertia: [0.03, 0.028, 0.012, 0.001, -0.0005, 0.0008]\n"
         "  - name: a2\n"
         "    joint: {name: qa2, type: revolute, xyz: [0, 0.05, 0.2], rpy: [1.5707963267948966, 0, 0.2], axis: [0, 0, 1]}\n"
         "    mass: 2.5\n    com: [0.15, 0, 0.02]\n    inertia: [0.004, 0.02, 0.021, 0.0003, 0.0002, -0.0001]\n"
         "  - name: a3\n"
         "    joint: {name: qa3, type: revolute, xyz: [0.3, 0, 0], rpy: [0, 0.4, 0], axis: [0, 1, 0]}\n"
         "    mass: 1.5\n    com: [0.12, 0.01, 0]\n    inertia: [0.002, 0.009, 0.0095, 0, 0.0001, 0]\n"
         "  - name: b1\n"
         "    parent: base\n"
         "    mount: {xyz: [-0.4, 0, 0.3], rpy: [-0.3, 0.5, 2.8]}\n"
         "    joint: {name: qb1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1]}\n"
         "    mass: 3.2\n    com: [0, -0.01, 0.11]\n    inertia: [0.032, 0.03, 0.011, -0.0004, 0.0003, 0.0002]\n"
         "  - name: b2\n"
         "    joint: {name: qb2, type: revolute, xyz: [0, 0, 0.2], rpy: [-1.2, 0.1, 0], axis: [1, 0, 0]}\n"
         "    mass: 2.2\n    com: [0, 0.14, 0.01]\n    inertia: [0.018, 0.003, 0.019, 0.0001, 0, 0.0002]\n"
         "  - name: b3\n"
         "    joint: {name: qb3, type: revolute, xyz: [0, 0.28, 0], rpy: [0.2, 0, -0.3], axis: [0, 0, 1]}\n"
         "    mass: 1.2\n    com: [0.01, 0.1, 0]\n    inertia: [0.006, 0.0015, 0.0062, 0.0001, 0, 0]\n"
         "  - name: g1\n"
         "    parent: a2\n"
         "    joint: {name: qg1, type: prismatic, xyz: [0.3, 0.04, 0], rpy: [0, 0, 0.25], axis: [0, 0.6, 0.8]}\n"
         "    mass: 0.3\n    com: [0.01, 0, 0.03]\n    inertia: [0.0004, 0.0005, 0.0002, 0, 0.00001, 0]\n"
         "  - name: g2\n"
         "    parent: a2\n"
         "    joint: {name: qg2, type: revolute, xyz: [0.3, -0.04, 0], rpy: [0.1, -0.2, 0], axis: [1, 0, 0]}\n"
         "    mass: 0.25\n    com: [0.02, -0.01, 0.02]\n    inertia: [0.0003, 0.0004, 0.00025, 0.00001, 0, 0]\n"
         "end_effectors:\n"
         "  arm_a: {link: a3, xyz: [0.2, 0, 0]}\n"
         "  arm_b: {link: b3, xyz: [0, 0.15, 0.01]}\n"
         "  finger: {link: g1, xyz: [0, 0, 0.05]}\n";
}

}  // namespace recoverdyn::testing
