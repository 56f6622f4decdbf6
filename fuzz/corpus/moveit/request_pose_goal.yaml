start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065]
goal_constraints:
  - position_constraints:
      - link_name: panda_hand
        target_point_offset: {x: 0, y: 0, z: 0.1}
        constraint_region:
          primitives: [{type: box, dimensions: [0.01, 0.01, 0.01]}]
          primitive_poses: [{position: {x: 0.4, y: 0.2, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    orientation_constraints:
      - link_name: panda_hand
        orientation: {x: 1, y: 0, z: 0, w: 0}
        absolute_x_axis_tolerance: 0.02
group_name: panda_arm
allowed_planning_time: 5
