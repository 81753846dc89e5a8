# Nanos & Papadopoulos (2015), Example 2 (Figs. 12-16): the end effector of the free-floating
# flexible-joint arm (Tables 1-2) follows the circle of centre (11.5, 6.5) m and radius 1.5 m
# (inertial frame, system CM at the origin) under the static feedback linearization (45) with the
# gains (50). theta0(0) = 0 (the paper's choice for dynamic-singularity avoidance). The desired joint
# rates come from the desired end-effector velocity through the generalized Jacobian and
# angular-momentum conservation (Fig. 11). The circle is travelled once in 100 s with a quintic
# angle profile (rest to rest), counter-clockwise from the circle's rightmost point (13, 6.5) m with the
# elbow bent negatively (q2 < 0). The paper does not give the start point; of the starts and elbows
# scanned (tests/flexible_runtime/measure_test.cpp, [.scan]) this one stays farthest from dynamic
# singularities (|sin| between the rows of the generalized Jacobian >= 0.57; starting at the lowest
# point with q2 > 0 meets one at t = 19.5 s). The initial link angles below are only the guess from
# which the end effector is put on the start point (start_on_path). Zero dynamics down to about
# -7e4 1/s: CVODE BDF (821 steps for 120 s; dopri5 needs 2.5 million, bench/README.md).
scenario: np2015_ex2_circle
description: Paper 2 Example 2 (Figs. 12-16) - feedback linearization (45), gains (50), end-effector circle
robot: ../np2015_flexible_planar.yaml
controller:
  law: feedback_linearization
  kp: 0.11
  kd: 0.7
  ki: 0.05
  reference:
    type: circle
    centre: [11.5, 6.5]
    radius: 1.5
    start_angle_deg: 0
    revolutions: 1
    duration: 100
    start_on_path: true
initial:
  theta0_deg: 0
  q1_deg: 54
  q2_deg: -52
duration: 120
output_period: 0.02
integrator:
  method: cvode_bdf
  abs_tol: 1e-7
  rel_tol: 1e-7
