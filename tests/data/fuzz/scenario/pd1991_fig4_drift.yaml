# Papadopoulos & Dubowsky (1991), Figs. 4 and 5: the free-floating two-link arm of Fig. 3
# (Table I) with joint 2 failed (tau_2 = 0). The PD law of eq. (23), exactly as printed, drives
# joint 1 from joint 2's error: tau_1 = Kp (q2_des - q2) - Kd q2_dot, Kp = 50 Nm/rad,
# Kd = 45 Nms/rad, q2_des = 0 (maximum reach). Because q2 is not ignorable (H depends on q2,
# eqs. A2-A4 with l2 != 0), q2 approaches its set point while q1 keeps drifting (eq. 16).
scenario: pd1991_fig4_drift
description: Paper 1 Fig. 4 - free-floating arm, joint 2 failed, PD law (23); q1 drifts
robot: ../../../../robots/pd1991_free_floating.yaml
failed_joints: [q2]
controller:
  law: pd
  terms:
    # sign -1: see docs/scenario_format.md - in our counter-clockwise angle convention
    # (H^-1)_21 < 0 here, and eq. (23) with the printed sign is positive feedback and diverges.
    - {torque: q1, error: q2, kp: 50, kd: 45, set_point_deg: 0, sign: -1}
initial:
  theta0_deg: 39.6
  q1_deg: -134.2
  q2_deg: 134.4
  # at rest: all rates 0
duration: 20
output_period: 0.02
integrator:
  method: dopri5
  abs_tol: 1e-10
  rel_tol: 1e-10
