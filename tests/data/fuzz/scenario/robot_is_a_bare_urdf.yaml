# A scenario naming a URDF directly (docs/scenario_format.md, "The robot"): the fuzzer's lookup
# has no kernels for it, so it is a clean error at the robot line.
scenario: bare_urdf
robot: ../urdf/merge_fixed.urdf
controller: {law: none}
duration: 1
output_period: 0.1
