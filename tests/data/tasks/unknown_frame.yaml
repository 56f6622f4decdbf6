# The end-effector frame is not in the URDF.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: gripper_tip}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
