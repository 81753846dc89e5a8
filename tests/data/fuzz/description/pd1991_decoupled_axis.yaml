# Papadopoulos & Dubowsky (1991), Fig. 1: a spatial 3-joint arm whose first (vertical) axis is
# dynamically decoupled from joints 2 and 3 (h12 = h13 = 0 for every configuration), on a fixed
# base. Joint 1 turns about the vertical z axis; joints 2 and 3 are horizontal and parallel, so
# links 2 and 3 move in a vertical plane that contains axis 1. The decoupling holds because the
# link CMs lie on the link axes (in that plane) and the principal axes are aligned with it.
# The lateral CM offsets d2, d3 (along the joint 2/3 axes, out of the plane) and the products
# of inertia ixz, iyz of links 2 and 3 are symbols defaulting to 0: `recoverdyn analyze` shows
# that any of them breaks the decoupling. Values are plausible, not from the paper.
robot: pd1991_decoupled_axis
description: Paper 1 Fig. 1 - spatial 3R arm with a dynamically decoupled vertical axis
geometry: spatial
base:
  mode: fixed
links:
  - name: link1
    joint: {name: q1, type: revolute, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 8
    com: [0, 0, 0.2]
    inertia: [0.12, 0.12, 0.04, 0, 0, 0]
  - name: link2
    # joint 2 on axis 1, 0.4 m up; rpy turns its z axis horizontal
    joint: {name: q2, type: revolute, xyz: [0, 0, 0.4], rpy: [pi/2, 0, 0], axis: [0, 0, 1]}
    mass: 6
    com: [0.3, 0, {symbol: d2, value: 0}]
    inertia: [0.01, 0.19, 0.19, 0, {symbol: ixz2, value: 0}, {symbol: iyz2, value: 0}]
  - name: link3
    joint: {name: q3, type: revolute, xyz: [0.6, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1]}
    mass: 4
    com: [0.25, 0, {symbol: d3, value: 0}]
    inertia: [0.008, 0.09, 0.09, 0, {symbol: ixz3, value: 0}, {symbol: iyz3, value: 0}]
end_effector: {xyz: [0.5, 0, 0]}
