{
 "group_name": "arm",
 "planner_id": "",
 "allowed_planning_time": 10,
 "start_state": {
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
 "goal_constraints": [
  {
   "joint_constraints": [
    {
     "joint_name": "joint_1",
     "position": 0.7,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_2",
     "position": 0.9,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_3",
     "position": 0.3,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_4",
     "position": 1.2,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_5",
     "position": -0.2,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_6",
     "position": 1.0,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    },
    {
     "joint_name": "joint_7",
     "position": 0.4,
     "tolerance_above": 0.001,
     "tolerance_below": 0.001,
     "weight": 1.0
    }
   ]
  }
 ]
}