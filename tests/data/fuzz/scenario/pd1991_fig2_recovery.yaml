# Papadopoulos & Dubowsky (1991), Fig. 2 and eqs. (17)-(22): two links on an inertially fixed
# spacecraft, joint 1 failed (tau_1 = 0). The failure-recovery law (12), in its 1-DOF form (20)
# with H~ = -(h11 h22 - h12^2) / h12 (eq. 19), drives q1 to its set point with joint 2 alone.
# q1 is ignorable (eqs. A1 depend on q2 only), so h11 q1_dot + h12 q2_dot = 0 for all time
# (eq. 22, started at rest) and q2_dot -> 0 as q1_dot -> 0: the response is stable.
# The set point keeps q2 inside the range where h12 = 1 + 1.5 cos(q2) stays away from 0.
scenario: pd1991_fig2_recovery
description: Paper 1 Fig. 2 - fixed spacecraft, joint 1 failed, recovery law (20) drives q1 to 20 deg
robot: ../../../../robots/pd1991_fixed_2link.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q2       # joint j of eq. (9): z = (q1)
  kp: 4                # 1/s^2: q1dd = kp (q1_des - q1) - kd q1_dot (critically damped)
  kd: 4                # 1/s
  set_points: {q1_deg: 20}
initial:
  q1_deg: 0
  q2_deg: 30
duration: 10
output_period: 0.01
integrator:
  method: dopri5
  abs_tol: 1e-11
  rel_tol: 1e-11
