# Test robot for the failure analysis: the two-link arm of paper 1 Fig. 3 on a planar floating
# base whose coordinates x0, y0, theta0 are all kept and actuated (thrusters and a reaction
# wheel). Paper 1 Sec. II: the translation of the system CM is not coupled to the rotations, so
# a failed thruster cannot be recovered with the other actuators.
robot: analysis_floating_planar
description: Paper 1 Fig. 3 arm on an actuated planar floating base (x0, y0, theta0 kept)
geometry: planar
base:
  mode: floating
  m: {symbol: m0, value: 40}
  I: {symbol: I0, value: 6.667}
  r0: {symbol: r0, value: 0.5}
  actuated: {x0: true, y0: true, theta0: true}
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
