# The Universal Robots UR5 (robots/ur5.yaml: the arm of robots/ur5.urdf as a standard DH table,
# the same model - tests/inputs) with its shoulder pan joint q1 failed (tau_1 = 0), driven to
# -20 deg through dynamic coupling by the recovery law (12) with the elbow q3 sacrificed.
# `recoverdyn analyze robots/ur5.yaml` (or robots/ur5.urdf): q1 is coupled to every other joint,
# and ignorable - its axis is the base's vertical symmetry axis, gravity acts along it, so neither
# H nor the potential depends on q1 - hence recoverable_stable (eq. 16); it recommends q3 (the
# coupling h13 that vanishes least over the workspace). Gravity is compensated by the law (C~
# includes g). z = (q1, q2, q4, q5, q6): q1 goes to its set point, the others hold their initial
# angles; q1's momentum h11 qd1 + ... + h16 qd6 stays 0, so the elbow turns to give q1 its motion
# and comes to rest with it.
scenario: ur5_failure
description: UR5, shoulder pan joint failed, driven to -20 deg by the recovery law (12) through the elbow
robot: ../ur5.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q3
  kp: 4
  kd: 4
  set_points: {q1_deg: -20}
initial:
  q1_deg: 0
  q2_deg: -90
  q3_deg: 30
  q4_deg: -90
  q5_deg: -90
  q6_deg: 0
duration: 10
output_period: 0.02
integrator:
  method: dopri5
  abs_tol: 1e-10
  rel_tol: 1e-10
