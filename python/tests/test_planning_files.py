# MoveIt scenes and requests and SRDFs from Python: the benchmark's files, dicts, the collision
# block they feed, and bad input.
import os

import numpy as np
import pytest

import raptor
from conftest import BUILD, SOURCE

MBM = os.path.join(SOURCE, "benchmarks", "data", "motionbenchmaker", "panda")
PROBLEMS = os.path.join(BUILD, "motionbenchmaker", "problems")


@pytest.fixture(scope="module")
def benchmark_panda():
    return raptor.Model.from_urdf(os.path.join(MBM, "panda.urdf"),
                                  accept_inconsistent_inertia=True, print_warnings=False)


def test_a_benchmark_problem(benchmark_panda):
    scene = raptor.load_planning_scene(os.path.join(PROBLEMS, "bookshelf_small_panda",
                                                    "scene0001.yaml"))
    assert len(scene.boxes) == 4 and len(scene.cylinders) == 3
    assert scene.cylinders[0].name == "Can1"
    assert scene.cylinders[0].half_length == pytest.approx(0.07)
    assert ("panda_hand", "panda_leftfinger") in scene.allowed_pairs
    request = raptor.load_motion_plan_request(os.path.join(PROBLEMS, "bookshelf_small_panda",
                                                           "request0001.yaml"))
    assert request.group_name == "panda_arm"
    assert [g.joint for g in request.joint_goals][0] == "panda_joint1"
    query = raptor.resolve_request(request, benchmark_panda, scene.robot_state,
                                   print_warnings=False)
    assert query.q_goal[0] == pytest.approx(1.48904932702624)
    assert len(query.warnings) == 2  # the two fixed fingers
    srdf = raptor.read_srdf(os.path.join(MBM, "panda.srdf"))
    assert len(srdf.disabled_pairs) == 34
    srdf.check_links(benchmark_panda)
    # The scene and the SRDF decide the collision block's pairs.
    spherized = raptor.Model.from_urdf(os.path.join(MBM, "panda_spherized.urdf"),
                                       accept_inconsistent_inertia=True, print_warnings=False)
    spheres, _ = raptor.collision_spheres_from_urdf(spherized)
    traj = raptor.Polynomial(1.0, 2, 7, raptor.Chebyshev, 3)
    block = raptor.CollisionAvoidance(spherized, traj, spheres, scene.boxes,
                                      scene.sphere_obstacles, 0.0, True, scene.cylinders,
                                      srdf.disabled_pairs + scene.allowed_pairs, False)
    descriptions = [block.row_description(k) for k in range(block.m)]
    assert any("cylinder Can1" in d for d in descriptions)
    assert any("self collision" in d for d in descriptions)
    assert not any("panda_link6" in d and "panda_link7" in d for d in descriptions)


def test_dicts_are_read_like_files():
    scene = raptor.load_planning_scene({
        "world": {"collision_objects": [{
            "id": "post",
            "primitives": [{"type": "cylinder", "dimensions": np.array([0.3, 0.05])}],
            "primitive_poses": [{"position": [0.6, 0, 0.15], "orientation": [0, 0, 0, 1]}]}]},
        "allowed_collision_matrix": {"entry_names": ["post", "panda_link0"],
                                     "entry_values": [[False, True], [True, False]]}})
    assert scene.cylinders[0].radius == 0.05
    assert scene.allowed_pairs == [("panda_link0", "post")]
    with pytest.raises(raptor.RaptorError, match=r"primitives\[0\].type: 'cone' is not supported"):
        raptor.load_planning_scene({"world": {"collision_objects": [{
            "id": "c", "primitives": [{"type": "cone", "dimensions": [1, 1]}],
            "primitive_poses": [{"position": [0, 0, 0]}]}]}})
    with pytest.raises(raptor.RaptorError, match="goal_constraints: missing"):
        raptor.load_motion_plan_request({"start_state": {}})
