"""raptor.batch: plan many problems on a dask.distributed cluster, resumable, losing nothing.

    import raptor.batch as batch
    planner = batch.Planner("panda_spherized.urdf", "panda.srdf", dynamics="panda.urdf")
    problems = batch.moveit_problems("problems/", planner)      # MoveIt scene/request pairs
    summary = batch.run(problems, "out/", workers=2)            # a LocalCluster of 2 processes
    summary = batch.run(problems, "out/", scheduler="tcp://head:8786")  # any running scheduler

Problems are plain, picklable descriptions: MoveItProblem (a MoveIt scene and request, planned
by a Planner recipe), TaskProblem (a URDF-planner task: a dict or a YAML file) and
CallableProblem (a picklable callable that builds a raptor.Problem, or returns a task dict).
run() also takes them undescribed: (scene, request) tuples, task dicts, task file paths and
callables. Each runs as one Dask task (one solve per worker thread, LocalCluster workers are
processes); a worker builds each Planner once and keeps it (a MotionPlanner is immutable and
its plan() is const, so no result depends on what ran before it on that worker).

Results stream to the output folder as they come back, written by this (the client's) process,
so workers need the robot files but not the output folder: OUTPUT/<name>.json (the report) and,
when there is a trajectory, OUTPUT/<name>.csv (t, q1..qn, q_d1..q_dn, q_dd1..q_ddn[, tau1..taun],
the examples' layout). A rerun with the same folder skips every problem whose JSON is there and
was made from the same problem and settings (a fingerprint; a different one is an error, never
a silent mix). A worker that dies has its tasks rerun on the others (Dask's scheduler; a task
whose worker died each of the 1 + distributed.scheduler.allowed-failures (default 3) times it
ran is an entry with the KilledWorker error); a problem that raises is an entry with the
exception's text; a task the cluster lost otherwise is 'not run' and planned by a rerun. At the end OUTPUT/summary.json, summary.csv and
summary.md list every problem exactly once, in the order given.

Command line: python3 -m raptor.batch PROBLEMS OUTPUT [--scheduler ADDRESS] [--workers N] ...
(python/README.md, "Batches on a cluster").
"""
import argparse
import csv
import hashlib
import json
import math
import os
import pickle
import socket
import sys
import time
import traceback
import uuid

import numpy as np

import raptor

__all__ = ["Planner", "MoveItProblem", "TaskProblem", "CallableProblem", "moveit_problems",
           "task_problems", "problems_from_path", "run", "solve", "Summary", "main"]

SUMMARY_FIELDS = ["name", "kind", "status", "success", "plan_time_s", "motion_time_s",
                  "path_length", "max_jerk", "min_clearance_m", "torque_ratio", "seeds_tried",
                  "seed", "objective", "iterations", "worker", "failure", "error"]


def _fingerprint(value):
    """sha256 of a canonical JSON form: the same problem and settings give the same digest on
    every machine and every run."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def _read_text(path, what):
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        raise raptor.RaptorError(f"raptor.batch: {what} {path}: {e.strerror}") from None


def _plain(value):
    """Settings and reports as JSON-able values (NumPy arrays and scalars to lists and floats)."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        x = float(value)
        return x if math.isfinite(x) else repr(x)  # JSON has no infinity: "inf", "nan"
    return value


class Planner:
    """A recipe for a MotionPlanner, built on the worker (the C++ planner itself is not
    picklable): raptor.make_motion_planner's arguments, paths as the workers see them, and
    MotionPlannerSettings fields as keywords. threads defaults to 1: the batch's parallelism is
    Dask's (one solve per worker thread)."""

    def __init__(self, robot, srdf, dynamics=None, meshes=None, locks=None,
                 acceleration_limits=None, **settings):
        self.robot = os.path.abspath(os.fspath(robot))
        self.srdf = os.path.abspath(os.fspath(srdf))
        self.dynamics = os.path.abspath(os.fspath(dynamics)) if dynamics else None
        self.meshes = os.path.abspath(os.fspath(meshes)) if meshes else None
        self.locks = {str(k): float(v) for k, v in dict(locks or {}).items()}
        self.acceleration_limits = None if acceleration_limits is None else \
            [float(a) for a in acceleration_limits]
        self.settings = {"threads": 1}
        self.settings.update(settings)
        defaults = raptor.MotionPlannerSettings()
        for name in self.settings:
            if not hasattr(defaults, name):
                raise TypeError(f"raptor.batch.Planner: unknown setting {name!r}")

    def describe(self):
        return {"robot": self.robot, "srdf": self.srdf, "dynamics": self.dynamics,
                "meshes": self.meshes, "locks": self.locks,
                "acceleration_limits": self.acceleration_limits,
                "settings": _plain(self.settings)}

    def key(self):
        return _fingerprint(self.describe())

    def build(self):
        return raptor.make_motion_planner(self.robot, self.srdf, dynamics=self.dynamics,
                                          meshes=self.meshes, locks=self.locks,
                                          acceleration_limits=self.acceleration_limits,
                                          **self.settings)

    def __repr__(self):
        return f"raptor.batch.Planner({os.path.basename(self.robot)}, {self.settings})"


# The planners this worker process has built, by Planner.key(); see the module's docstring.
_planners = {}


def _planner(recipe):
    key = recipe.key()
    if key not in _planners:
        _planners[key] = recipe.build().planner
    return _planners[key]


class MoveItProblem:
    """A MoveIt scene and request (file paths, read here and sent as text, or dicts) planned by
    a Planner. name: the output's relative path without extension ("box_panda/0001")."""
    kind = "moveit"

    def __init__(self, name, scene, request, planner):
        if not isinstance(planner, Planner):
            raise TypeError(f"raptor.batch.MoveItProblem {name!r}: planner must be a "
                            f"raptor.batch.Planner, got {type(planner).__name__}")
        self.name = name
        self.planner = planner
        self.scene_text, self.scene_source = self._text(scene, "scene")
        self.request_text, self.request_source = self._text(request, "request")

    def _text(self, value, what):
        if isinstance(value, dict):
            return raptor._to_yaml(value, what), f"<{self.name} {what} dict>"
        path = os.fspath(value)
        return _read_text(path, f"{self.name}: {what}"), path

    def describe(self):
        return {"kind": self.kind, "scene": self.scene_text, "request": self.request_text,
                "planner": self.planner.describe()}

    def solve(self, samples):
        planner = _planner(self.planner)
        scene = raptor.parse_planning_scene(self.scene_text, self.scene_source)
        request = raptor.parse_motion_plan_request(self.request_text, self.request_source)
        plan = planner.plan(scene, request, samples=samples)
        family, _, problem_id = self.name.rpartition("/")
        report = {
            "family": family, "id": problem_id, "success": bool(plan.success),
            "failure": None if plan.success else plan.failure,
            "plan_time_s": plan.plan_time,
            "motion_time_s": plan.duration if plan.success else None,
            "path_length": plan.path_length if plan.success else None,
            "max_jerk": plan.max_jerk if plan.success else None,
            "min_clearance_m": plan.min_clearance if plan.success else None,
            "torque_ratio": plan.torque_ratio if plan.success else None,
            "velocity_ratio": plan.velocity_ratio if plan.success else None,
            "acceleration_ratio": plan.acceleration_ratio if plan.success else None,
            "seeds_tried": plan.seeds_tried, "seed": plan.seed,
            "joint_order": list(plan.joint_order), "warnings": list(plan.warnings),
            "degree": plan.degree, "control_points": plan.control_points,
            "z": plan.z if plan.success else None,
        }
        return report, plan.samples


class TaskProblem:
    """A URDF-planner task (Examples/URDF/README.md): a YAML/JSON file (read here and sent as
    text; its relative paths stay relative to the file's folder, as the workers see it) or a
    dict (relative paths: to the worker's working directory). Planned by raptor.plan."""
    kind = "task"

    def __init__(self, name, task, **plan_options):
        self.name = name
        self.plan_options = plan_options
        if isinstance(task, dict):
            self.text, self.source = raptor._to_yaml(task, "task"), \
                os.path.join(os.getcwd(), "<dict>")
        else:
            self.source = os.path.abspath(os.fspath(task))
            self.text = _read_text(self.source, f"{name}: task")

    def describe(self):
        return {"kind": self.kind, "task": self.text, "source": self.source,
                "options": _plain(self.plan_options)}

    def solve(self, samples):
        options = dict(self.plan_options)
        result = raptor._plan_text(self.text, self.source, options.pop("instances", 0),
                                   options.pop("duration", 0.0), options.pop("quiet", True),
                                   dict(options.pop("ipopt_options", {})),
                                   options.pop("repair", True), samples)
        if options:
            raise TypeError(f"raptor.batch.TaskProblem {self.name!r}: unknown plan options "
                            f"{sorted(options)}")
        s = result.samples
        return _problem_report(result, joint_names=list(result.joint_names),
                               warnings=list(result.warnings), duration=result.duration), \
            {"t": s.t, "q": s.q, "q_d": s.q_d, "q_dd": s.q_dd, "tau": s.tau}


class CallableProblem:
    """A picklable callable run on the worker: build(*args) returns a raptor.Problem (solved
    with Problem.solve(), trajectory sampled at `samples` uniform instants: t, q, q_d, q_dd) or
    a task dict (planned like a TaskProblem). Its fingerprint is its pickle: a module-level
    function is pickled by name, so editing its body does not make finished results stale."""
    kind = "callable"

    def __init__(self, name, build, *args):
        if not callable(build):
            raise TypeError(f"raptor.batch.CallableProblem {name!r}: {build!r} is not callable")
        self.name = name
        self.build = build
        self.args = args

    def describe(self):
        try:
            data = pickle.dumps((self.build, self.args), protocol=4)
        except Exception:
            import cloudpickle  # what Dask sends lambdas and closures with
            data = cloudpickle.dumps((self.build, self.args), protocol=4)
        return {"kind": self.kind, "pickle": hashlib.sha256(data).hexdigest()}

    def solve(self, samples):
        built = self.build(*self.args)
        if isinstance(built, dict):
            return TaskProblem(self.name, built).solve(samples)
        if not isinstance(built, raptor.Problem):
            raise TypeError(f"raptor.batch.CallableProblem {self.name!r}: the callable returned "
                            f"{type(built).__name__}, expected a raptor.Problem or a task dict")
        result = built.solve()
        traj = built.trajectory
        t = np.linspace(traj.tspan[0], traj.tspan[-1], samples)
        on_samples = traj.on_grid(t)
        on_samples.compute(result.solution, False, False)
        return _problem_report(result), \
            {"t": t, "q": on_samples.q, "q_d": on_samples.q_d, "q_dd": on_samples.q_dd}


def _problem_report(result, **extra):
    fine = result.fine_grid
    report = {
        "success": bool(result.success and fine.ok), "status": result.status,
        "failure": None if result.success and fine.ok else
        (f"Ipopt: {result.status}" if not result.success else
         f"fine grid: {fine.worst_block} {fine.worst_where} at t = {fine.worst_time:.4g} s "
         f"violated by {fine.worst:.3g}"),
        "objective": result.objective, "iterations": result.iterations_all_rounds,
        "plan_time_s": result.solve_time_all_rounds, "repair_rounds": result.repair_rounds,
        "max_violation": result.max_violation, "fine_grid_ok": bool(fine.ok),
        "fine_grid_worst": fine.worst, "unverified": result.unverified,
        "blocks": result.blocks, "z": result.solution,
    }
    report.update(extra)
    return report


_malloc_tuned = False


def _restore_malloc_thresholds():
    """Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536 (so that they hand
    freed memory back to the OS). Setting it fixes glibc's otherwise dynamic thresholds: every
    allocation over 128 KiB then becomes an mmap/munmap pair, and a plan costs 27 % more
    (benchmarks/batch_throughput.py measured it: 5.8 s against 4.6 s for nine plans). Once per
    worker process, put the thresholds where glibc's dynamic rule ends up on its own: mmap above
    32 MiB (its maximum), trim when 64 MiB are free at the top of the heap."""
    global _malloc_tuned
    if _malloc_tuned or "MALLOC_TRIM_THRESHOLD_" not in os.environ:
        return
    _malloc_tuned = True
    try:
        import ctypes
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return  # not glibc: nothing to restore
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3  # <malloc.h>
    libc.mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024)
    libc.mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024)


def solve(problem, samples=1000):
    """One problem, here: what a worker runs. Returns a plain dict (name, status 'solved' /
    'failed' / 'error', report, trajectory arrays or None, error text, worker, wall time); an
    exception becomes status 'error' with its traceback, never a lost entry."""
    _restore_malloc_thresholds()
    start = time.time()
    entry = {"name": problem.name, "kind": problem.kind, "worker": f"{socket.gethostname()}:"
             f"{os.getpid()}", "report": None, "trajectory": None, "error": None}
    try:
        report, trajectory = problem.solve(samples)
        entry["report"] = _plain(report)
        entry["status"] = "solved" if report["success"] else "failed"
        if trajectory is not None:
            entry["trajectory"] = {k: np.asarray(v, dtype=float) for k, v in trajectory.items()}
    except Exception as e:  # noqa: BLE001: the entry carries it
        entry["status"] = "error"
        entry["error"] = f"{type(e).__name__}: {e}\n{traceback.format_exc()}"
    entry["wall_time_s"] = time.time() - start
    return entry


def moveit_problems(folder, planner, families=None, limit=None):
    """The MoveIt problems of a folder: sceneNNNN.yaml / requestNNNN.yaml pairs in it, or in
    its sub-folders (one per family, MotionBenchMaker's layout), sorted; names "<family>/NNNN"
    ("NNNN" at the top level). families: only these sub-folders; limit: at most this many per
    family."""
    folder = os.fspath(folder)
    if not os.path.isdir(folder):
        raise raptor.RaptorError(f"raptor.batch: {folder}: not a folder")

    def pairs(path, family):
        found = []
        for name in sorted(os.listdir(path)):
            if name.startswith("scene") and name.endswith(".yaml"):
                problem_id = name[len("scene"):-len(".yaml")]
                request = os.path.join(path, f"request{problem_id}.yaml")
                if os.path.isfile(request):
                    found.append(MoveItProblem(f"{family}/{problem_id}" if family else problem_id,
                                               os.path.join(path, name), request, planner))
        return found[:limit] if limit else found

    problems = pairs(folder, "")
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if os.path.isdir(path) and (families is None or name in families):
            problems += pairs(path, name)
    if not problems:
        raise raptor.RaptorError(f"raptor.batch: {folder}: no sceneNNNN.yaml / requestNNNN.yaml "
                                 "pairs in it or in its sub-folders")
    return problems


def task_problems(tasks, **plan_options):
    """URDF-planner tasks: file paths (named by their file name without extension) or dicts
    (named by their 'name' key, else task_NNNN by position)."""
    problems = []
    for k, task in enumerate(tasks):
        if isinstance(task, dict):
            name = str(task.get("name", f"task_{k:04d}"))
            task = {key: value for key, value in task.items() if key != "name"}
        else:
            name = os.path.splitext(os.path.basename(os.fspath(task)))[0]
        problems.append(TaskProblem(name, task, **plan_options))
    return problems


def problems_from_path(path, planner=None, families=None, limit=None):
    """What the command line plans: a folder of MoveIt pairs (needs a planner), a folder of task
    files (*.yaml, *.yml, *.json) or one task file."""
    path = os.fspath(path)
    if os.path.isfile(path):
        return task_problems([path])
    if not os.path.isdir(path):
        raise raptor.RaptorError(f"raptor.batch: {path}: no such file or folder")
    names = os.listdir(path)
    tasks = sorted(os.path.join(path, n) for n in names if n.endswith((".yaml", ".yml", ".json"))
                   and not n.startswith(("scene", "request")))
    has_pairs = any(n.startswith("scene") for n in names) or any(
        os.path.isdir(os.path.join(path, n)) for n in names)
    if has_pairs and planner is not None:
        return moveit_problems(path, planner, families, limit)
    if tasks:
        return task_problems(tasks[:limit] if limit else tasks)
    if has_pairs:
        raise raptor.RaptorError(f"raptor.batch: {path}: MoveIt scene/request pairs need the "
                                 "robot and its SRDF (--robot, --srdf)")
    raise raptor.RaptorError(f"raptor.batch: {path}: no task files (*.yaml, *.yml, *.json) and "
                             "no MoveIt sceneNNNN.yaml / requestNNNN.yaml pairs")


def _as_problems(problems, planner):
    """Undescribed problems become described ones; names must be unique (they are file names)."""
    described = []
    for k, p in enumerate(problems):
        if isinstance(p, (MoveItProblem, TaskProblem, CallableProblem)):
            described.append(p)
        elif isinstance(p, tuple) and len(p) == 2:
            if planner is None:
                raise raptor.RaptorError(f"raptor.batch.run: problem {k} is a (scene, request) "
                                         "pair: give planner=raptor.batch.Planner(...)")
            scene = os.fspath(p[0]) if not isinstance(p[0], dict) else None
            name = f"problem_{k:04d}" if scene is None else \
                os.path.basename(os.path.dirname(os.path.abspath(scene))) + "/" + \
                os.path.basename(scene)[len("scene"):].rsplit(".", 1)[0]
            described.append(MoveItProblem(name, p[0], p[1], planner))
        elif isinstance(p, dict) or isinstance(p, (str, os.PathLike)):
            described += task_problems([p])
            if isinstance(p, dict) and "name" not in p:
                described[-1].name = f"task_{k:04d}"
        elif callable(p):
            described.append(CallableProblem(f"{getattr(p, '__name__', 'callable')}_{k:04d}", p))
        else:
            raise TypeError(f"raptor.batch.run: problem {k} is a {type(p).__name__}: expected a "
                            "MoveItProblem, TaskProblem, CallableProblem, (scene, request), "
                            "task dict, task file or callable")
    seen = {}
    for k, p in enumerate(described):
        if p.name in seen:
            raise raptor.RaptorError(f"raptor.batch.run: problems {seen[p.name]} and {k} are both "
                                     f"named {p.name!r} (names are output file names)")
        if p.name.startswith("/") or ".." in p.name.split("/") or not p.name:
            raise raptor.RaptorError(f"raptor.batch.run: problem {k}: name {p.name!r} must be a "
                                     "relative path inside the output folder")
        seen[p.name] = k
    return described


def _write_atomic(path, write):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    partial = f"{path}.partial-{os.getpid()}"
    with open(partial, "w", newline="") as f:
        write(f)
    os.replace(partial, path)  # a file is there whole or not at all


def _write_trajectory(path, trajectory):
    t = trajectory["t"]
    columns = [t[:, None]]
    header = ["t"]
    for prefix in ("q", "q_d", "q_dd", "tau"):
        if prefix in trajectory:
            values = np.asarray(trajectory[prefix]).reshape(len(t), -1)
            columns.append(values)
            header += [f"{prefix}{k + 1}" for k in range(values.shape[1])]
    table = np.hstack(columns)

    def write(f):
        f.write(",".join(header) + "\n")
        np.savetxt(f, table, fmt="%.10g", delimiter=",")
    _write_atomic(path, write)


class Summary:
    """What run() returns: entries (one per problem, in the order given: name, kind, status,
    fingerprint, report, error, worker, wall_time_s, resumed), planned (solved in this run),
    skipped (done before), wall_time_s, workers (threads), plans_per_s (this run's)."""

    def __init__(self, entries, planned, skipped, wall_time_s, workers, output):
        self.entries = entries
        self.planned = planned
        self.skipped = skipped
        self.wall_time_s = wall_time_s
        self.workers = workers
        self.output = output
        self.plans_per_s = planned / wall_time_s if wall_time_s > 0 else 0.0

    def count(self, status):
        return sum(1 for e in self.entries if e["status"] == status)

    def line(self):
        return (f"raptor.batch: {len(self.entries)} problems: {self.count('solved')} solved, "
                f"{self.count('failed')} failed, {self.count('error')} errors"
                + (f", {self.count('not run')} not run" if self.count("not run") else "")
                + f"; {self.planned} planned in {self.wall_time_s:.1f} s on {self.workers} "
                f"worker thread{'s' if self.workers != 1 else ''} ({self.plans_per_s:.2f} plans/s)"
                + (f", {self.skipped} done before" if self.skipped else ""))


def _summary_row(entry):
    report = entry.get("report") or {}
    row = {"name": entry["name"], "kind": entry["kind"], "status": entry["status"],
           "worker": entry.get("worker"), "error": (entry.get("error") or "").split("\n")[0]}
    for field in SUMMARY_FIELDS:
        if field not in row:
            row[field] = report.get(field)
    return row


def _percentile(values, p):
    if not values:
        return float("nan")
    values = sorted(values)
    position = (len(values) - 1) * p / 100.0
    low = int(math.floor(position))
    high = min(low + 1, len(values) - 1)
    return values[low] + (values[high] - values[low]) * (position - low)


def _write_summary(output, summary, setup):
    rows = [_summary_row(e) for e in summary.entries]
    document = {"setup": setup, "problems": len(rows), "solved": summary.count("solved"),
                "failed": summary.count("failed"), "errors": summary.count("error"),
                "not_run": summary.count("not run"), "planned_this_run": summary.planned,
                "done_before": summary.skipped, "wall_time_s": summary.wall_time_s,
                "worker_threads": summary.workers, "plans_per_s": summary.plans_per_s,
                "entries": rows}
    _write_atomic(os.path.join(output, "summary.json"),
                  lambda f: json.dump(document, f, indent=1))

    def write_csv(f):
        writer = csv.DictWriter(f, fieldnames=SUMMARY_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
    _write_atomic(os.path.join(output, "summary.csv"), write_csv)

    groups = {}
    for row in rows:
        groups.setdefault(row["name"].rpartition("/")[0] or "(top level)", []).append(row)

    def write_md(f):
        f.write("# raptor.batch summary\n\n" + summary.line() + "\n\n")
        f.write("| group | problems | solved % | failed | errors | plan time mean (s) | median | "
                "98th | motion time mean (s) |\n|---|---|---|---|---|---|---|---|---|\n")
        for group, members in list(groups.items()) + ([("**all**", rows)] if len(groups) > 1
                                                       else []):
            solved = [r for r in members if r["status"] == "solved"]
            plan = [r["plan_time_s"] for r in solved if r["plan_time_s"] is not None]
            motion = [r["motion_time_s"] for r in solved if r["motion_time_s"] is not None]
            f.write(f"| {group} | {len(members)} | {100.0 * len(solved) / len(members):.1f} | "
                    f"{sum(r['status'] == 'failed' for r in members)} | "
                    f"{sum(r['status'] == 'error' for r in members)} | "
                    f"{np.mean(plan) if plan else float('nan'):.3f} | "
                    f"{_percentile(plan, 50):.3f} | {_percentile(plan, 98):.3f} | "
                    f"{np.mean(motion) if motion else float('nan'):.3f} |\n")
        problems = [r for r in rows if r["status"] in ("failed", "error", "not run")]
        if problems:
            f.write("\n## Not solved\n\n")
            for r in problems:
                f.write(f"- {r['name']} ({r['status']}): {r['failure'] or r['error'] or ''}\n")
    _write_atomic(os.path.join(output, "summary.md"), write_md)


def _record(output, problem, fingerprint, entry):
    """A finished entry on disk: the trajectory first, the JSON last (its presence means done)."""
    base = os.path.join(output, problem.name)
    if entry.get("trajectory") is not None:
        _write_trajectory(base + ".csv", entry["trajectory"])
    on_disk = {k: v for k, v in entry.items() if k != "trajectory"}
    on_disk["fingerprint"] = fingerprint
    on_disk["trajectory_file"] = os.path.basename(base) + ".csv" \
        if entry.get("trajectory") is not None else None
    _write_atomic(base + ".json", lambda f: json.dump(on_disk, f, indent=1))
    return on_disk


def _done_before(output, problem, fingerprint, retry_errors):
    path = os.path.join(output, problem.name + ".json")
    if not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            entry = json.load(f)
    except (OSError, ValueError):
        return None  # a file we did not finish writing (atomic writes make this rare): redo
    if entry.get("fingerprint") != fingerprint:
        raise raptor.RaptorError(
            f"raptor.batch: {path} holds a result for a different problem or settings than "
            f"{problem.name!r} now has (fingerprint {str(entry.get('fingerprint'))[:12]} against "
            f"{fingerprint[:12]}): give another output folder, or delete that file to redo it")
    if retry_errors and entry.get("status") == "error":
        return None
    entry["resumed"] = True
    return entry


def run(problems, output, client=None, scheduler=None, workers=None, planner=None,
        samples=1000, progress=True, on_result=None, retry_errors=False, window=None):
    """Plans `problems` (see the module's docstring) into the folder `output`.

    Where: client (a dask.distributed.Client) if given; else scheduler (an address such as
    "tcp://head:8786"); else a LocalCluster of `workers` processes with one thread each (default:
    the machine's cores); workers=0 runs serially in this process, without Dask (the same solve
    function: the reference for "same results"). Problems already done in `output` (same
    fingerprint) are skipped; retry_errors=True reruns those that raised. At most `window` tasks
    are in flight (default: 4 per worker thread, at least 16), so millions of problems do not
    flood the scheduler. on_result(entry, done, total) is called in this process after each
    result is on disk. Returns a Summary; writes summary.json, summary.csv, summary.md."""
    start = time.time()
    problems = _as_problems(list(problems), planner)
    output = os.path.abspath(os.fspath(output))
    os.makedirs(output, exist_ok=True)
    fingerprints = [_fingerprint({"problem": p.describe(), "samples": samples}) for p in problems]
    entries = [None] * len(problems)
    todo = []
    for k, (p, fingerprint) in enumerate(zip(problems, fingerprints)):
        entries[k] = _done_before(output, p, fingerprint, retry_errors)
        if entries[k] is None:
            todo.append(k)
    skipped = len(problems) - len(todo)
    setup = {"samples": samples, "output": output}

    bar = None
    if progress:
        from tqdm import tqdm  # Debian's python3-tqdm
        bar = tqdm(total=len(problems), initial=skipped, unit="plan", dynamic_ncols=True,
                   desc="raptor.batch", file=sys.stderr)
    done = skipped

    def finished(k, entry):
        nonlocal done
        entries[k] = _record(output, problems[k], fingerprints[k], entry)
        done += 1
        if bar is not None:
            bar.update(1)
            bar.set_postfix_str(f"{problems[k].name}: {entry['status']}", refresh=False)
        if on_result is not None:
            on_result(entries[k], done, len(problems))

    own_cluster = None
    threads = 1
    in_flight = {}  # key: (index, future)
    try:
        if not todo:
            setup["engine"] = "none (every problem was done before)"
        elif workers == 0 and client is None and scheduler is None:
            setup["engine"] = "serial (this process)"
            for k in todo:
                finished(k, solve(problems[k], samples))
        else:
            from dask.distributed import Client, LocalCluster, as_completed
            if client is None:
                if scheduler is not None:
                    client = own_cluster = Client(scheduler)
                else:
                    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                           threads_per_worker=1, processes=True,
                                           dashboard_address=None)
                    client = own_cluster = Client(cluster)
            setup["engine_start_s"] = time.time() - start
            threads = max(1, sum(client.nthreads().values()))
            setup["engine"] = f"dask.distributed, scheduler {client.scheduler.address}, " \
                              f"{threads} worker threads at the start"
            from distributed.scheduler import KilledWorker
            limit = window or max(16, 4 * threads)
            pending = iter(todo)
            run_token = uuid.uuid4().hex[:8]  # this run's keys: never an old run's cached result

            def submit(k):
                future = client.submit(solve, problems[k], samples, pure=False,
                                       key=f"raptor-{problems[k].name.replace('/', ':')}-"
                                           f"{fingerprints[k][:8]}-{run_token}")
                in_flight[future.key] = (k, future)
                return future

            stream = as_completed([submit(k) for _, k in zip(range(limit), pending)])
            for future in stream:
                k, _ = in_flight.pop(future.key)
                try:
                    entry = future.result()
                except KilledWorker as error:  # the task ended every worker that ran it
                    entry = {"name": problems[k].name, "kind": problems[k].kind,
                             "status": "error", "report": None, "trajectory": None,
                             "worker": None, "wall_time_s": None,
                             "error": f"KilledWorker: {error} (the task's worker process died "
                                      "each time it ran it: a crash, or out of memory)"}
                except Exception as error:  # noqa: BLE001: the cluster, not the problem
                    # Cancelled, the scheduler lost: not a result, so not written as done; the
                    # summary says why and a rerun plans it.
                    entries[k] = {"name": problems[k].name, "kind": problems[k].kind,
                                  "status": "not run", "report": None,
                                  "error": f"{type(error).__name__}: {error}"}
                    entry = None
                future.release()
                if entry is not None:
                    finished(k, entry)
                following = next(pending, None)
                if following is not None:
                    stream.add(submit(following))
    except KeyboardInterrupt:
        if in_flight:
            client.cancel([future for _, future in in_flight.values()])
        for k, entry in enumerate(entries):
            if entry is None:
                entries[k] = {"name": problems[k].name, "kind": problems[k].kind,
                              "status": "not run", "report": None, "error": "interrupted"}
        summary = Summary(entries, done - skipped, skipped, time.time() - start, threads,
                          output)
        _write_summary(output, summary, setup)
        raise
    finally:
        if bar is not None:
            bar.close()
        if own_cluster is not None:
            cluster = own_cluster.cluster
            own_cluster.close()
            if cluster is not None and scheduler is None:
                cluster.close()
    summary = Summary(entries, done - skipped, skipped, time.time() - start, threads, output)
    _write_summary(output, summary, setup)
    return summary


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m raptor.batch",
        description="Plan a folder of problems on a Dask cluster (python/README.md).")
    parser.add_argument("problems", help="a folder of MoveIt sceneNNNN.yaml / requestNNNN.yaml "
                        "pairs (or of family folders of them), a folder of URDF-planner task "
                        "files, or one task file")
    parser.add_argument("output", help="the output folder (a rerun resumes it)")
    parser.add_argument("--scheduler", help="a running scheduler's address (tcp://host:8786); "
                        "default: a LocalCluster on this machine")
    parser.add_argument("--workers", type=int, help="LocalCluster worker processes (one thread "
                        "each; default: the cores); 0 plans serially in this process")
    parser.add_argument("--robot", help="MoveIt problems: the robot URDF (collision spheres)")
    parser.add_argument("--srdf", help="MoveIt problems: the robot's SRDF")
    parser.add_argument("--dynamics", help="MoveIt problems: the URDF with the dynamics")
    parser.add_argument("--meshes", help="MoveIt problems: the URDF whose meshes are checked")
    parser.add_argument("--time-limit", type=float, help="s per problem (the planner's)")
    parser.add_argument("--families", help="comma-separated family folders to plan")
    parser.add_argument("--max-problems", type=int, help="at most this many per family")
    parser.add_argument("--samples", type=int, default=1000, help="trajectory rows per problem")
    parser.add_argument("--retry-errors", action="store_true", help="rerun problems that raised")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)

    planner = None
    if args.robot or args.srdf:
        if not (args.robot and args.srdf):
            parser.error("--robot and --srdf go together")
        settings = {} if args.time_limit is None else {"time_limit": args.time_limit}
        planner = Planner(args.robot, args.srdf, dynamics=args.dynamics, meshes=args.meshes,
                          **settings)
    try:
        problems = problems_from_path(args.problems, planner,
                                      args.families.split(",") if args.families else None,
                                      args.max_problems)
        summary = run(problems, args.output, scheduler=args.scheduler, workers=args.workers,
                      samples=args.samples, progress=not args.no_progress,
                      retry_errors=args.retry_errors)
    except raptor.RaptorError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(summary.line())
    print(f"summary: {os.path.join(summary.output, 'summary.md')}")
    return 0 if summary.count("error") == 0 and summary.count("not run") == 0 else 1


if __name__ == "__main__":
    # Run as raptor.batch (not __main__) so that Dask pickles its functions by that name.
    from raptor import batch as _batch
    sys.exit(_batch.main())
