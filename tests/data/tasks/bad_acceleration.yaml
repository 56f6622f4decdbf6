# An acceleration limit that is not > 0 (limits.acceleration).
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
trajectory: {type: polynomial, duration: free}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
limits: {acceleration: [5, 5, 0, 5, 10, 10, 10]}
