# The robot has no urdf field.
robot: {end_effector: end_effector_link}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
