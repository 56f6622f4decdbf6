# A box without half-sizes.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
obstacles:
  - box: {center: [0.5, 0, 0.2]}
