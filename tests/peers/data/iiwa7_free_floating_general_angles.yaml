# robots/iiwa7_free_floating.yaml with a general angle (not a multiple of pi/4) on every joint
# origin, e.g. q4's rpy [1.5707963267948966, 0.3, 0] and a wrist at pitch 3.14159: every numeric
# evaluation of this robot used to fail ("non-finite inertia matrix"); tests/peers compares it
# with the peers. The rest is identical to robots/iiwa7_free_floating.yaml.
robot: iiwa7_free_floating_general_angles
description: the iiwa-like 7R arm on a free-floating 500 kg spacecraft (peer reference R3)
geometry: spatial
gravity: [0, 0, 0]
base:
  mode: free-floating
  mass: 500.0
  inertia: [100, 100, 80, 0, 0, 0]
mount: {xyz: [0, 0, 0.55], rpy: [0, 0, 0]}
links:
  - name: link1
    joint: {name: q1, type: revolute, xyz: [0, 0, 0.1575],  rpy: [0.3, 0, 0], axis: [0, 0, 1]}
    mass: 5.76
    com: [0, -0.03, 0.12]
    inertia: [0.0333, 0.033,  0.0123,  0.0002,  0.0001, -0.0008]
  - name: link2
    joint: {name: q2, type: revolute, xyz: [0, 0, 0.2025],  rpy: [1.5707963267948966, 0.3, 3.141592653589793], axis: [0, 0, 1]}
    mass: 6.35
    com: [0.0003, 0.059, 0.042]
    inertia: [0.0305, 0.0304, 0.011,   0.0001, -0.0001,  0.0007]
  - name: link3
    joint: {name: q3, type: revolute, xyz: [0, 0.2045, 0],  rpy: [1.5707963267948966, -0.2, 3.0], axis: [0, 0, 1]}
    mass: 3.5
    com: [0, 0.03, 0.13]
    inertia: [0.025,  0.0238, 0.0076, -0.0001,  0.0002, -0.0006]
  - name: link4
    joint: {name: q4, type: revolute, xyz: [0, 0, 0.2155],  rpy: [1.5707963267948966, 0.3, 0], axis: [0, 0, 1]}
    mass: 3.5
    com: [0, 0.067, 0.034]
    inertia: [0.017,  0.0164, 0.006,   0.0001,  0.0001,  0.0004]
  - name: link5
    joint: {name: q5, type: revolute, xyz: [0, 0.1845, 0],  rpy: [-1.5707963267948966, 3.14159, 0.1], axis: [0, 0, 1]}
    mass: 3.5
    com: [0.0001, 0.021, 0.076]
    inertia: [0.01,   0.0087, 0.00449, 0.00005, 0.0001, -0.0003]
  - name: link6
    joint: {name: q6, type: revolute, xyz: [0, 0, 0.2155],  rpy: [1.2, 0, -0.4], axis: [0, 0, 1]}
    mass: 1.8
    com: [0, 0.0006, 0.0004]
    inertia: [0.0049, 0.0047, 0.0036,  0.00002, 0.00001, 0.00002]
  - name: link7
    joint: {name: q7, type: revolute, xyz: [0, 0.081, 0],   rpy: [-1.5707963267948966, 3.141592653589793, 0.649], axis: [0, 0, 1]}
    mass: 1.2
    com: [0, 0, 0.02]
    inertia: [0.001,  0.001,  0.001,   0.00001, 0.00001, 0.00001]
