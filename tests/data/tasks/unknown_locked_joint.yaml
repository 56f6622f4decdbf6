# A locked joint the URDF does not have.
robot: {urdf: ROBOTS/franka-panda/panda_mimic.urdf, end_effector: panda_hand_tcp, locked_joints: {panda_finger_joint3: 0.02}}
start: {q: [0, 0, 0, -2, 0, 2, 0]}
goal: {q: [0.1, 0, 0, -2, 0, 2, 0]}
