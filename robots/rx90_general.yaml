# Staubli RX-90 in Khalil's modified Denavit-Hartenberg convention (Khalil & Kleinfinger 1986;
# Khalil & Dombre, "Modeling, Identification and Control of Robots", the RX-90 example):
# T_{j-1,j} = Rx(alpha_j) Tx(d_j) Rz(theta_j) Tz(r_j), frame j on joint j's axis. The geometric
# parameters D3 and RL4 are design symbols (defaults 0.45 m). Every link carries the fully
# general set of ten inertial parameters at its frame origin (Khalil's "standard" parameters
# XXj, XYj, XZj, YYj, YZj, ZZj, MXj, MYj, MZj, Mj), all symbols; the defaults are plausible values
# (not manufacturer data) built from CM positions and positive-definite CM inertias. Gravity
# G3 acts along -z0. Rotor inertias IAj, viscous / Coulomb friction FVj / FSj and the external
# wrench on link 6 are stored with the description for the dynamics (the rigid-body derivation
# does not use them).
robot: rx90_general
description: Staubli RX-90, modified DH, fully general symbolic inertial parameters (Khalil)
geometry: spatial
dh_convention: modified
gravity: {direction: [0, 0, -1], magnitude: {symbol: G3, value: 9.81}}
base:
  mode: fixed
links:
  - name: link1
    dh: {alpha: 0, d: 0, theta: q1, r: 0}
    inertial_at_origin:
      XX: {symbol: XX1, value: 0.79}
      XY: {symbol: XY1, value: 0.001}
      XZ: {symbol: XZ1, value: 0}
      YY: {symbol: YY1, value: 0.788}
      YZ: {symbol: YZ1, value: 0.026}
      ZZ: {symbol: ZZ1, value: 0.302}
      MX: {symbol: MX1, value: 0}
      MY: {symbol: MY1, value: 0.2}
      MZ: {symbol: MZ1, value: -2.4}
      M: {symbol: M1, value: 20}
    rotor_inertia: {symbol: IA1, value: 0.9}
    friction: {viscous: {symbol: FV1, value: 2}, coulomb: {symbol: FS1, value: 5}}
  - name: link2
    dh: {alpha: pi/2, d: 0, theta: q2, r: 0}
    inertial_at_origin:
      XX: {symbol: XX2, value: 0.33}
      XY: {symbol: XY2, value: 0}
      XZ: {symbol: XZ2, value: -0.386}
      YY: {symbol: YY2, value: 1.6512}
      YZ: {symbol: YZ2, value: 0}
      ZZ: {symbol: ZZ2, value: 1.4212}
      MX: {symbol: MX2, value: 3.96}
      MY: {symbol: MY2, value: 0}
      MZ: {symbol: MZ2, value: 1.8}
      M: {symbol: M2, value: 18}
    rotor_inertia: {symbol: IA2, value: 0.9}
    friction: {viscous: {symbol: FV2, value: 2}, coulomb: {symbol: FS2, value: 5}}
  - name: link3
    dh: {alpha: 0, d: {symbol: D3, value: 0.45}, theta: q3, r: 0}
    inertial_at_origin:
      XX: {symbol: XX3, value: 0.56}
      XY: {symbol: XY3, value: -0.031}
      XZ: {symbol: XZ3, value: 0}
      YY: {symbol: YY3, value: 0.0536}
      YZ: {symbol: YZ3, value: 0}
      ZZ: {symbol: ZZ3, value: 0.5636}
      MX: {symbol: MX3, value: 0.18}
      MY: {symbol: MY3, value: 1.8}
      MZ: {symbol: MZ3, value: 0}
      M: {symbol: M3, value: 9}
    rotor_inertia: {symbol: IA3, value: 0.5}
    friction: {viscous: {symbol: FV3, value: 1}, coulomb: {symbol: FS3, value: 3}}
  - name: link4
    dh: {alpha: -pi/2, d: 0, theta: q4, r: {symbol: RL4, value: 0.45}}
    inertial_at_origin:
      XX: {symbol: XX4, value: 0.13}
      XY: {symbol: XY4, value: 0}
      XZ: {symbol: XZ4, value: 0}
      YY: {symbol: YY4, value: 0.13}
      YZ: {symbol: YZ4, value: 0.001}
      ZZ: {symbol: ZZ4, value: 0.01}
      MX: {symbol: MX4, value: 0}
      MY: {symbol: MY4, value: 0}
      MZ: {symbol: MZ4, value: -0.6}
      M: {symbol: M4, value: 4}
    rotor_inertia: {symbol: IA4, value: 0.1}
    friction: {viscous: {symbol: FV4, value: 0.5}, coulomb: {symbol: FS4, value: 1}}
  - name: link5
    dh: {alpha: pi/2, d: 0, theta: q5, r: 0}
    inertial_at_origin:
      XX: {symbol: XX5, value: 0.006}
      XY: {symbol: XY5, value: 0}
      XZ: {symbol: XZ5, value: 0}
      YY: {symbol: YY5, value: 0.0058}
      YZ: {symbol: YZ5, value: -0.0004}
      ZZ: {symbol: ZZ5, value: 0.0042}
      MX: {symbol: MX5, value: 0}
      MY: {symbol: MY5, value: 0.02}
      MZ: {symbol: MZ5, value: 0.04}
      M: {symbol: M5, value: 2}
    rotor_inertia: {symbol: IA5, value: 0.1}
    friction: {viscous: {symbol: FV5, value: 0.5}, coulomb: {symbol: FS5, value: 1}}
  - name: link6
    dh: {alpha: -pi/2, d: 0, theta: q6, r: 0}
    inertial_at_origin:
      XX: {symbol: XX6, value: 0.00175}
      XY: {symbol: XY6, value: 0}
      XZ: {symbol: XZ6, value: 0}
      YY: {symbol: YY6, value: 0.00175}
      YZ: {symbol: YZ6, value: 0}
      ZZ: {symbol: ZZ6, value: 0.0003}
      MX: {symbol: MX6, value: 0}
      MY: {symbol: MY6, value: 0}
      MZ: {symbol: MZ6, value: 0.025}
      M: {symbol: M6, value: 0.5}
    rotor_inertia: {symbol: IA6, value: 0.05}
    friction: {viscous: {symbol: FV6, value: 0.2}, coulomb: {symbol: FS6, value: 0.5}}
    external_wrench: [{symbol: FX6, value: 0}, {symbol: FY6, value: 0}, {symbol: FZ6, value: 0},
                      {symbol: CX6, value: 0}, {symbol: CY6, value: 0}, {symbol: CZ6, value: 0}]
