# The Panda with its mimic gripper as a degree of freedom: panda_finger_joint2 follows
# panda_finger_joint1 (Robots/franka-panda/panda_mimic.urdf), so the robot has 8 DOFs (7 arm
# joints + 1 finger) on 9 moving bodies. The gripper opens from 0.5 cm to 3.5 cm per finger
# during the same swing over the post as franka_panda_gripper.yaml; the collision spheres come
# from the URDF's collision geometry, the finger boxes' spheres move with both fingers.
robot:
  urdf: ROBOTS/franka-panda/panda_mimic.urdf
  end_effector: panda_hand_tcp
trajectory:
  type: polynomial
  degree: 7
  duration: 1.5
  instances: 16
start:
  q: [-0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.005]
goal:
  q: [0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.035]
obstacles:
  - name: post                         # a round post: a cylinder along z
    cylinder: {center: [0.6, 0.0, 0.15], radius: 0.05, length: 0.3}
  - name: table
    box: {center: [0.5, 0.0, -0.05], half_sizes: [0.4, 0.6, 0.04]}
  - name: ball
    sphere: {center: [0.3, -0.45, 0.8], radius: 0.1}
collision_spheres: {from_urdf: {max_excess: 0.035}}
safety_margin: 0.02
output: franka_panda_mimic_fingers_output
