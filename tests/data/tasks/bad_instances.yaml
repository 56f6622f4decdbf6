# A grid size that is not a whole number in range (converted to int unchecked before).
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
trajectory: {instances: 1e300}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
