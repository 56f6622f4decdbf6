# The Kinova Gen3 collision-avoidance scene of Examples/Kinova/CollisionAvoidanceTrajectory,
# as a task file for the generic planner (automatic spheres instead of the hand-written set).
robot:
  urdf: ROBOTS/kinova-gen3/gen3.urdf   # ROBOTS/ is the project's Robots folder; other paths are relative to this file
  end_effector: end_effector_link
trajectory:
  type: armour          # armour (z = end configuration) or polynomial
  duration: 1.0
  instances: 16
start:
  q: [0.0, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0]
  q_d: [0, 0, 0, 0, 0, 0, 0]
  q_dd: [0, 0, 0, 0, 0, 0, 0]
goal:
  q: [0.9, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0]
limits:                 # the Gen3 user-guide figures (the URDF's own are more conservative)
  position_lower: [-.inf, -2.2497, -.inf, -2.5796, -.inf, -2.0996, -.inf]
  position_upper: [.inf, 2.2497, .inf, 2.5796, .inf, 2.0996, .inf]
  velocity: [1.7453, 1.7453, 1.7453, 1.7453, 3.1416, 3.1416, 3.1416]
  torque: [90, 90, 90, 90, 45, 45, 45]
obstacles:
  - name: wall
    box: {center: [0.42321, -0.204434, 0.15], rpy: [0, 0, -0.45], half_sizes: [0.12, 0.03, 0.2]}
  - name: floor
    box: {center: [0.3, -0.3, -0.06], half_sizes: [0.6, 0.6, 0.05]}
  - name: ceiling_beam
    box: {center: [0.35, -0.2, 0.95], rpy: [0, 0, 0.3], half_sizes: [0.3, 0.08, 0.03]}
collision_spheres: {radius: 0.06, spacing: 0.08}
safety_margin: 0.03
output: kinova_gen3_output
