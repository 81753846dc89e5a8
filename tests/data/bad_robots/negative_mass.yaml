# A deliberately invalid description (tests/description/bad_input_test.cpp): link 2 has a
# negative mass on line 20. The CLI must reject it with exit status 2 and
# "<file>:20: links[1].m: mass must not be negative" on stderr.
robot: negative_mass_arm
description: invalid on purpose
geometry: planar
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
    m: -3
    I: 0.25
