#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""FK and IK batches of 10,000 UR5 configurations through Python and in the C++ loop, side by side.

    cmake -S . -B build -DREULEAUX_BUILD_BENCHMARKS=ON ... && cmake --build build
    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py build/bench/bench_batch

Both run on the same configurations (written to a file the C++ benchmark reads through
REULEAUX_BATCH_Q), one thread each, in alternating rounds: a Google Benchmark run of the C++
loops, then the median of a few calls of chain.fk(q) and chain.ik_batch(T). The ratio printed is
the median over the rounds of Python time / C++ time of the same round.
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
ROUNDS = 7


def python_time(f, *args, calls=3):
    times = []
    for _ in range(calls):
        t0 = time.perf_counter()
        f(*args)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpp_times(bench, q_file):
    """One Google Benchmark run: seconds per batch of each benchmark, and the IK solutions."""
    out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.2"],
                         env={**os.environ, "REULEAUX_BATCH_Q": q_file}, check=True,
                         capture_output=True, text=True).stdout
    runs = json.loads(out)["benchmarks"]
    times = {b["name"]: b["real_time"] / 1e3 for b in runs}  # ms -> s
    solutions = [int(b["solutions"]) for b in runs if b["name"] == "BM_IkBatch"][0]
    return times, solutions


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else "build/bench/bench_batch"
    shared = pathlib.Path(os.environ.get("REULEAUX_SHARED_DIR", "../shared")) / "robots"
    arm = reuleaux.Robot.from_urdf(str(shared / "ur5" / "ur5.urdf")).chain(
        "base_link", "tool0", collision=False)
    rng = np.random.default_rng(1)
    lo, hi = np.maximum(arm.lower, -np.pi), np.minimum(arm.upper, np.pi)
    q = lo + (hi - lo) * rng.random((N, arm.dof))
    T = arm.fk(q)
    solutions = len(arm.ik_batch(T).solutions)

    ratios = {"BM_FkBatch": [], "BM_IkBatch": []}
    absolute = {"BM_FkBatch": ([], []), "BM_IkBatch": ([], [])}
    load = [os.getloadavg()[0]]
    with tempfile.NamedTemporaryFile(suffix=".bin") as f:
        f.write(np.ascontiguousarray(q, dtype=np.float64).tobytes())
        f.flush()
        # Rounds of C++ then Python, so that each ratio compares runs made a moment apart.
        for _ in range(ROUNDS):
            cpp, cpp_solutions = cpp_times(bench, f.name)
            assert cpp_solutions == solutions, "C++ and Python found different solutions"
            py = {"BM_FkBatch": python_time(arm.fk, q, calls=50),
                  "BM_IkBatch": python_time(arm.ik_batch, T)}
            for name in ratios:
                ratios[name].append(py[name] / cpp[name])
                absolute[name][0].append(cpp[name])
                absolute[name][1].append(py[name])
            load.append(os.getloadavg()[0])

    print(f"UR5, batches of {N} ({solutions} IK solutions), one thread, {ROUNDS} rounds; "
          f"load average {min(load):.2f} to {max(load):.2f}")
    print(f"{'batch':<10}{'C++ loop (ms)':>15}{'Python (ms)':>14}{'Python / C++':>14}"
          f"{'ratio range':>18}")
    for name in ratios:
        c, p = (statistics.median(v) for v in absolute[name])
        r = ratios[name]
        print(f"{name[3:]:<10}{c * 1e3:>15.3f}{p * 1e3:>14.3f}{statistics.median(r):>14.3f}"
              f"{min(r):>10.3f} - {max(r):.3f}")


if __name__ == "__main__":
    main()
