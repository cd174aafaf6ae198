#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""FK and IK batches of 10,000 configurations through Python and in the C++ loop, side by side.

    cmake -S . -B build -DREULEAUX_BUILD_BENCHMARKS=ON ... && cmake --build build
    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py build/bench/bench_batch

Both run on the same configurations (written to a file the C++ benchmark reads through
REULEAUX_BATCH_Q), one thread each, in alternating rounds: a Google Benchmark run of the C++
loops (5 repetitions), then several calls of chain.fk(q) and chain.ik_batch(T). Each side of a
round takes its least CPU time (of the calling thread, where both run): other work on a shared
machine only adds to it. The ratio printed is the median over the rounds of Python / C++.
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


def python_time(f, *args, calls=5):
    """The least CPU time of `calls` calls: other work on the machine only ever adds to it."""
    times = []
    for _ in range(calls):
        t0 = time.thread_time()
        f(*args)
        times.append(time.thread_time() - t0)
    return min(times)


ROBOTS = {"ur5": "ur5/ur5.urdf", "kr6": "kuka_kr6r900_2/kuka_kr6r900_2.urdf"}


def cpp_times(bench, prefix):
    """One Google Benchmark run: the least CPU seconds per batch of its repetitions, by (kind,
    robot), and the IK solutions."""
    out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.1",
                          "--benchmark_repetitions=5"],
                         env={**os.environ, "REULEAUX_BATCH_Q": prefix}, check=True,
                         capture_output=True, text=True).stdout
    times, solutions = {}, {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        kind, robot = b["run_name"].split("/")
        seconds = b["cpu_time"] / 1e3  # ms -> s
        times[kind[3:], robot] = min(seconds, times.get((kind[3:], robot), seconds))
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
                      ("IkBatch", name): python_time(arm.ik_batch, T[name],
                                                     calls=5 if name == "ur5" else 20)}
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
