# Papadopoulos & Dubowsky (1991), Figs. 6 and 7: the same motion as Fig. 4 with l2 = 0 (the CM of
# link 2 on joint 2's axis, e.g. by a counterweight). Then d_20 = d_21 = 0 (eqs. A4), H no longer
# depends on q2, q2 is ignorable, and the PD law (23) drives q2 to 0 with a stable response; link 2 only
# translates (its inertial orientation stays constant).
scenario: pd1991_fig6_stable
description: Paper 1 Fig. 6 - free-floating arm with l2 = 0, joint 2 failed, PD law (23); stable
robot: ../../../../robots/pd1991_free_floating_l2zero.yaml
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
duration: 20
output_period: 0.02
integrator:
  method: dopri5
  abs_tol: 1e-10
  rel_tol: 1e-10
