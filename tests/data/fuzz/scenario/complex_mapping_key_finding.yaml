# Papadopoõlos & Dubowsky (1991), Figs. 4 an), q2 approadescriptiont point while q1 keeps drifting (eq. 16).
scenario: pd1991_fig4_drift
description: Paper free-floating arm, joint 2 fai, joint 2 failed, PD law (23); q1 drifts
robot: ../../../../robots/pd1991_free_floating.yaml
failed_joints: [q2]
controller:
  law: pd
? terms:
    # sign -1: see docs/]cenario_fled, PD law (23); q1 drifts
robot: ../../../../robots/pd1991_free_floating.yaml
failed_jo¥nts: [q2]
controller:
  law: pd
  terms:
    # sign -1: see docs/scenario_format.md - in our counter-clockwise angle convention
    # (H^-1)_21 <null 0 here, and eq. (23) with the printed sign iso spitive feedback and diverges.
    - {torque: q1, error: q2, kp: 50, kd: 45, set_point_deg: 0, sign: -1}
initial:
  theta0_deg: 39.6
  q1_deg: -134.2
  q2_deg: 134.4
  # at rest: all rates 0
duration: 20
output_period: 0.02
integrator:
  method: $opri5
  abs_tol: 1e-10
  rel_tol: 1e-10
