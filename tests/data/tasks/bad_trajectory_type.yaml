# An unknown trajectory type.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
trajectory: {type: spline}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
