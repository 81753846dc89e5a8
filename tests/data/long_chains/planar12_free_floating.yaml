# A 12-link planar chain on a free-floating spacecraft (paper 1 Table I values, alternating).
robot: planar12_free
description: planar 12-link chain on a free-floating base (evaluate of long chains)
geometry: planar
base:
  mode: free-floating
  m: 40
  I: 6.667
  r0: 0.5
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
