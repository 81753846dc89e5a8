# Nanos & Papadopoulos (2015), Example 1 (Figs. 6-8): the planar flexible-joint arm of Tables 1-2 on
# its free-floating spacecraft, driven from (q1, q2) = (0, 30) deg to (100, 60) deg in t_f = 100 s
# (quintic, zero end velocities and accelerations) by the motor-side PID (34) with the paper's gains
# (40). theta0(0) = 0; the final attitude follows from angular-momentum conservation. The motor angles
# start undeflected (theta_m = q). The closed loop is stiff (the motor PID's damping on the reflected
# rotor inertia n^2 I_m = 0.05 kg m^2 puts a pole near -n^2 Kd / (n^2 I_m) ~ -1.7e5 1/s): CVODE BDF
# (341 steps for 100 s; dopri5 needs 5.1 million, bench/README.md "Stiff integration").
scenario: np2015_ex1_pid
description: Paper 2 Example 1 (Figs. 6-8) - motor PID (34), gains (40), free-floating spacecraft
robot: ../np2015_flexible_planar.yaml
controller:
  law: motor_pid
  kp: [26.4, 5.5]
  kd: [167.9, 34.9]
  ki: [1.2, 0.25]
  reference: {type: quintic, goal_deg: {q1: 100, q2: 60}, duration: 100}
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
