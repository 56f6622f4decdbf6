# The Franka Emika Panda described as vendors do: its two fingers coupled by a <mimic> tag and
# <collision> primitives on every link (Robots/franka-panda/panda_mimic.urdf). The fingers are
# locked half open (locking panda_finger_joint1 locks its mimic panda_finger_joint2 at the same
# value), so the planner moves the 7 arm joints; the collision spheres come from the URDF's
# collision geometry. The same swing over the post as franka_panda.yaml.
robot:
  urdf: ROBOTS/franka-panda/panda_mimic.urdf
  end_effector: panda_hand_tcp
  locked_joints: {panda_finger_joint1: 0.02}
trajectory:
  type: polynomial
  degree: 7
  duration: 1.5
  instances: 16
start:
  q: [-0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8]
goal:
  q: [0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8]
obstacles:
  - name: post
    box: {center: [0.6, 0.0, 0.15], half_sizes: [0.05, 0.05, 0.15]}
  - name: table
    box: {center: [0.5, 0.0, -0.05], half_sizes: [0.4, 0.6, 0.04]}
  - name: ball
    sphere: {center: [0.3, -0.45, 0.8], radius: 0.1}
collision_spheres: {from_urdf: {max_excess: 0.035}}
safety_margin: 0.02
output: franka_panda_gripper_output
