# Unitree Z1 (tests/data/urdf/unitree_z1.urdf, fixed base at link00, gravity): the gripper stator
# is merged through a fixed joint; products of inertia on every link.
urdf: ../../data/urdf/unitree_z1.urdf
robot: unitree_z1
base_link: link00
gravity: [0, 0, -9.81]
