# As franka_panda.yaml, as fast as the limits allow: the duration is a decision variable
# (TimeScaled) in [0.2, 5] s and the cost is T itself. The Franka Emika Panda (with its hand; the
# two finger joints are planned too and stay put)
# swings its hand from one side to the other over a post that the straight joint-space motion
# hits, above a table, under a ball hanging to one side. Limits: the URDF's.
robot:
  urdf: ROBOTS/franka-panda/panda.urdf
  end_effector: panda_hand_tcp
trajectory:
  type: polynomial
  degree: 7
  duration: free
  duration_bounds: [0.2, 5.0]
  duration_guess: 1.5
  instances: 24
start:
  q: [-0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.02, 0.02]
goal:
  q: [0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.02, 0.02]
obstacles:
  - name: post
    box: {center: [0.6, 0.0, 0.15], half_sizes: [0.05, 0.05, 0.15]}
  - name: table
    box: {center: [0.5, 0.0, -0.05], half_sizes: [0.4, 0.6, 0.04]}
  - name: ball
    sphere: {center: [0.3, -0.45, 0.8], radius: 0.1}
collision_spheres: {radius: 0.07, spacing: 0.08}
safety_margin: 0.02
output: franka_panda_fastest_output
