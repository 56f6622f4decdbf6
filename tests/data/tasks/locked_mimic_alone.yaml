# Locking a mimic joint while the joint it follows still moves would break the coupling.
robot: {urdf: ROBOTS/franka-panda/panda_mimic.urdf, end_effector: panda_hand_tcp, locked_joints: {panda_finger_joint2: 0.02}}
start: {q: [0, 0, 0, -2, 0, 2, 0, 0.02]}
goal: {q: [0.1, 0, 0, -2, 0, 2, 0, 0.02]}
