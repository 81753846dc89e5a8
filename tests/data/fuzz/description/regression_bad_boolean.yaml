robot: x
geometry: spatial
base: {mode: fixed}
links:
  - {mass: 1, com: [0,0,0], inertia: [1,1,1,0,0,0], actuated: maybe}
