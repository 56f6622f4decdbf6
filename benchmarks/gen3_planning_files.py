#!/usr/bin/env python3
"""Writes the Kinova Gen3's motion-planning files from the project's own Gen3 data, so that
raptor_motion_benchmark runs on a second arm (issue 23, "any arm, not the Panda alone"):

  Robots/kinova-gen3/gen3_spherized.urdf  gen3.urdf with the project's collision spheres
      (gen3_planning.json, the main example's model) as <collision> spheres, and its continuous
      joints bounded at +-2 pi as revolute joints (the planner needs finite position limits);
  Robots/kinova-gen3/gen3.srdf  disable_collisions for adjacent links and for link pairs whose
      spheres overlap in at least 95 % of 2000 random configurations (MoveIt Setup Assistant's
      "adjacent" and "always" rules);
  benchmarks/data/gen3/<family>/sceneNNNN.yaml, requestNNNN.yaml  MoveIt scenes and requests.

  PYTHONPATH=build/python python3 benchmarks/gen3_planning_files.py

The outputs are committed; rerun this after changing the sphere model or the scenes.
"""
import json
import math
import os
import re

import numpy as np

import raptor

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GEN3 = os.path.join(SOURCE, "Robots", "kinova-gen3")
PROBLEMS = os.path.join(SOURCE, "benchmarks", "data", "gen3")
JOINTS = [f"joint_{k}" for k in range(1, 8)]


def spherized_urdf():
    text = open(os.path.join(GEN3, "gen3.urdf")).read()
    data = json.load(open(os.path.join(GEN3, "gen3_planning.json")))
    # Continuous joints as revolute joints within +-2 pi.
    def bound(match):
        block = match.group(0).replace('type="continuous"', 'type="revolute"')
        return re.sub(r'<limit ', '<limit lower="-6.283185307179586" upper="6.283185307179586" ',
                      block)
    text = re.sub(r'<joint name="[^"]*" type="continuous">.*?</joint>', bound, text,
                  flags=re.S)
    by_frame = {}
    for s in data["collision_spheres"]:
        by_frame.setdefault(s["frame"], []).append(s)
    for frame, spheres in by_frame.items():
        collisions = "".join(
            f'\n    <collision name="{s["name"]}">\n'
            f'      <origin xyz="{s["center"][0]!r} {s["center"][1]!r} {s["center"][2]!r}" '
            f'rpy="0 0 0"/>\n'
            f'      <geometry><sphere radius="{s["radius"]!r}"/></geometry>\n'
            f'    </collision>' for s in spheres)
        pattern = re.compile(r'(<link name="' + re.escape(frame) + r'">.*?)(\n  </link>)', re.S)
        text, n = pattern.subn(lambda m: m.group(1) + collisions + m.group(2), text, count=1)
        if n != 1:
            raise RuntimeError(f"link {frame} not found in gen3.urdf")
    text = text.replace(
        "<robot ", "<!-- Written by benchmarks/gen3_planning_files.py from gen3.urdf and the "
        "project's collision spheres (gen3_planning.json); continuous joints bounded at +-2 pi "
        "for planning. -->\n<robot ", 1)
    path = os.path.join(GEN3, "gen3_spherized.urdf")
    open(path, "w").write(text)
    return path, data


def srdf(urdf_path, data):
    model = raptor.Model.from_urdf(urdf_path)
    spheres = data["collision_spheres"]
    chain = ["base_link", "shoulder_link", "half_arm_1_link", "half_arm_2_link", "forearm_link",
             "spherical_wrist_1_link", "spherical_wrist_2_link", "bracelet_link"]
    disabled = {tuple(sorted(p)) for p in zip(chain, chain[1:])}
    rng = np.random.default_rng(7)
    lower, upper = np.array(model.position_lower), np.array(model.position_upper)
    fks = [raptor.FrameKinematics(model, s["frame"]) for s in spheres]
    overlaps = {}
    samples = 2000
    for _ in range(samples):
        q = rng.uniform(lower, upper)
        centres = []
        for s, fk in zip(spheres, fks):
            fk.compute(q, False)
            centres.append(np.array(fk.position) + np.array(fk.rotation) @ np.array(s["center"]))
        touching = set()
        for a in range(len(spheres)):
            for b in range(a + 1, len(spheres)):
                fa, fb = spheres[a]["frame"], spheres[b]["frame"]
                if fa == fb:
                    continue
                if np.linalg.norm(centres[a] - centres[b]) < spheres[a]["radius"] + spheres[b]["radius"]:
                    touching.add(tuple(sorted((fa, fb))))
        for pair in touching:
            overlaps[pair] = overlaps.get(pair, 0) + 1
    always = {pair for pair, count in overlaps.items() if count >= 0.95 * samples}
    lines = ['<?xml version="1.0"?>',
             "<!-- Written by benchmarks/gen3_planning_files.py: adjacent links, and link pairs "
             "whose collision spheres overlap in at least 95 % of 2000 random configurations. -->",
             '<robot name="gen3">',
             '  <group name="arm"><chain base_link="base_link" tip_link="bracelet_link"/></group>']
    for a, b in sorted(disabled):
        lines.append(f'  <disable_collisions link1="{a}" link2="{b}" reason="Adjacent"/>')
    for a, b in sorted(always - disabled):
        lines.append(f'  <disable_collisions link1="{a}" link2="{b}" reason="Always"/>')
    lines.append("</robot>")
    open(os.path.join(GEN3, "gen3.srdf"), "w").write("\n".join(lines) + "\n")


def box(name, center, size):
    return {"id": name, "primitives": [{"type": "box", "dimensions": list(size)}],
            "primitive_poses": [{"position": dict(zip("xyz", center)),
                                 "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}]}


def cylinder(name, center, height, radius):
    return {"id": name, "primitives": [{"type": "cylinder", "dimensions": [height, radius]}],
            "primitive_poses": [{"position": dict(zip("xyz", center)),
                                 "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}]}


def write_problem(family, number, objects, start, goal):
    folder = os.path.join(PROBLEMS, family)
    os.makedirs(folder, exist_ok=True)
    scene = {"name": f"{family}_{number:04d}",
             "robot_state": {"joint_state": {"name": JOINTS, "position": list(start)}},
             "world": {"collision_objects": objects}, "is_diff": False}
    request = {"group_name": "arm", "planner_id": "", "allowed_planning_time": 10,
               "start_state": {"joint_state": {"name": JOINTS, "position": list(start)}},
               "goal_constraints": [{"joint_constraints": [
                   {"joint_name": j, "position": float(q), "tolerance_above": 0.001,
                    "tolerance_below": 0.001, "weight": 1.0} for j, q in zip(JOINTS, goal)]}]}
    # JSON is YAML: the readers take it as it is.
    with open(os.path.join(folder, f"scene{number:04d}.yaml"), "w") as f:
        json.dump(scene, f, indent=1)
    with open(os.path.join(folder, f"request{number:04d}.yaml"), "w") as f:
        json.dump(request, f, indent=1)


def problems():
    k = raptor.kinova.default_scene()
    # 1: the main example's scene (three boxes around the Gen3), its start and goal.
    boxes = [box(f"box{i}", list(b.center), list(2.0 * np.array(b.half_sizes)))
             for i, b in enumerate(k.boxes)]
    write_problem("example", 1, boxes, k.q0, k.q_goal)
    # 2: the same boxes, the goal swung the other way round.
    write_problem("example", 2, boxes, k.q_goal, [-0.9, 0.6, 0.0, 1.8, 0.0, 0.7, 0.5])
    # 3-4: a table in front, a post on it; from one side of the post to the other.
    table = [box("table", [0.6, 0.0, -0.05], [0.6, 1.2, 0.1]),
             cylinder("post", [0.55, 0.0, 0.25], 0.5, 0.04)]
    write_problem("table", 1, table, [0.5, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0],
                  [-0.5, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0])
    write_problem("table", 2, table, [-0.5, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0],
                  [0.7, 0.9, 0.3, 1.2, -0.2, 1.0, 0.4])


def main():
    path, data = spherized_urdf()
    srdf(path, data)
    problems()
    print("wrote", path, os.path.join(GEN3, "gen3.srdf"), PROBLEMS)


if __name__ == "__main__":
    main()
