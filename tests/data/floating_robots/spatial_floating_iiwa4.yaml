# Test robot (not from a paper): the first four links of the iiwa-like arm (peer reference R3)
# on a floating 6-dof spacecraft base whose motion stays in the model as the base body twist
# (quasi-velocities vx0, vy0, vz0, wx0, wy0, wz0 in the base frame, Euler-Poincare terms in the
# bias). A fifth, prismatic link sliding along [0, 0.6, 0.8] exercises the prismatic path.
# Five links keep the symbolic model small enough for fast exact checks.
robot: spatial_floating_iiwa4
description: four-link iiwa-like arm on a floating 6-dof spacecraft (body-twist base coordinates)
geometry: spatial
base:
  mode: floating
  mass: 500.0
  inertia: [100, 90, 80, 1, 2, 3]
mount: {xyz: [0.1, 0, 0.55], rpy: [0, 0.3, 0]}
links:
  - name: link1
    joint: {name: q1, type: revolute, xyz: [0, 0, 0.1575],  rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 5.76
    com: [0, -0.03, 0.12]
    inertia: [0.0333, 0.033,  0.0123,  0.0002,  0.0001, -0.0008]
  - name: link2
    joint: {name: q2, type: revolute, xyz: [0, 0, 0.2025],  rpy: [1.5707963267948966, 0, 3.141592653589793], axis: [0, 0, 1]}
    mass: 6.35
    com: [0.0003, 0.059, 0.042]
    inertia: [0.0305, 0.0304, 0.011,   0.0001, -0.0001,  0.0007]
  - name: link3
    joint: {name: q3, type: revolute, xyz: [0, 0.2045, 0],  rpy: [1.5707963267948966, 0, 3.141592653589793], axis: [0, 0, 1]}
    mass: 3.5
    com: [0, 0.03, 0.13]
    inertia: [0.025,  0.0238, 0.0076, -0.0001,  0.0002, -0.0006]
  - name: link4
    joint: {name: q4, type: revolute, xyz: [0, 0, 0.2155],  rpy: [1.5707963267948966, 0, 0], axis: [0, 0, 1]}
    mass: 3.5
    com: [0, 0.067, 0.034]
    inertia: [0.017,  0.0164, 0.006,   0.0001,  0.0001,  0.0004]
  - name: slider
    joint: {name: q5, type: prismatic, xyz: [0, 0.1845, 0], rpy: [0, 0, 0.25], axis: [0, 0.6, 0.8]}
    mass: 0.8
    com: [0.01, 0.0, 0.05]
    inertia: [0.002, 0.003, 0.0025, 0.0001, 0, 0.0002]
