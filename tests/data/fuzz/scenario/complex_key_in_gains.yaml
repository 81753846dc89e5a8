# Fuzz finding (scenario reader), as complex_mapping_key.yaml, in per-coordinate gains.
scenario: complex_key_in_gains
robot: ../../../../robots/pd1991_fixed_2link.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q2
  kp: {? [q1] : 4}
  kd: 4
duration: 10
output_period: 0.01
