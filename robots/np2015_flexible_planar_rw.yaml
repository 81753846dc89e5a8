# Nanos & Papadopoulos (2015), Tables 1-2, in the free-flying mode of Sec. 2.4.1 (eq. 27): the same
# planar flexible-joint arm and spacecraft as np2015_flexible_planar.yaml, but the spacecraft attitude
# theta0 is a coordinate actuated by a reaction wheel (torque tau_rw, eq. 41a); the linear momentum is
# still eliminated (system CM fixed). 5 coordinates: theta0, q1, q2, theta_m1, theta_m2. Used by the
# reaction-wheel variant of Example 1 (Fig. 9, robots/scenarios/np2015_ex1_rw.yaml).
robot: np2015_flexible_planar_rw
description: Paper 2 Tables 1-2, attitude-controlled base (reaction wheel, Example 1 Fig. 9)
geometry: planar
motor_model: complete
base:
  mode: attitude-controlled
  m: {symbol: m0, value: 4000}
  I: {symbol: I0, value: 666.7}
  r0: {symbol: r0, value: 5.0}
links:
  - name: link1
    joint: q1
    l: {symbol: l1, value: 5.0}
    r: {symbol: r1, value: 5.0}
    m: {symbol: m1, value: 200}
    I: {symbol: I1, value: 33.3}
    motor: {n: {symbol: n1, value: 50}, k: {symbol: k1, value: 1000}, b: {symbol: b1, value: 14.1},
            m: {symbol: mm1, value: 1.0}, I: {symbol: Im1, value: 0.00002}}
  - name: link2
    joint: q2
    l: {symbol: l2, value: 2.5}
    r: {symbol: r2, value: 2.5}
    m: {symbol: m2, value: 1000}
    I: {symbol: I2, value: 50.0}
    motor: {n: {symbol: n2, value: 50}, k: {symbol: k2, value: 1000}, b: {symbol: b2, value: 14.1},
            m: {symbol: mm2, value: 1.0}, I: {symbol: Im2, value: 0.00002}}
