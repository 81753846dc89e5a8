urdf: ../urdf/ur5.urdf
base: {mode: free-floating, mass: 100, inertia: [10, 10, 10, 0, 0, 0]}
failed_joints: [elbow_joint]
joints:
  wrist_1_joint: {rotor_inertia: 0.1}
symbols:
  forearm_link.com[1]: {symbol: d3, value: 0}
