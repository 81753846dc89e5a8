# The Kinova Gen3 on a free-floating base (its base_link inertial): general angles on every joint origin.
urdf: ../../data/urdf/kinova_gen3.urdf
robot: kinova_gen3_free_floating
base: {mode: free-floating}
