robot:
  urdf: ROBOTS/kinova-gen3/gen3.urdf
  end_effector: end_effector_link
trajectory: {type: armour, duration: 1.0, instances: 4}
start:
  q: [0, 0.2, 0, 1.5, 0, 0.5, 0]
goal:
  position: [0.4, -0.3, 0.4]
  rpy: [3.14, 0, 0]
obstacles:
  - name: box
    box: {center: [0.5, 0.0, 0.2], half_sizes: [0.05, 0.05, 0.2]}
  - name: ball
    sphere: {center: [0.3, 0.3, 0.6], radius: 0.1}
collision_spheres: {radius: 0.05, spacing: 0.1}
safety_margin: 0.01
