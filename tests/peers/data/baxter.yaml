# Baxter (tests/data/urdf/baxter.urdf, fixed base, gravity): head pan and two 7-dof arms on the
# torso, each gripper's mimic finger held fixed at its offset (17 coordinates). Agrees with MuJoCo
# and DART to 5e-12 (100 states); not in the CI lists: its derivation (with Christoffel symbols) takes tens of seconds.
urdf: ../../data/urdf/baxter.urdf
robot: baxter
mimic: fixed
gravity: [0, 0, -9.81]
