# The UR5 of robots/ur5.urdf on a free-floating spacecraft: an overlay completes the URDF
# (docs/description_format.md, "URDF and overlays"). The base link becomes the spacecraft;
# its mass and inertia replace the URDF's 4 kg base link (the base CM stays at the URDF
# inertial origin, 0.025 m below joint 1). Joint 3 (elbow) is the failed, passive joint of the
# failure-recovery analysis; its lateral CM offset is a design symbol d3 (default 0, as in the
# URDF). Values are plausible, not from a real mission.
urdf: ur5.urdf
robot: ur5_free_floating
description: UR5 (URDF) on a free-floating 200 kg spacecraft, elbow joint failed
base:
  mode: free-floating
  mass: 200
  inertia: [20, 20, 30, 0, 0, 0]
failed_joints: [elbow_joint]
symbols:
  forearm_link.com[1]: {symbol: d3, value: 0}
