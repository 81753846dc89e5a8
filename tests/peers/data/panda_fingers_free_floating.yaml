# The Panda of panda_fingers.yaml on a free-floating base: panda_link0 (with its URDF inertial) is
# the base, both fingers independent coordinates.
urdf: ../../data/urdf/panda_fingers.urdf
robot: panda_fingers_free_floating
mimic: independent
base: {mode: free-floating}
