# A free duration asked of the ARMOUR trajectory, whose cost is the distance to the goal.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
trajectory: {type: armour, duration: free}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0, 0]}
