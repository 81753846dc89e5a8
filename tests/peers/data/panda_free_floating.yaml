# The Panda of panda.yaml on a free-floating base: panda_link0 (with its URDF inertial) is the base.
urdf: ../../data/urdf/panda.urdf
robot: panda_free_floating
base: {mode: free-floating}
