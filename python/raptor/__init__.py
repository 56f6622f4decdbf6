"""RAPTOR from Python: robot models, kinematics and dynamics with exact derivatives,
trajectories, constraint and cost blocks, and trajectory optimization with Ipopt.

Everything computes in C++ on NumPy arrays (float64, copied in and out); long calls release the
GIL. Errors in the input raise raptor.RaptorError (a ValueError) with RAPTOR's message.
"""
import json
import os

from ._raptor import *  # noqa: F401,F403
from ._raptor import (_Problem, _make_python_constraint, _make_python_cost, _plan_file,
                      _plan_text, RaptorError)

__all__ = [name for name in dir() if not name.startswith("_")]


class Constraint:
    """A constraint block written in Python: g_lb <= g(z) <= g_ub with m rows.

    Subclass it and define value(z) -> (m,), jacobian(z) -> (m, L), hessian(z, lam) -> (L, L)
    (the lam-weighted sum of the rows' Hessians, symmetric) and bounds() -> (lower, upper).
    pattern lists the Jacobian's (row, column) nonzeros (dense when None). It is evaluated
    through the same Optimizer as the C++ blocks, one Python call per evaluation (slower than
    C++). An exception raised inside stops the solve and solve() raises it.
    """

    def __init__(self, name, m, varLength, pattern=None):
        self.name = name
        self.m = m
        self.varLength = varLength
        self._block = _make_python_constraint(self, name, m, varLength,
                                              list(pattern) if pattern else [])

    def bounds(self):
        raise NotImplementedError("Constraint.bounds() -> (lower, upper)")


class Cost:
    """A cost term written in Python: value(z) -> float, gradient(z) -> (L,),
    hessian(z) -> (L, L). Same rules as Constraint."""

    def __init__(self, name, varLength):
        self.name = name
        self.varLength = varLength
        self._block = _make_python_cost(self, name, varLength)


def _cpp(block):
    return block._block if isinstance(block, (Constraint, Cost)) else block


class Problem:
    """A trajectory optimization problem composed of blocks.

    Either imperatively (set_trajectory, add_constraint, add_cost, initial_guess, z_lower,
    z_upper), or with build(problem, tspan), a function that does those on a grid of instants:
    then solve() also verifies the solution on a fine grid and repairs it (re-solves with
    instances added where rows fail between instances), as the C++ examples do.
    """

    def __init__(self, build=None, tspan=None):
        self._problem = _Problem()
        self._keep = []  # the blocks, alive as long as the problem
        self._problem.set_owner(self, build)
        if build is not None:
            if tspan is None:
                raise RaptorError("Problem(build, tspan): give the first grid tspan too")
            build(self, tspan)

    def set_trajectory(self, traj):
        self._keep.append(traj)
        self._problem.set_trajectory(traj)

    @property
    def trajectory(self):
        return self._problem.trajectory

    def add_constraint(self, block):
        self._keep.append(block)
        self._problem.add_constraint(_cpp(block))

    def add_cost(self, cost, weight=1.0):
        self._keep.append(cost)
        self._problem.add_cost(_cpp(cost), weight)

    initial_guess = property(lambda self: self._problem.initial_guess,
                             lambda self, z: setattr(self._problem, "initial_guess", z))
    z_lower = property(lambda self: self._problem.z_lower,
                       lambda self, z: setattr(self._problem, "z_lower", z))
    z_upper = property(lambda self: self._problem.z_upper,
                       lambda self, z: setattr(self._problem, "z_upper", z))

    @property
    def num_constraints(self):
        return self._problem.num_constraints

    def solve(self, ipopt_options=None, quiet=True, repair=True, repair_rounds=4, samples=1000):
        """Solves with Ipopt (RAPTOR's settings; ipopt_options: any Ipopt option by name, and
        linear_solver 'raptor' or 'mumps'); returns a result with solution, status, success,
        objective, iterations, solve_time, max_violation (and its block and row), feasible,
        blocks (per-block worst violation), fine_grid (the verification's verdict) and more.
        The GIL is released while Ipopt runs."""
        return self._problem.solve(dict(ipopt_options or {}), quiet, repair, repair_rounds,
                                   samples)

    def verify_on_fine_grid(self, z, samples=1000):
        """Every block evaluated at z on `samples` uniform instants (needs build)."""
        return self._problem.verify_on_fine_grid(z, samples)


def plan(task, instances=0, duration=0.0, quiet=True, ipopt_options=None, repair=True,
         samples=1000):
    """Solves a URDF planner task (Examples/URDF/README.md): a YAML file's path or the same as
    a dict. Returns the solve result with samples (t, q, q_d, q_dd, tau on `samples` uniform
    instants), joint_names, model, duration and warnings."""
    options = dict(ipopt_options or {})
    if isinstance(task, dict):
        # JSON is YAML: the planner's reader takes it; relative paths are relative to the
        # working directory.
        return _plan_text(json.dumps(task, default=_to_list), os.path.join(os.getcwd(), "<dict>"),
                          instances, duration, quiet, options, repair, samples)
    return _plan_file(os.fspath(task), instances, duration, quiet, options, repair, samples)


def _to_list(value):
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"task: {value!r} is not a number, list, string or dict")
