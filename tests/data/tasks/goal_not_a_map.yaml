# Found by fuzz_planner_task: "q:(" makes goal a string; reading goal.q threw YAML::BadSubscript
# past the parser's checks.
robot: {urdf: ROBOTS/kinova-gen3/gen3.urdf, end_effector: end_effector_link}
start: {q: [0, 0, 0, 0, 0, 0, 0]}
goal:
  q:([0.9, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0]
