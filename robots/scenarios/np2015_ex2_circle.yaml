# Nanos & Papadopoulos (2015), Example 2 (Figs. 12-16): the end effector of the free-floating
# flexible-joint arm (Tables 1-2) follows the circle of centre (11.5, 6.5) m and radius 1.5 m
# (inertial frame, system CM at the origin) under the static feedback linearization (45) with the
# gains (50). theta0(0) = 0 (the paper's choice for dynamic-singularity avoidance). The desired joint
# rates come from the desired end-effector velocity through the generalized Jacobian and
# angular-momentum conservation (Fig. 11). The circle is travelled once in 100 s with a quintic
# angle profile (rest to rest); the start is the circle's lowest point, and the initial link angles
# below are only the guess from which the end effector is put there (start_on_path). Zero dynamics
# down to about -2e5 1/s: rosenbrock4.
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
    start_angle_deg: -90
    revolutions: 1
    duration: 100
    start_on_path: true
initial:
  theta0_deg: 0
  q1_deg: 30
  q2_deg: 30
duration: 120
output_period: 0.02
integrator:
  method: rosenbrock4
  abs_tol: 1e-7
  rel_tol: 1e-7
