{
 "name": "table_0002",
 "robot_state": {
  "joint_state": {
   "name": [
    "joint_1",
    "joint_2",
    "joint_3",
    "joint_4",
    "joint_5",
    "joint_6",
    "joint_7"
   ],
   "position": [
    -0.5,
    0.6,
    0.0,
    1.6,
    0.0,
    0.9,
    0.0
   ]
  }
 },
 "world": {
  "collision_objects": [
   {
    "id": "table",
    "primitives": [
     {
      "type": "box",
      "dimensions": [
       0.6,
       1.2,
       0.1
      ]
     }
    ],
    "primitive_poses": [
     {
      "position": {
       "x": 0.6,
       "y": 0.0,
       "z": -0.05
      },
      "orientation": {
       "x": 0,
       "y": 0,
       "z": 0,
       "w": 1
      }
     }
    ]
   },
   {
    "id": "post",
    "primitives": [
     {
      "type": "cylinder",
      "dimensions": [
       0.5,
       0.04
      ]
     }
    ],
    "primitive_poses": [
     {
      "position": {
       "x": 0.55,
       "y": 0.0,
       "z": 0.25
      },
      "orientation": {
       "x": 0,
       "y": 0,
       "z": 0,
       "w": 1
      }
     }
    ]
   }
  ]
 },
 "is_diff": false
}