# Papadopoulos & Dubowsky (1991), Fig. 3 and Table I: a two-link arm on a free-floating
# spacecraft (thrusters off). The spacecraft attitude theta0 is eliminated by angular-momentum
# conservation and the system CM stays at the origin (eqs. A2-A4).
robot: pd1991_free_floating
description: Paper 1 Fig. 3 - two-link arm on a free-floating spacecraft (Table I)
geometry: planar
base:
  mode: free-floating
  m: {symbol: m0, value: 40}
  I: {symbol: I0, value: 6.667}
  r0: {symbol: r0, value: 0.5}
links:
  - name: link1
    joint: q1
    l: {symbol: l1, value: 0.5}
    r: {symbol: r1, value: 0.5}
    m: {symbol: m1, value: 4}
    I: {symbol: I1, value: 0.333}
  - name: link2
    joint: q2
    l: {symbol: l2, value: 0.5}
    r: {symbol: r2, value: 0.5}
    m: {symbol: m2, value: 3}
    I: {symbol: I2, value: 0.250}
