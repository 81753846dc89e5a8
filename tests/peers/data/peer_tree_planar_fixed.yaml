# A kinematic tree for the peer cross-validation: the robot of tests/dynamics/tree_robots.hpp
# (the tree dynamics tests compare it with the independent reference), here for MuJoCo and DART.
robot: peer_tree_planar_fixed
geometry: planar
gravity: [0, -9.81]
base:
  mode: fixed
  r0: 0.45
links:
  - {name: a1, joint: qa1, l: 0.5, r: 0.4, m: 4, I: 0.33}
  - {name: a2, joint: qa2, l: 0.45, r: 0.3, m: 3, I: 0.25}
  - {name: a3, joint: qa3, l: 0.3, r: 0.2, m: 2, I: 0.12}
  - {name: f1, joint: {name: qf1, type: prismatic, axis: [0.6, 0.8]}, parent: a2, l: 0.1, r: 0.05, m: 0.5, I: 0.01}
  - {name: f2, joint: qf2, parent: a2, l: 0.12, r: 0.05, m: 0.4, I: 0.008}
  - {name: b1, joint: qb1, parent: base, mount: {r0: 0.6, angle: 2.5}, l: 0.4, r: 0.4, m: 3.5, I: 0.3}
  - {name: b2, joint: qb2, l: 0.35, r: 0.3, m: 2.5, I: 0.2}
end_effectors:
  arm_a: {link: a3}
  finger: {link: f1, xyz: [0.1, 0.02]}
  arm_b: {link: b2}
