# A kinematic tree for the peer cross-validation: the robot of tests/dynamics/tree_robots.hpp
# (the tree dynamics tests compare it with the independent reference), here for MuJoCo and DART.
robot: peer_tree_spatial_free_floating
geometry: spatial
base:
  mode: free-floating
  mass: 300
  inertia: [40, 35, 30, 1, -2, 0.5]
links:
  - name: a1
    parent: base
    mount: {xyz: [0.4, 0.1, 0.3], rpy: [0.3, -0.5, 0.7]}
    joint: {name: qa1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 3
    com: [0.01, 0.02, 0.1]
    inertia: [0.03, 0.028, 0.012, 0.001, -0.0005, 0.0008]
  - name: a2
    joint: {name: qa2, type: revolute, xyz: [0, 0.05, 0.2], rpy: [1.5707963267948966, 0, 0.2], axis: [0, 0, 1]}
    mass: 2.5
    com: [0.15, 0, 0.02]
    inertia: [0.004, 0.02, 0.021, 0.0003, 0.0002, -0.0001]
  - name: a3
    joint: {name: qa3, type: revolute, xyz: [0.3, 0, 0], rpy: [0, 0.4, 0], axis: [0, 1, 0]}
    mass: 1.5
    com: [0.12, 0.01, 0]
    inertia: [0.002, 0.009, 0.0095, 0, 0.0001, 0]
  - name: b1
    parent: base
    mount: {xyz: [-0.4, 0, 0.3], rpy: [-0.3, 0.5, 2.8]}
    joint: {name: qb1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 3.2
    com: [0, -0.01, 0.11]
    inertia: [0.032, 0.03, 0.011, -0.0004, 0.0003, 0.0002]
  - name: b2
    joint: {name: qb2, type: revolute, xyz: [0, 0, 0.2], rpy: [-1.2, 0.1, 0], axis: [1, 0, 0]}
    mass: 2.2
    com: [0, 0.14, 0.01]
    inertia: [0.018, 0.003, 0.019, 0.0001, 0, 0.0002]
  - name: b3
    joint: {name: qb3, type: revolute, xyz: [0, 0.28, 0], rpy: [0.2, 0, -0.3], axis: [0, 0, 1]}
    mass: 1.2
    com: [0.01, 0.1, 0]
    inertia: [0.006, 0.0015, 0.0062, 0.0001, 0, 0]
  - name: g1
    parent: a2
    joint: {name: qg1, type: prismatic, xyz: [0.3, 0.04, 0], rpy: [0, 0, 0.25], axis: [0, 0.6, 0.8]}
    mass: 0.3
    com: [0.01, 0, 0.03]
    inertia: [0.0004, 0.0005, 0.0002, 0, 0.00001, 0]
  - name: g2
    parent: a2
    joint: {name: qg2, type: revolute, xyz: [0.3, -0.04, 0], rpy: [0.1, -0.2, 0], axis: [1, 0, 0]}
    mass: 0.25
    com: [0.02, -0.01, 0.02]
    inertia: [0.0003, 0.0004, 0.00025, 0.00001, 0, 0]
end_effectors:
  arm_a: {link: a3, xyz: [0.2, 0, 0]}
  arm_b: {link: b3, xyz: [0, 0.15, 0.01]}
  finger: {link: g1, xyz: [0, 0, 0.05]}
