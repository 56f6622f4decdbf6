"""Microseconds per call of raptor's bindings against the same C++ call, in one run (the ratio
is what counts on a shared machine). Gen3, random states.

    PYTHONPATH=build/python python3 benchmarks/python_call_overhead.py build
"""
import json
import os
import subprocess
import sys
import timeit

import numpy as np
import raptor

build = sys.argv[1] if len(sys.argv) > 1 else "build"
model = raptor.Model.from_urdf(raptor.kinova.urdf)
q, v, a, lam = np.random.default_rng(1).uniform(-1, 1, (4, 7))
rnea = raptor.Rnea(model)
second = raptor.RneaSecondDerivatives(model)
fk = raptor.FrameKinematics(model, "end_effector_link")
cases = {
    "rnea: raptor.rnea(model, q, v, a) (allocates a solver)": lambda: raptor.rnea(model, q, v, a),
    "rnea: Rnea.compute(q, v, a), reused": lambda: rnea.compute(q, v, a),
    "rnea: Rnea.compute + .tau (a NumPy copy)": lambda: (rnea.compute(q, v, a), rnea.tau),
    "weighted Hessian: compute_weighted, reused": lambda: second.compute_weighted(q, v, a, lam),
    "FK with Jacobian: compute(q), reused": lambda: fk.compute(q, True),
}
python_us = {}
for name, call in cases.items():
    runs = timeit.repeat(call, number=20000, repeat=5)
    python_us[name] = min(runs) / 20000 * 1e6

cpp_us = {}
exe = os.path.join(build, "benchmarks", "raptor_benchmarks")
if os.path.exists(exe):
    out = subprocess.run([exe, "--benchmark_filter=BM_Rnea$|BM_RneaWeightedHessian$|BM_FrameJacobian$",
                          "--benchmark_format=json", "--benchmark_repetitions=5",
                          "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
            cpp_us[b["run_name"]] = b["real_time"] * scale
cpp_of = {"rnea": "BM_Rnea", "weighted Hessian": "BM_RneaWeightedHessian", "FK with Jacobian": "BM_FrameJacobian"}
print(f"{'call':<58} {'Python (us)':>11} {'C++ (us)':>9} {'overhead (us)':>14}")
for name, us in python_us.items():
    cpp = cpp_us.get(cpp_of[name.split(':')[0]])
    extra = f"{us - cpp:14.2f}" if cpp is not None else f"{'':>14}"
    print(f"{name:<58} {us:11.2f} {cpp if cpp is not None else float('nan'):9.2f} {extra}")
