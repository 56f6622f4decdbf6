"""Throughput of raptor.batch (python/README.md, "Batches on a cluster"): plans per second on
MotionBenchMaker problems serially in this process, on a LocalCluster of 1 worker and of N
workers (one thread each), and the scheduler's cost per task (no-op tasks through the same
client), all in one run (ratios, not absolute times, are what transfers between machines).

    PYTHONPATH=build/python python3 benchmarks/batch_throughput.py build [--per-family 2]
        [--workers 2] [--meshes]

Cluster start-up is timed apart (it is paid once per batch, not per plan).
"""
import argparse
import json
import os
import shutil
import sys
import tempfile
import time


def noop(x):
    return x


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", help="the build folder (holds motionbenchmaker/problems)")
    parser.add_argument("--per-family", type=int, default=2)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--meshes", action="store_true", help="check on the meshes too")
    parser.add_argument("--noop-tasks", type=int, default=2000)
    args = parser.parse_args()

    import raptor.batch as batch
    from dask.distributed import Client, LocalCluster, as_completed

    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    mbm = os.path.join(source, "benchmarks", "data", "motionbenchmaker", "panda")
    planner = batch.Planner(os.path.join(mbm, "panda_spherized.urdf"),
                            os.path.join(mbm, "panda.srdf"),
                            dynamics=os.path.join(source, "Robots", "franka-panda", "panda.urdf"),
                            meshes=os.path.join(mbm, "panda.urdf") if args.meshes else None,
                            time_limit=10.0)
    problems = batch.moveit_problems(os.path.join(args.build, "motionbenchmaker", "problems"),
                                     planner, limit=args.per_family)
    scratch = tempfile.mkdtemp(prefix="raptor-batch-throughput-")
    rows = []

    def record(label, summary, start_s=None):
        # Busy time: the solves' own wall times summed (what the workers spent planning).
        busy = sum(e["wall_time_s"] for e in summary.entries if e.get("wall_time_s"))
        rows.append({"run": label, "plans": summary.planned, "wall_s": summary.wall_time_s,
                     "plans_per_s": summary.plans_per_s, "solved": summary.count("solved"),
                     "engine_start_s": start_s, "busy_s": busy})
        print(f"{label}: {summary.line()}", flush=True)
        return summary

    serial = record("serial loop", batch.run(problems, os.path.join(scratch, "serial"),
                                             workers=0, progress=False))
    overhead = {}
    for n in sorted({1, args.workers}):
        start = time.time()
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            started = time.time() - start
            summary = record(f"LocalCluster, {n} worker{'s' if n > 1 else ''}",
                             batch.run(problems, os.path.join(scratch, f"dask{n}"),
                                       client=client, progress=False), started)
            same = all(a["status"] == b["status"] for a, b in zip(summary.entries,
                                                                    serial.entries))
            rows[-1]["same_verdicts_as_serial"] = same
            # The scheduler's own cost: no-op tasks, a window of 4 per thread as run() keeps.
            start = time.time()
            window = max(16, 4 * n)
            stream = as_completed([client.submit(noop, k, pure=False) for k in range(window)])
            submitted = window
            for future in stream:
                future.result()
                if submitted < args.noop_tasks:
                    stream.add(client.submit(noop, submitted, pure=False))
                    submitted += 1
            overhead[n] = (time.time() - start) / args.noop_tasks
            print(f"  no-op task round trip on {n} worker(s): {1e3 * overhead[n]:.2f} ms/task",
                  flush=True)
    shutil.rmtree(scratch)

    print(f"\n{len(problems)} MotionBenchMaker problems ({args.per_family} per family, "
          f"{'meshes' if args.meshes else 'spheres'}, time limit 10 s), {os.cpu_count()} cores\n")
    print("| run | plans | solved | wall (s) | plans/s | vs serial | solves' own time summed (s) "
          "| cluster start (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for row in rows:
        start = "" if row["engine_start_s"] is None else f"{row['engine_start_s']:.2f}"
        print(f"| {row['run']} | {row['plans']} | {row['solved']} | {row['wall_s']:.1f} | "
              f"{row['plans_per_s']:.3f} | {row['plans_per_s'] / rows[0]['plans_per_s']:.2f}x | "
              f"{row['busy_s']:.1f} | {start} |")
    for n, seconds in overhead.items():
        print(f"\nscheduler round trip per no-op task, {n} worker(s): {1e3 * seconds:.2f} ms")
    json.dump({"rows": rows, "noop_task_s": overhead}, sys.stderr)
    print(file=sys.stderr)


if __name__ == "__main__":
    main()
