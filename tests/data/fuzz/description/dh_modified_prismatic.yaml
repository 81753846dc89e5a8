robot: seed_dh
geometry: spatial
dh_convention: modified
gravity: {direction: [0, 0, -1], magnitude: {symbol: G3, value: 9.81}}
base: {mode: fixed}
links:
  - dh: {alpha: 0, d: 0, theta: q1, r: 0}
    inertial_at_origin: {XX: 0.2, XY: 0, XZ: 0, YY: 0.2, YZ: 0, ZZ: 0.1, MX: 0.1, MY: 0, MZ: 0, M: 2}
    friction: {viscous: 1, coulomb: 0.5}
    rotor_inertia: 0.3
  - dh: {alpha: pi/2, d: 0.1, theta: 0, r: {joint: q2, offset: 0.2}}
    mass: 1
    com: [0, 0, 0.1]
    inertia: [0.01, 0.01, 0.01, 0, 0, 0]
    external_wrench: [0, 0, 1, 0, 0, 0]
