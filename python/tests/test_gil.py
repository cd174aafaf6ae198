# SPDX-License-Identifier: BSD-3-Clause
"""build_map releases the GIL, reports progress, and stops cleanly on Ctrl-C."""

import os
import signal
import threading
import time

import numpy as np
import pytest
from conftest import MAP_OPTIONS, h5diff

import reuleaux

# A build long enough (about a second on one core) to observe from another thread.
SLOW = {"resolution": 0.2, "radius": 0.6, "threads": 1}


def test_a_python_thread_runs_during_build_map(ur5_arm):
    stamps = []
    running = threading.Event()
    running.set()

    def count():
        while running.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    try:
        t0 = time.monotonic()
        reuleaux.build_map(ur5_arm, **SLOW)
        t1 = time.monotonic()
    finally:
        running.clear()
        thread.join()
    assert t1 - t0 > 0.4, "the build is too short to tell"
    during = [t for t in stamps if t0 + 0.1 < t < t1 - 0.1]
    # Holding the GIL, the build would leave the thread no turn at all in that window.
    assert len(during) >= 10, (len(during), t1 - t0)
    gaps = np.diff([t0, *during, t1])
    assert gaps.max() < 0.25, f"the thread stalled for {gaps.max():.2f} s"


def test_progress_is_reported(ur5_arm):
    seen = []
    m = reuleaux.build_map(ur5_arm, progress=seen.append, **MAP_OPTIONS)
    assert seen, "no progress report"
    assert all(isinstance(p, reuleaux.BuildProgress) for p in seen)
    done = [p.voxels_done for p in seen]
    assert done == sorted(done)
    assert seen[-1].voxels_done == seen[-1].voxels_total > 0
    assert seen[-1].chunks_done == seen[-1].chunks_total
    assert len(m.centres) > 0


def test_an_exception_in_progress_stops_the_build(ur5_arm):
    calls = []

    def progress(p):
        calls.append(p)
        raise ZeroDivisionError("stop here")

    with pytest.raises(ZeroDivisionError, match="stop here"):
        reuleaux.build_map(ur5_arm, progress=progress, **SLOW)
    assert len(calls) == 1


def test_ctrl_c_interrupts_and_resume_completes(tmp_path, ur5_arm):
    out = tmp_path / "slow.h5"
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            reuleaux.build_map(ur5_arm, output=str(out), **SLOW)
    finally:
        timer.cancel()
    interrupted = time.monotonic() - t0
    assert not out.exists(), "an interrupted build must not write its output"
    checkpoint = tmp_path / "slow.h5.checkpoint"
    assert checkpoint.exists(), sorted(p.name for p in tmp_path.iterdir())

    # The module stays usable, and resuming gives the map of an uninterrupted build.
    resumed = reuleaux.build_map(ur5_arm, output=str(out), resume=True, **SLOW)
    assert out.exists() and not checkpoint.exists()
    full = tmp_path / "full.h5"
    t1 = time.monotonic()
    reuleaux.build_map(ur5_arm, output=str(full), **SLOW)
    assert interrupted < time.monotonic() - t1, "the interrupt did not shorten the build"
    same, report = h5diff(out, full)
    assert same, report
    assert len(resumed.centres) > 0
