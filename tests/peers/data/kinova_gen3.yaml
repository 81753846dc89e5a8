# Kinova Gen3 7-dof (tests/data/urdf/kinova_gen3.urdf, fixed base, gravity): CAD angles such as
# rpy="3.1416 2.7629E-18 -4.9305E-36" and "1.5708 ..." on every joint origin, products of inertia.
urdf: ../../data/urdf/kinova_gen3.urdf
robot: kinova_gen3
gravity: [0, 0, -9.81]
