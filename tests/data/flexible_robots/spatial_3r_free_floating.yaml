# Test robot (issue 6, "planar and spatial"): the first three links of the iiwa-like arm
# (robots/iiwa7_free_floating.yaml) on a free-floating 500 kg spacecraft, each joint driven through
# a harmonic drive (motor on the previous body, on the joint axis: paper 2 assumptions ii-iii).
# The rotor data are of the order of a real drive, with a transverse rotor inertia so that the
# complete model's link-rotor coupling (De Luca 1998) has every term.
robot: spatial_3r_flexible_free_floating
geometry: spatial
gravity: [0, 0, 0]
motor_model: complete
base:
  mode: free-floating
  mass: 500.0
  inertia: [100, 100, 80, 0, 0, 0]
mount: {xyz: [0, 0, 0.55], rpy: [0, 0, 0]}
links:
  - name: link1
    joint: {name: q1, type: revolute, xyz: [0, 0, 0.1575],  rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 5.76
    com: [0, -0.03, 0.12]
    inertia: [0.0333, 0.033,  0.0123,  0.0002,  0.0001, -0.0008]
    motor: {n: 100, k: 5000, b: 2.5, m: 0.8, I: 0.00012, I_transverse: 0.0004}
  - name: link2
    joint: {name: q2, type: revolute, xyz: [0, 0, 0.2025],  rpy: [1.5707963267948966, 0, 3.141592653589793], axis: [0, 0, 1]}
    mass: 6.35
    com: [0.0003, 0.059, 0.042]
    inertia: [0.0305, 0.0304, 0.011,   0.0001, -0.0001,  0.0007]
    motor: {n: 120, k: 4000, b: 2.0, m: 0.7, I: 0.0001, I_transverse: 0.0003}
  - name: link3
    joint: {name: q3, type: revolute, xyz: [0, 0.2045, 0],  rpy: [1.5707963267948966, 0, 3.141592653589793], axis: [0, 0, 1]}
    mass: 3.5
    com: [0, 0.03, 0.13]
    inertia: [0.025,  0.0238, 0.0076, -0.0001,  0.0002, -0.0006]
    motor: {n: 80, k: 3000, b: 1.5, m: 0.5, I: 0.00008, I_transverse: 0.0002}
