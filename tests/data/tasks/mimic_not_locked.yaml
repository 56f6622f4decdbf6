# A URDF with a mimic joint, loaded without locking it.
robot: {urdf: ROBOTS/franka-panda/panda_mimic.urdf, end_effector: panda_hand_tcp}
start: {q: [0, 0, 0, -2, 0, 2, 0, 0.02]}
goal: {q: [0.1, 0, 0, -2, 0, 2, 0, 0.02]}
