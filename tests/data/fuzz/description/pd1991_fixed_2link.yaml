# Papadopoulos & Dubowsky (1991), Fig. 2: two links on a spacecraft whose position and attitude
# are held inertially fixed (free-flying with thrusters, i.e. a fixed base). Table I values for
# bodies 1 and 2; every parameter stays symbolic so the analysis can solve for it.
robot: pd1991_fixed_2link
description: Paper 1 Fig. 2 - two-link arm, inertially fixed spacecraft (Table I)
geometry: planar
base:
  mode: fixed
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
