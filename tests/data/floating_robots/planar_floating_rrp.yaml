# Test robot (not from a paper): the paper-1 Fig. 3 arm on a spacecraft that floats with its
# thrusters on (base.mode floating), so the base coordinates x0, y0, theta0 (world frame) stay in
# the model. Table I values; link 2 carries a prismatic-free, plain revolute chain.
robot: planar_floating_3link
description: planar RRP arm on a floating (thruster-actuated) spacecraft, world-frame base coordinates
geometry: planar
base:
  mode: floating
  m: 40
  I: 6.667
  r0: 0.5
  actuated: {x0: true, y0: true, theta0: true}
links:
  - name: link1
    joint: q1
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link2
    joint: q2
    l: {symbol: l2, value: 0.45}
    r: 0.5
    m: 3
    I: 0.250
  - name: slider
    joint: {name: q3, type: prismatic, axis: [0.6, 0.8]}
    l: 0.2
    m: 1.5
    I: 0.04
