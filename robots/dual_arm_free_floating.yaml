# Two 3-dof planar arms on one free-floating spacecraft, mounted at opposite sides of the
# spacecraft CM (a servicing vehicle: arm A grasps, arm B balances). Paper 1's theory
# (eqs. 2-16) is stated for any H(q): with the base eliminated by momentum conservation
# (eqs. A2-A4 with both branches), a joint of arm A couples with the joints of arm B through
# the spacecraft's reaction, so a failed joint of A may be driven by a joint of B.
# Plausible values, not a real mission: a 100 kg, 1 m x 1 m spacecraft (I0 = m (a^2 + b^2) / 12),
# aluminium links of 1 m (l = r = 0.5, I = m L^2 / 12), 4, 3 and 2 kg from shoulder to wrist.
# The mounting distances rA, rB and the spacecraft inertia I0 are design symbols.
robot: dual_arm_free_floating
description: Two 3-dof planar arms on a free-floating 100 kg spacecraft, mounted at opposite sides
geometry: planar
base:
  mode: free-floating
  m: {symbol: m0, value: 100}
  I: {symbol: I0, value: 16.667}
  r0: {symbol: rA, value: 0.5}
links:
  # arm A, on the +x side (parent: the base, at r0 along x)
  - {name: a1, joint: qa1, l: 0.5, r: 0.5, m: 4, I: 0.333}
  - {name: a2, joint: qa2, l: 0.5, r: 0.5, m: 3, I: 0.25}
  - {name: a3, joint: qa3, l: 0.5, r: 0.5, m: 2, I: 0.1667}
  # arm B, on the -x side, pointing away from the spacecraft at zero joint angles
  - {name: b1, joint: qb1, parent: base, mount: {r0: {symbol: rB, value: 0.5}, angle: pi}, l: 0.5, r: 0.5, m: 4, I: 0.333}
  - {name: b2, joint: qb2, l: 0.5, r: 0.5, m: 3, I: 0.25}
  - {name: b3, joint: qb3, l: 0.5, r: 0.5, m: 2, I: 0.1667}
end_effectors:
  arm_a: {link: a3}
  arm_b: {link: b3}
