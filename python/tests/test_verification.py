# Every solve is verified between its instances, also for problems composed imperatively (no
# build function): the library rebuilds raptor's blocks on the fine grid and on the refined
# grids; a Python block joins through on_grid, or is named in a RuntimeWarning.
import warnings

import numpy as np
import pytest

import raptor

K = raptor.kinova
Q0 = np.array([0, 0.8, 0, 1.5, 0, 0.8, 0])
GOAL = np.array([0.9, 0.8, 0, 1.5, 0, 0.8, 0])


def flagship(model, jerk_cost=None, extra=()):
    """Examples/python/plan_kinova_box.py, composed the same way (imperatively)."""
    box = raptor.BoxObstacle(center=[0.42, -0.2, 0.15], half_sizes=[0.12, 0.03, 0.2], name="wall")
    traj = raptor.Polynomial(1.0, 16, 7, raptor.Chebyshev, 7)
    dynamics = raptor.InverseDynamics(model, traj)
    problem = raptor.Problem()
    problem.set_trajectory(traj)
    problem.add_constraint(raptor.TorqueLimits(dynamics, K.torque_limits))
    problem.add_constraint(raptor.VelocityLimits(traj, -model.velocity_limits,
                                                 model.velocity_limits))
    problem.add_constraint(raptor.CollisionAvoidance(model, traj, K.collision_spheres(), [box],
                                                     safety_margin=0.03))
    problem.add_constraint(raptor.TrajectoryInitialConstraints(traj, Q0, np.zeros(7), np.zeros(7)))
    problem.add_constraint(raptor.TrajectoryTerminalConstraints(traj, GOAL, np.zeros(7), np.zeros(7)))
    for block in extra:
        problem.add_constraint(block(traj))
    problem.add_cost(jerk_cost(traj) if jerk_cost else raptor.MinimizeJerk(traj), 1e-4)
    problem.initial_guess = np.zeros(traj.varLength)
    return problem, traj


class PythonJerk(raptor.Cost):
    """The jerk cost computed in Python (through the C++ block's values, as a user might)."""

    def __init__(self, traj):
        self.traj = traj
        self.inner = raptor.MinimizeJerk(traj)
        super().__init__("PythonJerk", traj.varLength)

    def value(self, z):
        self.inner.compute(z, True, True)
        return self.inner.f

    def gradient(self, z):
        self.inner.compute(z, True, True)
        return self.inner.grad_f

    def hessian(self, z):
        self.inner.compute(z, True, True)
        return self.inner.hess_f


class JointSpeed(raptor.Constraint):
    """|q_d of one joint| <= limit at every instance, written in Python; with_hook: on_grid."""

    def __init__(self, traj, joint, limit, with_hook=True, counter=None):
        self.traj, self.joint, self.limit, self.counter = traj, joint, limit, counter
        self.with_hook = with_hook
        super().__init__("JointSpeed" if with_hook else "JointSpeedNoHook", traj.N, traj.varLength)

    def __getattribute__(self, name):
        if name == "on_grid" and not object.__getattribute__(self, "with_hook"):
            raise AttributeError(name)
        return object.__getattribute__(self, name)

    def on_grid(self, grid):
        if self.counter is not None:
            self.counter.append(len(grid.tspan))
        return JointSpeed(grid.trajectory(self.traj), self.joint, self.limit, True, self.counter)

    def value(self, z):
        self.traj.compute(z, True)
        return self.traj.q_d[:, self.joint].copy()

    def jacobian(self, z):
        self.traj.compute(z, True)
        return self.traj.pq_d_pz[:, self.joint, :].copy()

    def hessian(self, z, lam):
        return np.zeros((self.varLength, self.varLength))  # a polynomial is linear in z

    def bounds(self):
        return np.full(self.m, -self.limit), np.full(self.m, self.limit)

    def row_instance(self, k):
        return k  # row k is instance k: the repair adds instants where rows fail

    def row_description(self, k):
        return f"speed of joint {self.joint} at instance {k}"


def speed_on_fine_grid(traj, z, joint, samples=1000):
    fine = traj.on_grid(np.linspace(0.0, traj.T, samples))
    fine.compute(z, False)
    return np.abs(fine.q_d[:, joint]).max()


def test_the_flagship_example_composed_imperatively_is_verified_and_repaired(gen3):
    problem, _ = flagship(gen3)
    first = problem.solve(repair=False)
    assert first.success and first.fine_grid.not_checked == "repair off"
    between = problem.verify_on_fine_grid(first.solution)  # no build function needed
    assert between.checked and not between.ok  # the 16-instance optimum fails between them
    problem, _ = flagship(gen3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # nothing left unverified: no RuntimeWarning
        result = problem.solve()
    assert result.success and result.fine_grid.checked and result.fine_grid.ok
    assert result.repair_rounds >= 1 and result.grid_size > 16
    assert result.fine_grid.unverified == [] and result.unverified == ""


class RegriddedPythonJerk(PythonJerk):
    """The same, with on_grid: the sum over the instances follows the refined grid."""

    def on_grid(self, grid):
        return RegriddedPythonJerk(grid.trajectory(self.traj))


def test_a_python_cost_is_kept_and_the_problem_repaired(gen3):
    problem, traj = flagship(gen3, jerk_cost=PythonJerk)
    first = problem.solve(repair=False)
    assert not problem.verify_on_fine_grid(first.solution).ok
    problem, traj = flagship(gen3, jerk_cost=PythonJerk)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a cost is a function of z on any grid: nothing to warn
        # Kept on its own grid, the cost weighs the first 16 instants only; measured: 5 rounds.
        result = problem.solve(repair_rounds=8)
    assert result.success and result.fine_grid.ok and result.repair_rounds >= 1


def test_a_python_cost_with_on_grid_follows_the_grid_as_the_cpp_one_does(gen3):
    problem, traj = flagship(gen3, jerk_cost=RegriddedPythonJerk)
    result = problem.solve()
    assert result.success and result.fine_grid.ok and result.repair_rounds >= 1
    # The same rounds to the same optimum as with the C++ jerk cost.
    reference, _ = flagship(gen3)
    cpp = reference.solve()
    assert (cpp.grid_size, cpp.repair_rounds) == (result.grid_size, result.repair_rounds)
    np.testing.assert_allclose(result.solution, cpp.solution, atol=1e-6)


def test_a_python_constraint_without_on_grid_is_named_in_a_runtime_warning(gen3):
    problem, traj = flagship(gen3, extra=[lambda t: JointSpeed(t, 0, 5.0, with_hook=False)])
    with pytest.warns(RuntimeWarning, match="JointSpeedNoHook"):
        result = problem.solve()
    # The rest is verified (and repaired); the Python block only at the instances.
    assert result.fine_grid.checked and result.fine_grid.ok and result.success
    assert result.fine_grid.unverified == ["JointSpeedNoHook"]
    assert "JointSpeedNoHook" in result.unverified


def test_a_python_constraint_with_on_grid_is_verified_and_repaired(gen3):
    # Joint 1 may not exceed 1.25 rad/s (a Python block): the 16-instance optimum exceeds it
    # between its instances; on_grid lets the check see it and the repair fix it.
    calls = []
    limit = 1.25
    problem, traj = flagship(gen3, extra=[lambda t: JointSpeed(t, 0, limit, counter=calls)])
    first = problem.solve(repair=False)
    assert first.success
    speed_first = speed_on_fine_grid(traj, first.solution, 0)
    assert speed_first > limit + 1e-4
    problem, traj = flagship(gen3, extra=[lambda t: JointSpeed(t, 0, limit, counter=calls)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = problem.solve()
    assert result.success and result.fine_grid.ok and result.fine_grid.unverified == []
    assert result.repair_rounds >= 1
    assert 1000 in calls and len(calls) >= 2  # the fine check and at least one refined grid
    assert speed_on_fine_grid(traj, result.solution, 0) <= limit + 1e-6


def test_certify_finds_what_the_instances_miss_and_proves_the_rest(gen3):
    # The 16-instance optimum (repair off) exceeds the velocity limit between its instances:
    # certification names a time where it certainly does; its clearance and torques are proven
    # for every t; the end conditions (rows at fixed instants) have no interval method and say so.
    problem, traj = flagship(gen3)
    first = problem.solve(repair=False)
    report = problem.certify(first.solution)
    families = {f["block"]: f for f in report.families}
    velocity = families["VelocityLimits"]
    assert velocity["verdict"] == "violated" and velocity["value"][0] > velocity["bound"]
    _, q_d, _ = traj.at(first.solution, velocity["time"])
    assert q_d[velocity["joint"]] > velocity["bound"]
    assert families["CollisionAvoidance"]["verdict"] == "certified"  # clear for every t
    assert families["CollisionAvoidance"]["margin"] > 0.0
    assert families["TorqueLimits"]["verdict"] == "certified"  # interval RNEA, every t
    assert 0.0 < families["TorqueLimits"]["margin"] <= families["TorqueLimits"]["margin_attained"]
    assert "no interval method" in families["TrajectoryInitialConstraints"]["reason"]
    assert not report.certified and "VelocityLimits velocity: violated at t = " in report.summary
    # With limits 5 % wider the same trajectory is certified for every t, and the rigorous
    # margin sits just below the one 1000 samples show.
    wider = raptor.Problem()
    wider.set_trajectory(traj)
    limit = 1.05 * gen3.velocity_limits
    wider.add_constraint(raptor.VelocityLimits(traj, -limit, limit))
    proven = wider.certify(first.solution)
    assert proven.certified and proven.summary.startswith("certified: every family")
    fine = traj.on_grid(np.linspace(0.0, traj.T, 1000))
    fine.compute(first.solution, False)
    sampled = np.min(limit - np.abs(fine.q_d))
    margin = proven.families[0]["margin"]
    assert 0.0 < margin <= sampled and sampled - margin < 1e-3


def test_solve_with_certify_returns_a_certified_trajectory(gen3):
    # The repaired optimum sits on a velocity limit and Ipopt's tolerance leaves it 5e-7 over
    # (the 1000-sample check allows 1e-6): certification says violated. solve(certify=True)
    # adds that time, tightens the margin by the excess and re-solves: certified.
    problem, _ = flagship(gen3)
    plain = problem.solve()
    velocity = {f["block"]: f for f in problem.certify(plain.solution).families}["VelocityLimits"]
    assert plain.fine_grid.ok and velocity["verdict"] == "violated"
    assert velocity["value"][0] - velocity["bound"] < 1e-5
    problem, _ = flagship(gen3)
    result = problem.solve(certify=True)
    assert result.success and result.fine_grid.ok and result.certify_rounds >= 1
    families = {f["block"]: f for f in result.certification.families}
    assert families["VelocityLimits"]["verdict"] == "certified"
    assert families["CollisionAvoidance"]["verdict"] == "certified"
    assert families["TorqueLimits"]["verdict"] == "certified"
    assert abs(result.objective - plain.objective) < 1e-3 * abs(plain.objective)
