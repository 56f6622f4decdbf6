name: all_kinds
world:
  collision_objects:
    - id: ball
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: {x: 1, y: 2, z: 3}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    - id: rack
      pose: {position: [1, 0, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      primitives:
        - {type: 1, dimensions: [0.2, 0.4, 0.6]}
        - {type: 3, dimensions: [0.5, 0.05]}
      primitive_poses:
        - {position: [0.5, 0, 0]}
        - {position: [0, 0, 1], orientation: [0, 0, 0, 1]}
    - id: gone
      operation: REMOVE
      primitives: [{type: box, dimensions: [1, 1, 1]}]
      primitive_poses: [{position: [0, 0, 0]}]
allowed_collision_matrix:
  entry_names: [rack, panda_link1]
  entry_values: [[false, true], [true, false]]
  default_entry_names: [panda_hand]
  default_entry_values: [true]
robot_state:
  joint_state:
    name: [panda_joint1]
    position: [0.5]
