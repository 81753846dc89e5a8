# The Panda with both fingers (tests/data/urdf/panda_fingers.urdf, fixed base, gravity): a tree on
# the hand, the second finger (a mimic of the first in the URDF) imported as its own coordinate.
urdf: ../../data/urdf/panda_fingers.urdf
robot: panda_fingers
mimic: independent
end_effector_link: panda_hand_tcp
gravity: [0, 0, -9.81]
