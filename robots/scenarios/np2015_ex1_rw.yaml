# Nanos & Papadopoulos (2015), Example 1 with reaction-wheel attitude control (Fig. 9): the same motion
# and motor PID (34), (40) as np2015_ex1_pid.yaml, the spacecraft attitude now held at theta0_d = 0 by
# the reaction-wheel PID (41b) with the paper's gains kp = 7.3e3, kd = 4.7e3, ki = 3.3e3 (poles
# (s + 5)(s + 1)^2 of (41c) with I0 = 666.7 kg m^2). Robot in the attitude-controlled mode of eq. (27).
scenario: np2015_ex1_rw
description: Paper 2 Example 1 with reaction wheel (Fig. 9) - motor PID (34) + attitude PID (41b)
robot: ../np2015_flexible_planar_rw.yaml
controller:
  law: motor_pid
  kp: [26.4, 5.5]
  kd: [167.9, 34.9]
  ki: [1.2, 0.25]
  reference: {type: quintic, goal_deg: {q1: 100, q2: 60}, duration: 100}
  reaction_wheel: {kp: 7.3e3, kd: 4.7e3, ki: 3.3e3, set_point_deg: 0}
initial:
  theta0_deg: 0
  q1_deg: 0
  q2_deg: 30
duration: 150
output_period: 0.01
integrator:
  method: cvode_bdf
  abs_tol: 1e-9
  rel_tol: 1e-9
