# A 12-link planar chain (paper 1 Table I links, alternating): numeric evaluation of long
# chains against the independent reference dynamics (tests/dynamics/long_chain_test.cpp).
robot: planar12_fixed
description: planar 12-link chain in a gravity field (evaluate of long chains)
geometry: planar
gravity: [0, -9.81]
base:
  mode: fixed
links:
  - name: link1
    joint: q1
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link2
    joint: q2
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
  - name: link3
    joint: q3
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link4
    joint: q4
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
  - name: link5
    joint: q5
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link6
    joint: q6
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
  - name: link7
    joint: q7
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link8
    joint: q8
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
  - name: link9
    joint: q9
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link10
    joint: q10
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
  - name: link11
    joint: q11
    l: 0.5
    r: 0.5
    m: 4
    I: 0.333
  - name: link12
    joint: q12
    l: 0.5
    r: 0.5
    m: 3
    I: 0.25
