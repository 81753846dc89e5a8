robot: seed_dh_general_angles
geometry: spatial
dh_convention: modified
base: {mode: fixed}
links:
  - dh: {alpha: 0.3, d: 0.1, theta: {joint: q1, offset: 1.1}, r: 0.2}
    mass: 1
    com: [0.01, 0.02, 0.03]
    inertia: [0.1, 0.1, 0.1, 0, 0, 0]
  - dh: {alpha: 1.5707962267948966, d: 0.3, theta: {joint: q2, offset: pi/2}, r: 0}
    mass: 1
    com: [0, 0, 0.1]
    inertia: [0.01, 0.01, 0.01, 0, 0, 0]
  - dh: {alpha: pi/3, d: 0, theta: q3, r: 0.05}
    mass: 0.5
    com: [0, 0.02, 0]
    inertia: [0.01, 0.01, 0.01, 0, 0, 0]
