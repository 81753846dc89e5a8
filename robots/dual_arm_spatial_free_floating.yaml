# Two spatial 6-dof arms of the UR5 geometry on one free-floating spacecraft, mounted at opposite
# faces (+x and -x) of the spacecraft body, each arm's shoulder axis along the outward normal
# of its face. The spatial counterpart of robots/dual_arm_free_floating.yaml: with the base
# eliminated by momentum conservation (paper 1 eqs. A2-A4, both branches), a joint of arm A
# couples with the joints of arm B through the spacecraft's reaction.
#
# Arms: each is robots/ur5.urdf (UR's published DH lengths, masses and CMs; solid-cylinder
# inertia estimates, see robots/ur5.yaml), written in its URDF link frames: every link frame sits
# on its joint axis, and the CM inertias, diagonal in the DH frames (the URDF inertial origins
# turn by Rx(+-pi/2) for the shoulder and the first two wrist links), are rotated into the link
# frames (diag(a, b, c) -> diag(a, c, b) under a quarter turn about x). The UR5's 4 kg base
# link is counted in the spacecraft's mass. The end effector of each arm is its tool flange
# (DH frame 6, 0.0823 m along the last joint axis).
#
# Spacecraft: plausible values, not a real mission: a 500 kg uniform box of 1.5 m (x) by 1.2 m
# (y) by 1.0 m (z) about its CM, I = m (b^2 + c^2) / 12 etc.: Ixx = 101.67, Iyy = 135.42,
# Izz = 153.75 kg m^2. The arms are mounted at the centres of the +x and -x faces (0.75 m from
# the CM): arm A's base frame is the spacecraft frame turned by Ry(pi/2) (its z, the shoulder
# axis, along +x), arm B's by Ry(-pi/2) (along -x).
robot: dual_arm_spatial_free_floating
description: Two UR5-geometry 6-dof arms on a free-floating 500 kg spacecraft, mounted at opposite faces
geometry: spatial
base:
  mode: free-floating
  mass: 500
  inertia: [101.67, 135.42, 153.75, 0, 0, 0]
links:
  # arm A, on the +x face
  - name: a_shoulder
    parent: base
    mount: {xyz: [0.75, 0, 0], rpy: [0, pi/2, 0]}
    joint: {name: qa1, type: revolute, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 3.7
    com: [0, -0.00193, 0.063549]
    inertia: [0.0102675, 0.0102675, 0.00666, 0, 0, 0]
  - name: a_upper_arm
    joint: {name: qa2, type: revolute, xyz: [0, 0, 0.089159], rpy: [pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 8.393
    com: [-0.2125, 0, 0.11336]
    inertia: [0.0151074, 0.133886, 0.133886, 0, 0, 0]
  - name: a_forearm
    joint: {name: qa3, type: revolute, xyz: [-0.425, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 2.33
    com: [-0.24225, 0, 0.0265]
    inertia: [0.004194, 0.0319715, 0.0319715, 0, 0, 0]
  - name: a_wrist_1
    joint: {name: qa4, type: revolute, xyz: [-0.39225, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 1.219
    com: [0, -0.01634, 0.10735]
    inertia: [0.0025599, 0.0021942, 0.0025599, 0, 0, 0]
  - name: a_wrist_2
    joint: {name: qa5, type: revolute, xyz: [0, 0, 0.10915], rpy: [pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 1.219
    com: [0, 0.01634, 0.09285]
    inertia: [0.0025599, 0.0021942, 0.0025599, 0, 0, 0]
  - name: a_wrist_3
    joint: {name: qa6, type: revolute, xyz: [0, 0, 0.09465], rpy: [-pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 0.1879
    com: [0, 0, 0.081141]
    inertia: [0.0000846959, 0.0000846959, 0.000132117, 0, 0, 0]
  # arm B, on the -x face: the same arm
  - name: b_shoulder
    parent: base
    mount: {xyz: [-0.75, 0, 0], rpy: [0, -pi/2, 0]}
    joint: {name: qb1, type: revolute, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 3.7
    com: [0, -0.00193, 0.063549]
    inertia: [0.0102675, 0.0102675, 0.00666, 0, 0, 0]
  - name: b_upper_arm
    joint: {name: qb2, type: revolute, xyz: [0, 0, 0.089159], rpy: [pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 8.393
    com: [-0.2125, 0, 0.11336]
    inertia: [0.0151074, 0.133886, 0.133886, 0, 0, 0]
  - name: b_forearm
    joint: {name: qb3, type: revolute, xyz: [-0.425, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 2.33
    com: [-0.24225, 0, 0.0265]
    inertia: [0.004194, 0.0319715, 0.0319715, 0, 0, 0]
  - name: b_wrist_1
    joint: {name: qb4, type: revolute, xyz: [-0.39225, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 1.219
    com: [0, -0.01634, 0.10735]
    inertia: [0.0025599, 0.0021942, 0.0025599, 0, 0, 0]
  - name: b_wrist_2
    joint: {name: qb5, type: revolute, xyz: [0, 0, 0.10915], rpy: [pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 1.219
    com: [0, 0.01634, 0.09285]
    inertia: [0.0025599, 0.0021942, 0.0025599, 0, 0, 0]
  - name: b_wrist_3
    joint: {name: qb6, type: revolute, xyz: [0, 0, 0.09465], rpy: [-pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 0.1879
    com: [0, 0, 0.081141]
    inertia: [0.0000846959, 0.0000846959, 0.000132117, 0, 0, 0]
end_effectors:
  arm_a: {link: a_wrist_3, xyz: [0, 0, 0.0823]}
  arm_b: {link: b_wrist_3, xyz: [0, 0, 0.0823]}
