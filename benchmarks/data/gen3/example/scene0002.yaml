{
 "name": "example_0002",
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
    0.9,
    0.8,
    0.0,
    1.5,
    0.0,
    0.8,
    0.0
   ]
  }
 },
 "world": {
  "collision_objects": [
   {
    "id": "box0",
    "primitives": [
     {
      "type": "box",
      "dimensions": [
       0.24,
       0.06,
       0.4
      ]
     }
    ],
    "primitive_poses": [
     {
      "position": {
       "x": 0.42321013810575814,
       "y": -0.2044338010322782,
       "z": 0.15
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
    "id": "box1",
    "primitives": [
     {
      "type": "box",
      "dimensions": [
       1.2,
       1.2,
       0.1
      ]
     }
    ],
    "primitive_poses": [
     {
      "position": {
       "x": 0.3,
       "y": -0.3,
       "z": -0.06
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
    "id": "box2",
    "primitives": [
     {
      "type": "box",
      "dimensions": [
       0.6,
       0.16,
       0.06
      ]
     }
    ],
    "primitive_poses": [
     {
      "position": {
       "x": 0.35,
       "y": -0.2,
       "z": 0.95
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