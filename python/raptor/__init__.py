"""RAPTOR from Python: robot models, kinematics and dynamics with exact derivatives,
trajectories, constraint and cost blocks, and trajectory optimization with Ipopt.

Everything computes in C++ on NumPy arrays (float64, copied in and out); long calls release the
GIL. Errors in the input raise raptor.RaptorError (a ValueError) with RAPTOR's message.
"""
import json
import os
import types
import warnings

import numpy as np

from . import _paths
from ._raptor import *  # noqa: F401,F403
from ._raptor import (_Problem, _make_motion_planner, _make_python_constraint, _make_python_cost,
                      _plan_file, _plan_text, _set_robots_directory, RaptorError)
from ._raptor import __version__  # noqa: F401

__license__ = _paths.LICENSE  # BSD-3-Clause: the LICENSE file beside this one

# The robot descriptions: installed, share/RAPTOR/Robots found relative to this package (so a
# moved prefix works and the source checkout is not needed); in the build tree, the source's
# Robots/. RAPTOR_ROBOTS_DIR in the environment overrides both (robots_directory()).
_set_robots_directory(_paths.ROBOTS_DIR)


def _kinova_module():
    """raptor.kinova: the Kinova Gen3 data of the installed robot descriptions
    (Robots/kinova-gen3/gen3.urdf and gen3_planning.json)."""
    folder = os.path.join(robots_directory(), "kinova-gen3")  # noqa: F405
    kinova = types.ModuleType("raptor.kinova", "the Kinova Gen3's URDF, user-guide limits, "
                              "collision spheres and the main example's scene")
    kinova.urdf = os.path.join(folder, "gen3.urdf")
    kinova.data_file = os.path.join(folder, "gen3_planning.json")
    try:
        with open(kinova.data_file) as f:
            data = json.load(f)
    except OSError as e:
        raise ImportError(f"raptor.kinova: cannot read {kinova.data_file} ({e.strerror}); set "
                          "RAPTOR_ROBOTS_DIR to the folder of RAPTOR's robot descriptions")

    def array(values):
        return np.array([float(v) for v in values])  # "inf" / "-inf": JSON has no infinity

    limits = data["user_guide_limits"]
    kinova.joint_limits_lower = array(limits["position_lower"])
    kinova.joint_limits_upper = array(limits["position_upper"])
    kinova.velocity_limits = array(limits["velocity"])
    kinova.acceleration_limits = array(limits["acceleration"])
    kinova.torque_limits = array(limits["torque"])

    def collision_spheres():
        """the project's spheres on the Gen3 (as Examples/Kinova/KinovaCollisionSpheres.h)"""
        return [CollisionSphere(s["frame"], array(s["center"]), float(s["radius"]),  # noqa: F405
                                s["name"]) for s in data["collision_spheres"]]

    def default_scene():
        """the main example's scene: start, goal, T, N, boxes, safety margin"""
        scene = data["example_scene"]
        return types.SimpleNamespace(
            q0=array(scene["q0"]), q_d0=array(scene["q_d0"]), q_dd0=array(scene["q_dd0"]),
            q_goal=array(scene["q_goal"]), T=float(scene["T"]), N=int(scene["N"]),
            safety_margin=float(scene["safety_margin"]),
            boxes=[BoxObstacle(array(b["center"]), array(b["half_sizes"]),  # noqa: F405
                               np.array(b["rotation"], dtype=float), b["name"])
                   for b in scene["boxes"]])

    kinova.collision_spheres = collision_spheres
    kinova.default_scene = default_scene
    return kinova


kinova = _kinova_module()

__all__ = [name for name, value in globals().items() if not name.startswith("_")
           and (name == "kinova" or not isinstance(value, types.ModuleType))]


class Constraint:
    """A constraint block written in Python: g_lb <= g(z) <= g_ub with m rows.

    Subclass it and define value(z) -> (m,), jacobian(z) -> (m, L), hessian(z, lam) -> (L, L)
    (the lam-weighted sum of the rows' Hessians, symmetric) and bounds() -> (lower, upper).
    pattern lists the Jacobian's (row, column) nonzeros (dense when None). It is evaluated
    through the same Optimizer as the C++ blocks, one Python call per evaluation (slower than
    C++). An exception raised inside stops the solve and solve() raises it.

    To be verified between the instances (Problem.solve checks every solution on a fine grid and
    repairs it), define on_grid(self, grid) -> a new block of the same rows on grid.tspan (a
    raptor.Regrid: grid.trajectory(t) and grid.dynamics(d) give the counterparts of the
    trajectories and dynamics the block uses, shared with the other blocks; grid.instance(t, i)
    maps an instance). Without it the block is left out of that check and named in
    result.fine_grid.unverified (with a RuntimeWarning); repairs keep it as it is. For the
    repair to know where a failing row lies in time, define row_instance(self, k) -> the
    instance (index into the trajectory's tspan) row k samples (-1: none); row_description(self,
    k) -> str names it in reports.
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
    hessian(z) -> (L, L). Same rules as Constraint; on_grid(self, grid) is optional (a repair
    keeps a cost without it as it is: a cost is a function of z on any grid)."""

    def __init__(self, name, varLength):
        self.name = name
        self.varLength = varLength
        self._block = _make_python_cost(self, name, varLength)


def _cpp(block):
    return block._block if isinstance(block, (Constraint, Cost)) else block


class Problem:
    """A trajectory optimization problem composed of blocks.

    Either imperatively (set_trajectory, add_constraint, add_cost, initial_guess, z_lower,
    z_upper), or with build(problem, tspan), a function that does those on a grid of instants.
    Either way solve() verifies the solution on a fine grid and repairs it (re-solves with
    instances added where rows fail between instances): imperatively, the library rebuilds the
    blocks on the other grids itself (every raptor class can; a Python block that defines
    on_grid joins); with build, build is called for each grid instead. What could not be
    checked is in result.fine_grid.unverified and raises a RuntimeWarning.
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

    def solve(self, ipopt_options=None, quiet=True, repair=True, repair_rounds=4, samples=1000,
              certify=False):
        """Solves with Ipopt (RAPTOR's settings; ipopt_options: any Ipopt option by name, and
        linear_solver 'raptor' or 'mumps'); returns a result with solution, status, success,
        objective, iterations, solve_time, max_violation (and its block and row), feasible,
        blocks (per-block worst violation), fine_grid (the verification's verdict) and more.
        The GIL is released while Ipopt runs. certify=True: the repaired solution is then
        certified for every t and re-solved where a family is violated (RepairSettings::certify;
        result.certification is its report, as certify() returns, and result.certify_rounds
        the re-solves it took)."""
        result = self._problem.solve(dict(ipopt_options or {}), quiet, repair, repair_rounds,
                                     samples, certify)
        _warn_unverified(result)
        return result

    def verify_on_fine_grid(self, z, samples=1000):
        """Every block evaluated at z on `samples` uniform instants (needs build)."""
        return self._problem.verify_on_fine_grid(z, samples)

    def certify(self, z, max_depth=40, max_subintervals=100000, extremum_tolerance=1e-9,
                clearance_tolerance=5e-4, torque_tolerance=1e-2, torque_relative_tolerance=5e-3):
        """Certifies z for every t in [0, T] (Certification/README.md): per block and family a
        verdict 'certified' (with a rigorous margin), 'violated' (time, value, bound) or
        'undecided' (the interval, or the reason: no interval method for that block yet).
        The tolerances are CertifySettings' (how tightly the smallest margins are refined).
        Returns a namespace: certified, summary, duration, subintervals, seconds, families."""
        return self._problem.certify(np.asarray(z, dtype=float), max_depth, max_subintervals,
                                     extremum_tolerance, clearance_tolerance, torque_tolerance,
                                     torque_relative_tolerance)


def _warn_unverified(result):
    """A RuntimeWarning when something was left unverified between the instances."""
    if result.unverified:
        warnings.warn(f"raptor: {result.unverified}", RuntimeWarning, stacklevel=3)


def plan(task, instances=0, duration=0.0, quiet=True, ipopt_options=None, repair=True,
         samples=1000):
    """Solves a URDF planner task (Examples/URDF/README.md): a YAML file's path or the same as
    a dict. Returns the solve result with samples (t, q, q_d, q_dd, tau on `samples` uniform
    instants), joint_names, model, duration and warnings."""
    options = dict(ipopt_options or {})
    if isinstance(task, dict):
        # Sent as YAML flow text (JSON-like, with .inf / .nan, which JSON lacks); relative paths
        # are relative to the working directory.
        result = _plan_text(_to_yaml(task, "task"), os.path.join(os.getcwd(), "<dict>"),
                            instances, duration, quiet, options, repair, samples)
    else:
        result = _plan_file(os.fspath(task), instances, duration, quiet, options, repair, samples)
    _warn_unverified(result)
    return result


def _to_yaml(value, where):
    """A task dict as YAML flow text: numbers of any kind (Python, NumPy scalars and arrays;
    infinities as .inf, NaN as .nan, which the planner refuses naming its key), strings, bools,
    lists, tuples and dicts."""
    if isinstance(value, dict):
        return "{" + ", ".join(json.dumps(str(k)) + ": " + _to_yaml(v, f"{where}.{k}")
                               for k, v in value.items()) + "}"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if x != x:
            return ".nan"
        if x in (float("inf"), float("-inf")):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    if isinstance(value, np.ndarray):
        return _to_yaml(value.tolist(), where)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_to_yaml(v, f"{where}[{i}]") for i, v in enumerate(value)) + "]"
    if hasattr(value, "__fspath__"):
        return json.dumps(os.fspath(value))
    raise TypeError(f"{where}: {value!r} is not a number, list, string or dict")


def load_planning_scene(scene):
    """A MoveIt planning scene (Planning/README.md) from a YAML file's path or the same as a dict
    (moveit_msgs/PlanningScene's fields: world.collision_objects, allowed_collision_matrix, ...)."""
    if isinstance(scene, dict):
        return parse_planning_scene(_to_yaml(scene, "scene"), "<dict>")
    return read_planning_scene(os.fspath(scene))


def make_motion_planner(robot, srdf, dynamics=None, meshes=None, locks=None,
                        acceleration_limits=None, settings=None, **options):
    """A MotionPlanner for MoveIt scenes and requests (Planning/README.md, 'Motion planning')
    from a robot URDF (its collision spheres, or meshes covered by spheres), its SRDF, and
    optionally a dynamics URDF (torque limits), a mesh URDF every check is made on, locked
    dynamics joints {name: value} and acceleration limits (default: the known ones). Settings:
    a MotionPlannerSettings, or its fields as keywords (threads=2, time_limit=5, ...). Returns a
    MotionPlannerSetup: planner, notes (warnings, locked joints), description."""
    settings = settings or MotionPlannerSettings()  # noqa: F405
    for name, value in options.items():
        if not hasattr(settings, name):
            raise TypeError(f"make_motion_planner: unknown setting {name!r}")
        setattr(settings, name, value)
    accelerations = np.zeros(0) if acceleration_limits is None else \
        np.asarray(acceleration_limits, dtype=float)
    return _make_motion_planner(os.fspath(robot), os.fspath(srdf),
                                os.fspath(dynamics) if dynamics else "",
                                os.fspath(meshes) if meshes else "",
                                dict(locks or {}), accelerations, settings)


def _motion_plan(self, scene, request, samples=1000):
    """Plans a MoveIt scene and request (each a YAML file's path, the same as a dict, or a loaded
    PlanningScene / MotionPlanRequest). Returns a MotionPlan: success, failure, duration,
    plan_time, min_clearance, the limit ratios, path_length, max_jerk, seed, ... and, when it
    succeeded, samples: a dict of t (samples,) and q, q_d, q_dd, tau (samples, joints), joints in
    plan.joint_order (the request's goal order)."""
    if not isinstance(scene, PlanningScene):  # noqa: F405
        scene = load_planning_scene(scene)
    if not isinstance(request, MotionPlanRequest):  # noqa: F405
        request = load_motion_plan_request(request)
    result = self._plan(scene, request)
    result.samples = self._sample(result, samples) if result.success else None
    return result


MotionPlanner.plan = _motion_plan  # noqa: F405


def load_motion_plan_request(request):
    """A MoveIt motion plan request from a YAML file's path or the same as a dict."""
    if isinstance(request, dict):
        return parse_motion_plan_request(_to_yaml(request, "request"), "<dict>")
    return read_motion_plan_request(os.fspath(request))
