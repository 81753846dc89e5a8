# PAL Robotics TALOS left arm (tests/data/urdf/talos_left_arm.urdf, fixed base, gravity), the
# force-torque sensor and tool links merged through fixed joints.
urdf: ../../data/urdf/talos_left_arm.urdf
robot: talos_left_arm
gravity: [0, 0, -9.81]
