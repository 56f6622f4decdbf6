# raptor.batch on a dask.distributed LocalCluster of 2 worker processes: the same results as a
# serial run, a worker killed in the middle of the batch, a rerun that resumes, errors as
# entries, and the command line.
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import raptor
import raptor.batch as batch
from conftest import BUILD, GEN3, SOURCE

distributed = pytest.importorskip("distributed")  # Debian python3-distributed (.ci/install-deps)
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")

MBM = os.path.join(SOURCE, "benchmarks", "data", "motionbenchmaker", "panda")
PROBLEMS = os.path.join(BUILD, "motionbenchmaker", "problems")
# Problems the planner solves in a fraction of a second each (the straight-line seed).
FAST = ["bookshelf_small_panda/0001", "bookshelf_small_panda/0003", "box_panda/0002",
        "box_panda/0003", "table_pick_panda/0001", "table_pick_panda/0003"]


def kinova_swing(angle):
    """A raptor.Problem built on the worker (a CallableProblem): the Gen3 turns joint 1 by
    `angle` rest to rest in 1 s within its limits, minimum jerk."""
    model = raptor.Model.from_urdf(GEN3)
    K = raptor.kinova
    traj = raptor.Polynomial(1.0, 12, 7, raptor.Chebyshev, 5)
    q0 = np.array([0, 0.8, 0, 1.5, 0, 0.8, 0])
    problem = raptor.Problem()
    problem.set_trajectory(traj)
    problem.add_constraint(raptor.JointLimits(traj, K.joint_limits_lower, K.joint_limits_upper))
    problem.add_constraint(raptor.VelocityLimits(traj, -model.velocity_limits,
                                                 model.velocity_limits))
    problem.add_constraint(raptor.TrajectoryInitialConstraints(traj, q0, np.zeros(7),
                                                               np.zeros(7)))
    goal = q0.copy()
    goal[0] += angle
    problem.add_constraint(raptor.TrajectoryTerminalConstraints(traj, goal, np.zeros(7),
                                                                np.zeros(7)))
    problem.add_cost(raptor.MinimizeJerk(traj), 1e-4)
    problem.initial_guess = np.zeros(traj.varLength)
    return problem


def broken_problem():
    raise ValueError("this problem cannot be built")


def crashing_problem():
    os.kill(os.getpid(), signal.SIGKILL)  # as a crash in C++ would end the worker's process


@pytest.fixture(scope="module")
def problems():
    planner = batch.Planner(os.path.join(MBM, "panda_spherized.urdf"),
                            os.path.join(MBM, "panda.srdf"),
                            dynamics=os.path.join(SOURCE, "Robots", "franka-panda", "panda.urdf"),
                            # No deadline in reach, the plan's or a seed's (3 s by default,
                            # which a loaded machine can reach): deterministic.
                            time_limit=120.0, seed_time_limit=120.0)
    moveit = [p for p in batch.moveit_problems(PROBLEMS, planner, limit=3) if p.name in FAST]
    assert [p.name for p in moveit] == FAST
    tasks = batch.task_problems([os.path.join(SOURCE, "Examples", "URDF", "tasks",
                                              "kinova_gen3.yaml")])
    return moveit + tasks + [batch.CallableProblem("kinova_swing", kinova_swing, 0.6),
                             batch.CallableProblem("broken", broken_problem)]


@pytest.fixture(scope="module")
def serial(problems, tmp_path_factory):
    output = tmp_path_factory.mktemp("serial")
    return batch.run(problems, output, workers=0, progress=False)


def read_entries(output):
    with open(os.path.join(output, "summary.json")) as f:
        return json.load(f)["entries"]


def test_serial_results_and_errors_as_entries(serial, problems):
    statuses = {e["name"]: e["status"] for e in serial.entries}
    assert list(statuses) == [p.name for p in problems]
    assert all(statuses[name] == "solved" for name in FAST + ["kinova_gen3", "kinova_swing"])
    broken = serial.entries[-1]
    assert broken["status"] == "error" and "ValueError: this problem cannot be built" in \
        broken["error"]
    # The files: a trajectory CSV in the examples' layout and a JSON report per problem.
    table = np.loadtxt(os.path.join(serial.output, "box_panda", "0002.csv"), delimiter=",",
                       skiprows=1)
    assert table.shape == (1000, 29)
    report = serial.entries[FAST.index("box_panda/0002")]["report"]
    assert table[-1, 0] == pytest.approx(report["motion_time_s"], rel=1e-9)
    np.testing.assert_allclose(table[[0, -1], 8:15], 0.0, atol=1e-9)  # rest to rest
    swing = np.loadtxt(os.path.join(serial.output, "kinova_swing.csv"), delimiter=",",
                       skiprows=1)
    assert swing.shape == (1000, 22)  # t, q, q_d, q_dd: a Problem has no dynamics to report
    assert swing[-1, 1] == pytest.approx(0.6, abs=1e-6)
    assert not os.path.exists(os.path.join(serial.output, "broken.csv"))
    assert [e["name"] for e in read_entries(serial.output)] == [p.name for p in problems]
    with open(os.path.join(serial.output, "summary.md")) as f:
        assert "| box_panda | 2 | 100.0 |" in f.read()


def killing_the_busiest_worker(client, killed):
    """on_result: at the first result, SIGKILL a worker process that is running a task."""
    def on_result(entry, done, total):
        if killed:
            return
        processing = client.processing()
        pids = client.run(os.getpid)
        busy = [address for address, keys in processing.items() if keys] or list(pids)
        address = busy[0]
        killed.update(pid=pids[address], tasks=list(processing.get(address, [])))
        os.kill(pids[address], signal.SIGKILL)
    return on_result


def test_a_local_cluster_matches_serial_survives_a_killed_worker_and_resumes(
        serial, problems, tmp_path):
    from dask.distributed import Client, LocalCluster
    output = tmp_path / "dask"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        killed = {}
        summary = batch.run(problems, output, client=client, progress=False,
                            on_result=killing_the_busiest_worker(client, killed))
        assert killed["tasks"], "the killed worker was running a task"
        # Every problem exactly once, the killed worker's task finished by another process.
        names = [e["name"] for e in read_entries(output)]
        assert names == [p.name for p in problems]
        assert summary.planned == len(problems) and summary.skipped == 0
        rerun = [e for e in summary.entries if any(
            key.startswith(f"raptor-{e['name'].replace('/', ':')}-") for key in killed["tasks"])]
        assert len(rerun) == len(killed["tasks"])
        for entry in rerun:
            assert entry["worker"] is not None and \
                not entry["worker"].endswith(f":{killed['pid']}"), entry
        # The same verdicts and trajectories as the serial run.
        for ours, theirs in zip(summary.entries, serial.entries):
            assert ours["status"] == theirs["status"], ours["name"]
            if ours["status"] == "solved":
                a = np.loadtxt(os.path.join(output, ours["name"] + ".csv"), delimiter=",",
                               skiprows=1)
                b = np.loadtxt(os.path.join(serial.output, ours["name"] + ".csv"),
                               delimiter=",", skiprows=1)
                np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9, err_msg=ours["name"])
        assert summary.entries[-1]["error"].startswith("ValueError: this problem cannot be built")

        # The workers run under the nanny's MALLOC_TRIM_THRESHOLD_ and had glibc's thresholds
        # restored before their first plan (benchmarks/README.md, "Batches on Dask").
        state = client.run(lambda: (os.environ.get("MALLOC_TRIM_THRESHOLD_"),
                                    sys.modules["raptor.batch"]._malloc_tuned
                                    if "raptor.batch" in sys.modules else None))
        assert all(value[0] is not None for value in state.values())
        assert any(value[1] for value in state.values())
        # A rerun plans nothing again; with one result removed, that one alone.
        again = batch.run(problems, output, client=client, progress=False)
        assert again.planned == 0 and again.skipped == len(problems)
        os.remove(output / "box_panda" / "0003.json")
        planned = []
        again = batch.run(problems, output, client=client, progress=False,
                          on_result=lambda entry, done, total: planned.append(entry["name"]))
        assert planned == ["box_panda/0003"] and again.skipped == len(problems) - 1
        # retry_errors reruns the problem that raised, and only it.
        planned.clear()
        batch.run(problems, output, client=client, progress=False, retry_errors=True,
                  on_result=lambda entry, done, total: planned.append(entry["name"]))
        assert planned == ["broken"]
    # The same folder with other settings is refused, naming the file.
    with pytest.raises(raptor.RaptorError, match=r"0001\.json holds a result for a different"):
        batch.run(problems, output, workers=0, samples=500, progress=False)


def test_a_problem_that_kills_its_workers_is_an_entry(tmp_path):
    import dask
    # The LocalCluster run() makes itself (workers=1), its scheduler in this process.
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        summary = batch.run([batch.CallableProblem("crash", crashing_problem)], tmp_path,
                            workers=1, progress=False)
    entry = summary.entries[0]
    assert entry["status"] == "error" and entry["error"].startswith("KilledWorker"), entry
    assert read_entries(tmp_path)[0]["name"] == "crash"


def test_bad_batches_are_refused(problems, tmp_path):
    with pytest.raises(raptor.RaptorError, match="both named 'box_panda/0002'"):
        batch.run([problems[2], problems[2]], tmp_path, workers=0, progress=False)
    with pytest.raises(raptor.RaptorError, match="give planner="):
        batch.run([("scene0001.yaml", "request0001.yaml")], tmp_path, workers=0)
    with pytest.raises(TypeError, match="unknown setting 'thread'"):
        batch.Planner(os.path.join(MBM, "panda_spherized.urdf"), os.path.join(MBM, "panda.srdf"),
                      thread=2)
    with pytest.raises(raptor.RaptorError, match="no sceneNNNN.yaml"):
        batch.moveit_problems(tmp_path, problems[0].planner)


def test_the_command_line_on_a_scheduler_started_as_the_readme_says(tmp_path):
    # python/README.md, "Several machines": `dask scheduler`, `dask worker ADDRESS --nworkers N
    # --nthreads 1`, then the batch pointed at the scheduler (here all on this machine).
    dask = shutil.which("dask")
    if dask is None:
        pytest.skip("no `dask` command (Debian python3-distributed)")
    address_file = str(tmp_path / "scheduler.json")
    scheduler = subprocess.Popen([dask, "scheduler", "--port", "0", "--dashboard-address", ":0",
                                  "--scheduler-file", address_file],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = None
    try:
        for _ in range(300):
            if os.path.isfile(address_file):
                break
            time.sleep(0.1)
        with open(address_file) as f:
            address = json.load(f)["address"]
        worker = subprocess.Popen([dask, "worker", address, "--nworkers", "2", "--nthreads", "1",
                                   "--no-dashboard"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        output = tmp_path / "cli"
        command = [sys.executable, "-m", "raptor.batch", PROBLEMS, str(output), "--robot",
                   os.path.join(MBM, "panda_spherized.urdf"), "--srdf",
                   os.path.join(MBM, "panda.srdf"), "--families", "table_pick_panda",
                   "--max-problems", "2", "--scheduler", address, "--time-limit", "120"]
        run = subprocess.run(command, capture_output=True, text=True, timeout=300)
    finally:
        for process in (worker, scheduler):
            if process is not None:
                process.terminate()
                process.wait(timeout=30)
    assert run.returncode == 0, run.stderr
    assert "raptor.batch: 2 problems: 2 solved, 0 failed, 0 errors; 2 planned in" in run.stdout
    assert "plans/s" in run.stdout and "100%" in run.stderr  # tqdm's bar
    with open(output / "summary.json") as f:
        summary = json.load(f)
    assert address in summary["setup"]["engine"]
    assert os.path.isfile(output / "table_pick_panda" / "0001.csv")
    # The rerun needs no scheduler at all: everything is done.
    command[command.index("--scheduler") + 1] = "tcp://127.0.0.1:9"
    again = subprocess.run(command, capture_output=True, text=True)
    assert "0 planned in" in again.stdout and "2 done before" in again.stdout, again.stderr
    missing = subprocess.run([sys.executable, "-m", "raptor.batch", PROBLEMS, str(output)],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "--robot, --srdf" in missing.stderr
