# The start configuration has 6 values for a 7-joint arm.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
start: {q: [0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
