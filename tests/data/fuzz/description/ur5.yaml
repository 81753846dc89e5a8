# Universal Robots UR5 on a fixed base, as a standard Denavit-Hartenberg table.
# Kinematics and link masses / CM positions: Universal Robots' published "DH parameters for
# calculations of kinematics and dynamics" (UR5): a = [0, -0.425, -0.39225, 0, 0, 0],
# d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823], alpha = [pi/2, 0, 0, pi/2, -pi/2, 0],
# masses [3.7, 8.393, 2.33, 1.219, 1.219, 0.1879], CMs in the DH frames. UR does not publish
# inertia tensors: these are uniform solid-cylinder estimates (radius 0.06 m; links 2 and 3 as
# long as a2 and a3, the wrist links 0.12 m, the flange r = 0.0375 m, 0.0345 m), in the DH frames.
# Standard DH: T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); inertial data and the
# end effector (default: the origin of frame 6, the tool flange) are written in frame i.
# robots/ur5.urdf is the same robot as a URDF file (tests/inputs checks they agree).
robot: ur5
description: Universal Robots UR5 (published DH, masses and CMs; cylinder inertia estimates)
geometry: spatial
dh_convention: standard
gravity: [0, 0, -9.81]
base:
  mode: fixed
links:
  - name: shoulder_link
    dh: {theta: q1, d: 0.089159, a: 0, alpha: pi/2}
    mass: 3.7
    com: [0, -0.02561, 0.00193]
    inertia: [0.0102675, 0.00666, 0.0102675, 0, 0, 0]
  - name: upper_arm_link
    dh: {theta: q2, d: 0, a: -0.425, alpha: 0}
    mass: 8.393
    com: [0.2125, 0, 0.11336]
    inertia: [0.0151074, 0.133886, 0.133886, 0, 0, 0]
  - name: forearm_link
    dh: {theta: q3, d: 0, a: -0.39225, alpha: 0}
    mass: 2.33
    com: [0.15, 0, 0.0265]
    inertia: [0.004194, 0.0319715, 0.0319715, 0, 0, 0]
  - name: wrist_1_link
    dh: {theta: q4, d: 0.10915, a: 0, alpha: pi/2}
    mass: 1.219
    com: [0, -0.0018, 0.01634]
    inertia: [0.0025599, 0.0025599, 0.0021942, 0, 0, 0]
  - name: wrist_2_link
    dh: {theta: q5, d: 0.09465, a: 0, alpha: -pi/2}
    mass: 1.219
    com: [0, 0.0018, 0.01634]
    inertia: [0.0025599, 0.0025599, 0.0021942, 0, 0, 0]
  - name: wrist_3_link
    dh: {theta: q6, d: 0.0823, a: 0, alpha: 0}
    mass: 0.1879
    com: [0, 0, -0.001159]
    inertia: [0.0000846959, 0.0000846959, 0.000132117, 0, 0, 0]
