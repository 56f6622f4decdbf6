# No goal.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
