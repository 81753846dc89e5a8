# Cross-arm failure recovery on robots/dual_arm_free_floating.yaml: the shoulder joint qa1 of
# arm A has failed (passive, tau = 0) and is driven to 20 deg by paper 1's recovery law (12)
# with the shoulder qb1 of the *other* arm sacrificed (joint j of eq. 9). The arms share no
# moving body, so h_qa1qb1 comes only from the spacecraft's reaction: the base eliminated by
# momentum conservation (eqs. A2-A4) gives h_qa1qb1 = -7.18 at zero angles (analyze: coupled,
# and qb1 is the sacrifice it ranks first for qa1). The other joints (z of eq. 11) are held at
# their initial angles. qa1 is not ignorable (dH/dqa1 != 0: recoverable_drift), so as z settles
# qb1 follows eq. (13), h_ij qdd_j + h_ijj qd_j^2 = 0, instead of coming to rest; the system's
# momentum stays zero throughout (started at rest).
scenario: dual_arm_cross_recovery
description: Dual-arm spacecraft - arm A's shoulder qa1 failed, driven to 20 deg through arm B's shoulder qb1 (law 12)
robot: ../dual_arm_free_floating.yaml
failed_joints: [qa1]
controller:
  law: recovery
  sacrificed: qb1      # joint j of eq. (9): z = (qa1, qa2, qa3, qb2, qb3)
  kp: 4                # 1/s^2: zdd = kp (z_des - z) - kd zd (critically damped, double pole at -2)
  kd: 4                # 1/s
  set_points: {qa1_deg: 20}
initial:
  qa1_deg: 0
  qa2_deg: 30
  qa3_deg: 30
  qb1_deg: 0
  qb2_deg: -30
  qb3_deg: -30
duration: 10
output_period: 0.01
integrator:
  method: dopri5
  abs_tol: 1e-11
  rel_tol: 1e-11
