#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""FK and IK batches of 10,000 UR5 configurations through Python and in the C++ loop, side by side.

    cmake -S . -B build -DREULEAUX_BUILD_BENCHMARKS=ON ... && cmake --build build
    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py build/bench/bench_batch

Both run on the same configurations (written to a file the C++ benchmark reads through
REULEAUX_BATCH_Q), one thread each; the Python times are the median of 20 calls (chain.fk(q),
chain.ik_batch(T)), the C++ times the median of Google Benchmark's 5 repetitions.
"""

import json
import statistics
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import reuleaux

N = 10_000
REPEATS = 20


def median_time(f, *args):
    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        f(*args)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else "build/bench/bench_batch"
    shared = pathlib.Path(os.environ.get("REULEAUX_SHARED_DIR", "../shared")) / "robots"
    arm = reuleaux.Robot.from_urdf(str(shared / "ur5" / "ur5.urdf")).chain(
        "base_link", "tool0", collision=False)
    rng = np.random.default_rng(1)
    lo, hi = np.maximum(arm.lower, -np.pi), np.minimum(arm.upper, np.pi)
    q = lo + (hi - lo) * rng.random((N, arm.dof))
    T = arm.fk(q)

    py_fk = median_time(arm.fk, q)
    py_ik = median_time(arm.ik_batch, T)
    solutions = len(arm.ik_batch(T).solutions)

    with tempfile.NamedTemporaryFile(suffix=".bin") as f:
        f.write(np.ascontiguousarray(q, dtype=np.float64).tobytes())
        f.flush()
        out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_repetitions=5",
                              "--benchmark_report_aggregates_only=true"],
                             env={**os.environ, "REULEAUX_BATCH_Q": f.name}, check=True,
                             capture_output=True, text=True).stdout
    cpp = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            cpp[b["run_name"]] = b["real_time"] / 1e3  # ms -> s
            if b["run_name"] == "BM_IkBatch":
                assert int(b["solutions"]) == solutions, "C++ and Python found different solutions"

    print(f"UR5, batches of {N}, one thread; load average {os.getloadavg()[0]:.2f}")
    print(f"{'batch':<10}{'C++ loop (ms)':>15}{'Python (ms)':>14}{'Python / C++':>14}")
    for name, py in (("BM_FkBatch", py_fk), ("BM_IkBatch", py_ik)):
        c = cpp[name]
        print(f"{name[3:]:<10}{c * 1e3:>15.3f}{py * 1e3:>14.3f}{py / c:>14.3f}")


if __name__ == "__main__":
    main()
