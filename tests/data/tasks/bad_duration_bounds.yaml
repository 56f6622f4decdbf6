# Duration bounds in the wrong order.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
trajectory: {type: polynomial, duration: free, duration_bounds: [2.0, 0.5]}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
