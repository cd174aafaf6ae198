#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""FK and IK batches of 10,000 configurations through Python and in the C++ loop, side by side.

    cmake -S . -B build -DREULEAUX_BUILD_BENCHMARKS=ON ... && cmake --build build
    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py build/bench/bench_batch

Both run on the same configurations (written to a file the C++ benchmark reads through
REULEAUX_BATCH_Q), one thread each, in alternating rounds: a Google Benchmark run of the C++
loops, then the median of a few calls of chain.fk(q) and chain.ik_batch(T). The ratio printed is
the median over the rounds of Python time / C++ time of the same round. Times are CPU times of
the thread that runs the batch (both run on the calling thread), so that other work on the
machine disturbs them less than wall-clock times.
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
        t0 = time.thread_time()
        f(*args)
        times.append(time.thread_time() - t0)
    return statistics.median(times)


ROBOTS = {"ur5": "ur5/ur5.urdf", "kr6": "kuka_kr6r900_2/kuka_kr6r900_2.urdf"}


def cpp_times(bench, prefix):
    """One Google Benchmark run: CPU seconds per batch by (kind, robot), and IK solutions."""
    out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.2"],
                         env={**os.environ, "REULEAUX_BATCH_Q": prefix}, check=True,
                         capture_output=True, text=True).stdout
    times, solutions = {}, {}
    for b in json.loads(out)["benchmarks"]:
        kind, robot = b["name"].split("/")
        times[kind[3:], robot] = b["cpu_time"] / 1e3  # ms -> s
        if kind == "BM_IkBatch":
            solutions[robot] = int(b["solutions"])
    return times, solutions


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else "build/bench/bench_batch"
    shared = pathlib.Path(os.environ.get("REULEAUX_SHARED_DIR", "../shared")) / "robots"
    arms, q, T, solutions = {}, {}, {}, {}
    for name, file in ROBOTS.items():
        arms[name] = reuleaux.Robot.from_urdf(str(shared / file)).chain(
            "base_link", "tool0", collision=False)
        rng = np.random.default_rng(1)
        lo = np.maximum(arms[name].lower, -np.pi)
        hi = np.minimum(arms[name].upper, np.pi)
        q[name] = lo + (hi - lo) * rng.random((N, arms[name].dof))
        T[name] = arms[name].fk(q[name])
        solutions[name] = len(arms[name].ik_batch(T[name]).solutions)

    ratios, absolute = {}, {}
    load = [os.getloadavg()[0]]
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "q")
        for name in ROBOTS:
            with open(f"{prefix}_{name}.bin", "wb") as f:
                f.write(np.ascontiguousarray(q[name], dtype=np.float64).tobytes())
        # Rounds of C++ then Python, so that each ratio compares runs made a moment apart.
        for _ in range(ROUNDS):
            cpp, cpp_solutions = cpp_times(bench, prefix)
            assert cpp_solutions == solutions, "C++ and Python found different solutions"
            for name, arm in arms.items():
                py = {("FkBatch", name): python_time(arm.fk, q[name], calls=50),
                      ("IkBatch", name): python_time(arm.ik_batch, T[name])}
                for key, seconds in py.items():
                    ratios.setdefault(key, []).append(seconds / cpp[key])
                    absolute.setdefault(key, ([], []))
                    absolute[key][0].append(cpp[key])
                    absolute[key][1].append(seconds)
            load.append(os.getloadavg()[0])

    print(f"batches of {N}, one thread, {ROUNDS} rounds; load average {min(load):.2f} to "
          f"{max(load):.2f}; IK solutions: " +
          ", ".join(f"{name} {count}" for name, count in solutions.items()))
    print(f"{'batch':<14}{'C++ loop (ms CPU)':>19}{'Python (ms CPU)':>17}{'Python / C++':>14}"
          f"{'ratio range':>18}")
    for key in sorted(ratios, key=lambda k: (k[1], k[0])):
        c, p = (statistics.median(v) for v in absolute[key])
        r = ratios[key]
        print(f"{key[0] + ' ' + key[1]:<14}{c * 1e3:>19.3f}{p * 1e3:>17.3f}"
              f"{statistics.median(r):>14.3f}{min(r):>10.3f} - {max(r):.3f}")


if __name__ == "__main__":
    main()
