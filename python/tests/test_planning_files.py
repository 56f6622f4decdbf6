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


PANDA_DYNAMICS = os.path.join(SOURCE, "Robots", "franka-panda", "panda.urdf")


@pytest.fixture(scope="module")
def motion_planner():
    setup = raptor.make_motion_planner(os.path.join(MBM, "panda_spherized.urdf"),
                                       os.path.join(MBM, "panda.srdf"), dynamics=PANDA_DYNAMICS,
                                       threads=1, time_limit=30.0)
    assert any("panda_finger_joint1 locked at 0" in note for note in setup.notes)
    assert "Robots/franka-panda/panda_planning.json" in setup.acceleration_source
    return setup.planner


def test_motion_planner_on_a_benchmark_problem(motion_planner):
    folder = os.path.join(PROBLEMS, "box_panda")
    plan = motion_planner.plan(os.path.join(folder, "scene0001.yaml"),
                               os.path.join(folder, "request0001.yaml"), samples=500)
    assert plan.success, plan.failure
    s = plan.samples
    assert s["t"].shape == (500,) and s["q"].shape == (500, 7) and s["tau"].shape == (500, 7)
    assert s["t"][0] == 0.0 and s["t"][-1] == pytest.approx(plan.duration)
    assert plan.joint_order[0] == "panda_joint1"
    np.testing.assert_allclose(s["q"][0], plan.q_start[plan.dofs], atol=1e-12)
    np.testing.assert_allclose(s["q"][-1], plan.q_goal[plan.dofs], atol=1e-12)
    np.testing.assert_allclose(s["q_d"][[0, -1]], 0.0, atol=1e-9)  # rest to rest
    # The benchmark URDF's limits (Franka's datasheet values times 1.1).
    velocity = np.array([2.3925, 2.3925, 2.3925, 2.3925, 2.871, 2.871, 2.871])
    assert np.all(np.abs(s["q_d"]) <= velocity + 1e-9)
    assert 0.0 < plan.velocity_ratio <= 1.0 + 1e-9 and 0.0 < plan.torque_ratio <= 0.98
    assert plan.min_clearance >= 0.0
    # The same trajectory as the C++ CSV writer.
    csv = os.path.join(BUILD, "python_motion_plan.csv")
    motion_planner.write_csv(plan, csv, 500)
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    np.testing.assert_allclose(table[:, 1:8], s["q"], rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose(table[:, 22:29], s["tau"], rtol=1e-7, atol=1e-7)


def test_motion_planner_on_dicts_and_failures(motion_planner):
    start = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    names = [f"panda_joint{k}" for k in range(1, 8)]
    goal = [0.5, -0.5, 0.2, -2.0, 0.1, 1.8, 0.9]
    request = {"group_name": "panda_arm",
               "start_state": {"joint_state": {"name": names, "position": start}},
               "goal_constraints": [{"joint_constraints": [
                   {"joint_name": n, "position": q} for n, q in zip(names, goal)]}]}
    scene = {"world": {"collision_objects": []}}
    plan = motion_planner.plan(scene, request, samples=100)
    assert plan.success, plan.failure
    assert plan.seed == "straight line"
    np.testing.assert_allclose(plan.samples["q"][-1], goal, atol=1e-12)
    # A goal inside a box: failed with the reason, not raised, no samples.
    blocked = {"world": {"collision_objects": [{
        "id": "wall", "primitives": [{"type": "box", "dimensions": [2.0, 2.0, 0.05]}],
        "primitive_poses": [{"position": [0.0, 0.0, 0.333], "orientation": [0, 0, 0, 1]}]}]}}
    failed = motion_planner.plan(blocked, request)
    assert not failed.success and failed.samples is None
    assert "start in collision" in failed.failure and "wall" in failed.failure
    with pytest.raises(raptor.RaptorError):
        motion_planner.write_csv(failed, os.path.join(BUILD, "never.csv"))
    with pytest.raises(TypeError):
        raptor.make_motion_planner(os.path.join(MBM, "panda_spherized.urdf"),
                                   os.path.join(MBM, "panda.srdf"), no_such_setting=1)
    # The minimum-time stage's and the check's settings, as in C++.
    settings = raptor.MotionPlannerSettings()
    assert settings.duration_cost_weight == 100.0 and settings.duration_max_iterations == 40
    assert settings.coarse_check_samples == 64
    assert settings.duration_proximity_weight == 15.0
    assert settings.time_sampled_paths_first and settings.sampled_path_duration_ratio == 3.0
    assert settings.straight_line_seed
    tuned = raptor.make_motion_planner(os.path.join(MBM, "panda_spherized.urdf"),
                                       os.path.join(MBM, "panda.srdf"), duration_cost_weight=1.0,
                                       coarse_check_samples=0).planner
    assert tuned.settings.duration_cost_weight == 1.0 and tuned.settings.coarse_check_samples == 0
    # Rows near where pairs came near: the windows, as in C++ (infinity: every instance).
    assert settings.activation_window == 0.1 and settings.duration_activation_window == 0.1
    wide = raptor.make_motion_planner(os.path.join(MBM, "panda_spherized.urdf"),
                                      os.path.join(MBM, "panda.srdf"),
                                      activation_window=float("inf"),
                                      duration_activation_window=0.5).planner
    assert wide.settings.activation_window == float("inf")
    assert wide.settings.duration_activation_window == 0.5
    # Repair rounds warm-started from the last round's multipliers, unless turned off.
    assert settings.warm_start_repairs
    cold = raptor.make_motion_planner(os.path.join(MBM, "panda_spherized.urdf"),
                                      os.path.join(MBM, "panda.srdf"),
                                      warm_start_repairs=False).planner
    assert not cold.settings.warm_start_repairs


def test_motion_planner_reaches_a_pose_goal_from_a_dict(motion_planner):
    # A position constraint on panda_hand (a 5 mm sphere around a point in front of the robot):
    # the goal configuration comes from the library's inverse kinematics.
    names = [f"panda_joint{k}" for k in range(1, 8)]
    start = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    request = {"group_name": "panda_arm",
               "start_state": {"joint_state": {"name": names, "position": start}},
               "goal_constraints": [{"position_constraints": [{
                   "link_name": "panda_hand",
                   "target_point_offset": {"x": 0, "y": 0, "z": 0},
                   "constraint_region": {
                       "primitives": [{"type": "sphere", "dimensions": [0.005]}],
                       "primitive_poses": [{"position": {"x": 0.4, "y": 0.15, "z": 0.45},
                                            "orientation": {"x": 0, "y": 0, "z": 0,
                                                            "w": 1}}]}}]}]}
    plan = motion_planner.plan({"world": {"collision_objects": []}}, request, samples=100)
    assert plan.success, plan.failure
    assert any("by inverse kinematics" in w for w in plan.warnings), plan.warnings
    assert plan.joint_order[:7] == names
