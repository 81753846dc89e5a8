# Baxter on a free-floating base (the torso and pedestal, merged with their URDF inertials, are
# the base): both arms couple through the base; mimic fingers held fixed (17 coordinates). Agrees
# with MuJoCo and DART to 2e-11 (100 states); not in the CI lists: its derivation takes ~50 s.
urdf: ../../data/urdf/baxter.urdf
robot: baxter_free_floating
mimic: fixed
base: {mode: free-floating}
