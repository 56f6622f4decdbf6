"""Plan for any URDF arm from a task given as a Python dict (the URDF planner's task format,
Examples/URDF/README.md): here the Franka Panda from the project's Robots folder, its mimic
finger as a DOF, swinging over a post while the gripper opens."""
import os
import sys

import numpy as np
import raptor

robots = os.environ.get("RAPTOR_ROBOTS", os.path.join(os.path.dirname(__file__), "..", "..", "Robots"))
task = {
    "robot": {"urdf": os.path.join(robots, "franka-panda", "panda_mimic.urdf"), "end_effector": "panda_hand_tcp"},
    "trajectory": {"type": "polynomial", "degree": 7, "duration": 1.5, "instances": 16},
    "start": {"q": [-0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.005]},
    "goal": {"q": [0.6, 0.3, 0.0, -2.0, 0.0, 2.3, 0.8, 0.035]},
    "obstacles": [{"name": "post", "box": {"center": [0.6, 0.0, 0.15], "half_sizes": [0.05, 0.05, 0.15]}}],
    "collision_spheres": {"from_urdf": {"max_excess": 0.035}},
    "safety_margin": 0.02,
}
result = raptor.plan(task)
s = result.samples
print(f"{result.status}: {result.iterations_all_rounds} iterations, fine grid ok: {result.fine_grid.ok}")
print(f"{len(s.t)} samples over {s.t[-1]:.2f} s; largest torque {np.abs(s.tau).max():.1f} N m "
      f"({result.joint_names[int(np.abs(s.tau).max(axis=0).argmax())]})")
for block in result.blocks:
    print(f"  {block['name']:<30} {block['rows']:>5} rows, worst violation {block['worst_violation']:.2g}")
sys.exit(0 if result.success and result.fine_grid.ok else 1)
