# Fuzz finding (scenario reader), as complex_mapping_key.yaml, in a nested mapping read without
# check_keys (set_points; likewise initial:, goal:, per-coordinate gains).
scenario: complex_key_in_set_points
robot: ../../../../robots/pd1991_fixed_2link.yaml
failed_joints: [q1]
controller:
  law: recovery
  sacrificed: q2
  kp: 4
  kd: 4
  set_points: {? {q1_deg: 1} : 20}
duration: 10
output_period: 0.01
