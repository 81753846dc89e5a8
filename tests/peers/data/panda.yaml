# Franka Emika Panda (tests/data/urdf/panda.urdf, fixed base, gravity): its hand is fixed at yaw
# -pi/4 and merged into link 7; the one finger kept is a prismatic joint.
urdf: ../../data/urdf/panda.urdf
robot: panda
gravity: [0, 0, -9.81]
