# The iiwa-like 7R arm on its free-floating 500 kg spacecraft (robots/iiwa7_free_floating.yaml)
# with joint 1 failed. Joint 1 is coupled to joint 3 (h13 != 0 while q2 keeps axes 1 and 3 close
# to parallel), and the spacecraft is axisymmetric about joint 1's axis, which passes through
# its CM, so H*(q) does not depend on q1: q1 is ignorable and the recovery law (12) is stable
# (eq. 16). z = all joints but the sacrificed joint 3; q1 is driven to its stow angle and the
# other joints of z hold their initial angles. The spacecraft attitude is integrated as a unit
# quaternion (base_qw .. base_qz in the output).
scenario: iiwa7_failure
description: iiwa7 on a free-floating spacecraft, joint 1 failed, driven to stow by the recovery law (12) with joint 3
robot: ../../../../robots/iiwa7_free_floating.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q3
  kp: 4
  kd: 4
  set_points: {q1_deg: 30}
initial:
  q1_deg: 0
  q2_deg: 20
  q3_deg: 0
  q4_deg: -60
  q5_deg: 0
  q6_deg: 40
  q7_deg: 0
  base_rpy_deg: [0, 0, 0]
duration: 8
output_period: 0.02
integrator:
  method: dopri5
  abs_tol: 1e-10
  rel_tol: 1e-10
