# Problems composed in Python, blocks written in Python, the GIL, and the URDF planner.
import os
import re
import threading
import time

import numpy as np
import pytest

import raptor
from conftest import BUILD, SOURCE, run

K = raptor.kinova


def kinova_problem(model):
    """The main C++ example (kinova_collision_avoidance_trajectory), composed in Python."""
    scene = K.default_scene()

    def build(p, tspan):
        traj = raptor.ArmourBezierCurves(tspan, 7, scene.q0, scene.q_d0, scene.q_dd0)
        p.set_trajectory(traj)
        dynamics = raptor.InverseDynamics(model, traj)
        p.add_constraint(raptor.JointLimits(traj, K.joint_limits_lower, K.joint_limits_upper,
                                            model.joint_names))
        p.add_constraint(raptor.VelocityLimits(traj, -K.velocity_limits, K.velocity_limits,
                                               model.joint_names))
        p.add_constraint(raptor.TorqueLimits(dynamics, K.torque_limits))
        p.add_constraint(raptor.CollisionAvoidance(model, traj, K.collision_spheres(),
                                                   scene.boxes, [], scene.safety_margin))
        p.add_cost(raptor.TargetConfiguration(traj, scene.q_goal, [traj.N - 1]))
        p.initial_guess = scene.q0

    return raptor.Problem(build, raptor.make_time_grid(scene.T, scene.N, raptor.Chebyshev))


def test_a_kinova_solve_from_python_reproduces_the_cpp_example(gen3):
    out = run(os.path.join(BUILD, "Examples", "Kinova", "kinova_collision_avoidance_trajectory"),
              "--quiet", "--output", os.path.join(BUILD, "python", "out_kinova"))
    cpp = re.search(r"(\d+) iterations, [0-9.e-]+ s, objective ([0-9.e-]+)", out)
    result = kinova_problem(gen3).solve()
    assert result.success and result.status == "Solve_Succeeded"
    assert result.iterations == int(cpp.group(1))
    assert abs(result.objective - float(cpp.group(2))) <= 1e-6 * float(cpp.group(2))
    assert result.feasible and result.fine_grid.checked and result.fine_grid.ok
    assert [b["name"] for b in result.blocks] == ["JointLimits", "VelocityLimits",
                                                  "TorqueLimits", "CollisionAvoidance"]
    assert all(b["worst_violation"] <= 1e-6 for b in result.blocks)
    assert result.solution.shape == (7,)


class WeightedSquares(raptor.Cost):
    """f = sum_i (i + 1) z_i^2."""

    def __init__(self, n):
        super().__init__("weighted squares", n)
        self.w = np.arange(1.0, n + 1)
        self.hessian_calls = 0

    def value(self, z):
        return float(self.w @ z**2)

    def gradient(self, z):
        return 2 * self.w * z

    def hessian(self, z):
        self.hessian_calls += 1
        return np.diag(2 * self.w)


class SumAtLeast(raptor.Constraint):
    """z_0 + ... + z_n-1 >= 1, and z_0 z_1 <= 0.3 (a row with a Hessian)."""

    def __init__(self, n):
        super().__init__("sum and product", 2, n)

    def value(self, z):
        return np.array([z.sum(), z[0] * z[1]])

    def jacobian(self, z):
        J = np.zeros((2, len(z)))
        J[0] = 1.0
        J[1, 0], J[1, 1] = z[1], z[0]
        return J

    def hessian(self, z, lam):
        H = np.zeros((len(z), len(z)))
        H[0, 1] = H[1, 0] = lam[1]
        return H

    def bounds(self):
        return np.array([1.0, -np.inf]), np.array([np.inf, 0.3])


def test_python_blocks_reach_ipopt_and_find_the_known_optimum():
    # min sum (i+1) z_i^2 s.t. sum z >= 1: z_i proportional to 1 / (i+1), f = 1 / sum 1/(i+1).
    p = raptor.Problem()
    p.set_trajectory(raptor.Plain(4))
    cost = WeightedSquares(4)
    p.add_cost(cost)
    p.add_constraint(SumAtLeast(4))
    p.initial_guess = np.full(4, 2.0)
    result = p.solve()
    harmonic = sum(1.0 / k for k in range(1, 5))
    np.testing.assert_allclose(result.solution, 1.0 / np.arange(1, 5) / harmonic, atol=1e-7)
    assert abs(result.objective - 1.0 / harmonic) < 1e-8
    assert cost.hessian_calls > 0  # the Python Hessian was used (exact Newton steps)
    assert result.iterations < 20
    # Mixed with C++ blocks: a C++ linear row z_3 >= 0.4 moves the optimum.
    p.add_constraint(raptor.LinearConstraints(np.array([[0, 0, 0, 1.0]]), [0.4], [np.inf]))
    moved = p.solve()
    assert abs(moved.solution[3] - 0.4) < 1e-7 and moved.success


def test_an_exception_in_a_python_block_stops_the_solve_with_its_message():
    class Broken(WeightedSquares):
        def hessian(self, z):
            raise KeyError("the Hessian is not ready")

    p = raptor.Problem()
    p.set_trajectory(raptor.Plain(3))
    p.add_cost(Broken(3))
    p.initial_guess = np.ones(3)
    with pytest.raises(KeyError, match="the Hessian is not ready"):
        p.solve()

    class WrongShape(WeightedSquares):
        def gradient(self, z):
            return np.zeros(2)

    p = raptor.Problem()
    p.set_trajectory(raptor.Plain(3))
    p.add_cost(WrongShape(3))
    p.initial_guess = np.ones(3)
    with pytest.raises(raptor.RaptorError, match=r"gradient\(z\) returned shape \(2, 1\), expected \(3, 1\)"):
        p.solve()


def test_two_solves_in_two_threads_run_at_once(gen3):
    problems = [kinova_problem(gen3) for _ in range(2)]
    spans, results = [None, None], [None, None]

    def solve(k):
        start = time.perf_counter()
        results[k] = problems[k].solve()
        spans[k] = (start, time.perf_counter())

    threads = [threading.Thread(target=solve, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # The GIL is released during solve(): the two solves overlap in time, and both are right.
    assert spans[0][0] < spans[1][1] and spans[1][0] < spans[0][1]
    assert results[0].objective == results[1].objective
    assert results[0].success and results[1].success


def test_the_urdf_planner_from_a_file_and_from_a_dict():
    task_file = os.path.join(SOURCE, "Examples", "URDF", "tasks", "franka_panda_mimic_fingers.yaml")
    result = raptor.plan(task_file)
    assert result.success and result.fine_grid.ok
    assert result.samples.q.shape == (1000, 8) and result.samples.tau.shape == (1000, 8)
    assert result.joint_names[-1] == "panda_finger_joint1"
    np.testing.assert_allclose(result.samples.q[0], [-0.6, 0.3, 0, -2, 0, 2.3, 0.8, 0.005], atol=1e-9)
    task = {
        "robot": {"urdf": os.path.join(SOURCE, "Robots", "kinova-gen3", "gen3.urdf"),
                  "end_effector": "end_effector_link"},
        "trajectory": {"type": "polynomial", "degree": 5, "duration": 1.0, "instances": 8},
        "start": {"q": np.zeros(7)},
        "goal": {"q": [0.5, 0.2, 0, 0.6, 0, 0.3, 0]},  # within the velocity limits in 1 s
        "obstacles": [],
    }
    from_dict = raptor.plan(task)
    assert from_dict.success
    np.testing.assert_allclose(from_dict.samples.q[-1], task["goal"]["q"], atol=1e-6)
    bad = dict(task, start={"q": [0, 0]})
    with pytest.raises(raptor.RaptorError, match=r"start.q: has 2 values, expected 7"):
        raptor.plan(bad)


def test_plan_takes_the_dicts_users_write(gen3):
    # The model's own limit arrays hold +-inf (continuous joints): they round-trip, as do NumPy
    # scalars and arrays anywhere; NaN is refused with its key named.
    m = gen3
    assert np.isinf(m.position_lower).any()
    task = {
        "robot": {"urdf": raptor.kinova.urdf, "end_effector": "end_effector_link"},
        "trajectory": {"type": "polynomial", "degree": np.int64(5), "duration": np.float64(1.0),
                       "instances": np.int32(8)},
        "start": {"q": np.zeros(7)},
        "goal": {"q": np.array([0.5, 0.2, 0, 0.6, 0, 0.3, 0])},
        "limits": {"position_lower": m.position_lower, "position_upper": m.position_upper,
                   "velocity": m.velocity_limits, "torque": tuple(m.effort_limits)},
        "safety_margin": np.float32(0.02),
        "obstacles": [],
    }
    result = raptor.plan(task)
    assert result.success and result.fine_grid.ok
    np.testing.assert_allclose(result.samples.q[-1], task["goal"]["q"], atol=1e-6)
    upper = m.position_upper.copy()
    upper[1] = float("nan")
    with pytest.raises(raptor.RaptorError, match=r"limits.position_upper\[1\]: not a finite number"):
        raptor.plan(dict(task, limits=dict(task["limits"], position_upper=upper)))
    with pytest.raises(TypeError, match=r"task.goal.q: <object"):
        raptor.plan(dict(task, goal={"q": object()}))


def test_a_free_duration_keeps_the_robots_known_acceleration_limits():
    # The Gen3's user-guide limits lie beside its URDF (gen3_planning.json): a free-duration task
    # holds them by default on every sample; with limits.acceleration: none it does not (the
    # fastest motion then accelerates far beyond them); a robot without such data warns.
    task = {
        "robot": {"urdf": "ROBOTS/kinova-gen3/gen3.urdf", "end_effector": "end_effector_link"},
        "trajectory": {"type": "polynomial", "degree": 7, "duration": "free",
                       "duration_bounds": [0.1, 5.0], "instances": 16},
        "start": {"q": [0, 0.8, 0, 1.5, 0, 0.8, 0]}, "goal": {"q": [0.9, 0.8, 0, 1.5, 0, 0.8, 0]},
        "limits": {"position_lower": raptor.kinova.joint_limits_lower,
                   "position_upper": raptor.kinova.joint_limits_upper,
                   "velocity": raptor.kinova.velocity_limits, "torque": raptor.kinova.torque_limits},
    }
    limited = raptor.plan(task)
    assert limited.success and limited.fine_grid.ok
    assert limited.acceleration_source.endswith("kinova-gen3/gen3_planning.json")
    np.testing.assert_array_equal(limited.acceleration_limits, raptor.kinova.acceleration_limits)
    ratio = np.abs(limited.samples.q_dd).max(axis=0) / raptor.kinova.acceleration_limits
    assert ratio.max() <= 1.0 + 1e-6
    free = raptor.plan(dict(task, limits=dict(task["limits"], acceleration="none")))
    assert free.success and free.acceleration_source == "none (the task says so)"
    assert (np.abs(free.samples.q_dd).max(axis=0) / raptor.kinova.acceleration_limits).max() > 2
    assert free.duration < limited.duration
    # A robot whose acceleration limits nobody wrote down: planned without, and told so.
    unknown = raptor.plan({
        "robot": {"urdf": os.path.join(SOURCE, "tests", "data", "tree_robot.urdf"),
                  "end_effector": "tip"},
        "trajectory": {"type": "polynomial", "duration": "free", "instances": 8},
        "start": {"q": [0, 0, 0]}, "goal": {"q": [0.3, 0.1, 0.2]},
        "limits": {"velocity": [1, 1, 1], "torque": [100, 100, 100]}})
    assert unknown.acceleration_source == "none known" and len(unknown.acceleration_limits) == 0
    assert any("no acceleration limits are known" in w for w in unknown.warnings)


def test_a_json_task_with_infinity_as_json_writes_it():
    # Python's json (and JavaScript) write Infinity / NaN; the planner reads them too.
    import json
    text = json.dumps({
        "robot": {"urdf": raptor.kinova.urdf, "end_effector": "end_effector_link"},
        "trajectory": {"type": "polynomial", "degree": 5, "duration": 1.0, "instances": 8},
        "start": {"q": [0.0] * 7}, "goal": {"q": [0.5, 0.2, 0, 0.6, 0, 0.3, 0]},
        "limits": {"position_lower": [float("-inf")] * 7, "position_upper": [float("inf")] * 7,
                   "velocity": [1.5] * 7, "torque": [float("nan")] * 7}})
    assert "Infinity" in text and "NaN" in text
    with pytest.raises(raptor.RaptorError, match=r"limits.torque\[0\]: not a finite number"):
        raptor._plan_text(text, "task.json", 0, 0.0, True, {}, True, 100)
    ok = raptor._plan_text(text.replace("NaN", "200"), "task.json", 0, 0.0, True, {}, True, 100)
    assert ok.success


def test_fine_grid_verification_of_a_given_solution(gen3):
    p = kinova_problem(gen3)
    scene = K.default_scene()
    straight = p.verify_on_fine_grid(scene.q_goal)  # the straight motion hits the wall
    assert straight.checked and not straight.ok
    assert straight.worst_block == "CollisionAvoidance"
    plain = raptor.Problem()
    plain.set_trajectory(raptor.Plain(7))
    assert not plain.verify_on_fine_grid(np.zeros(7)).checked


def test_an_exception_in_the_builder_is_raised_by_solve(gen3):
    calls = []

    def build(p, tspan):
        calls.append(len(tspan))
        if len(calls) > 1:  # the fine-grid verification asks for another grid
            raise RuntimeError(f"cannot build on {len(tspan)} instants")
        traj = raptor.Polynomial(tspan, 7, 3)
        p.set_trajectory(traj)
        p.add_constraint(raptor.TrajectoryInitialConstraints(traj, np.zeros(7)))
        p.add_cost(raptor.MinimizeJerk(traj))

    p = raptor.Problem(build, raptor.make_time_grid(1.0, 8, raptor.Chebyshev))
    p.initial_guess = np.full(p.trajectory.varLength, 0.1)
    with pytest.raises(RuntimeError, match="cannot build on 1000 instants"):
        p.solve()
    assert calls == [8, 1000]


def test_ipopt_options_reach_ipopt():
    def problem():
        p = raptor.Problem()
        p.set_trajectory(raptor.Plain(4))
        p.add_cost(WeightedSquares(4))
        p.add_constraint(SumAtLeast(4))
        p.initial_guess = np.full(4, 2.0)
        return p

    capped = problem().solve({"max_iter": 2})
    assert capped.iterations == 2 and capped.status.startswith("Maximum_Iterations_Exceeded")
    assert problem().solve({"linear_solver": "mumps", "tol": 1e-10}).success
    with pytest.raises(raptor.RaptorError, match="Ipopt option no_such_option = 3 was refused"):
        problem().solve({"no_such_option": 3})


def test_ipopts_clock_is_the_wall_clock_unless_asked_for_cpu_time():
    assert raptor.ipopt_clock() == "wall"
    try:
        raptor.set_ipopt_clock("process")
        assert raptor.ipopt_clock() == "process"
        # The same optimum with Ipopt's own CPU time (tests/IpoptClock.cpp checks the limits).
        p = raptor.Problem()
        p.set_trajectory(raptor.Plain(4))
        p.add_cost(WeightedSquares(4))
        p.add_constraint(SumAtLeast(4))
        p.initial_guess = np.full(4, 2.0)
        harmonic = sum(1.0 / k for k in range(1, 5))
        np.testing.assert_allclose(p.solve().solution, 1.0 / np.arange(1, 5) / harmonic,
                                   atol=1e-7)
    finally:
        raptor.set_ipopt_clock("wall")
    assert raptor.ipopt_clock() == "wall"
    with pytest.raises(raptor.RaptorError, match="expected wall or process"):
        raptor.set_ipopt_clock("cpu")
