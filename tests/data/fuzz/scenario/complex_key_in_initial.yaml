# Fuzz finding (scenario reader), as complex_mapping_key.yaml, in initial:.
scenario: complex_key_in_initial
robot: ../../../../robots/pd1991_fixed_2link.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q2
  kp: 4
  kd: 4
initial:
  ? [q1]
  : 0
duration: 10
output_period: 0.01
