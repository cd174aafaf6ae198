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

# A build of about a second on one loaded core; long enough to watch from another thread.
SLOW = {"radius": 0.6, "threads": 1}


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
        for resolution in (0.2, 0.14, 0.1):  # finer until the build lasts long enough to tell
            t0 = time.monotonic()
            reuleaux.build_map(ur5_arm, resolution=resolution, **SLOW)
            t1 = time.monotonic()
            if t1 - t0 > 0.5:
                break
    finally:
        running.clear()
        thread.join()
    assert t1 - t0 > 0.5, "the build is too short to tell"
    during = [t for t in stamps if t0 + 0.1 < t < t1 - 0.1]
    # Holding the GIL, the build would leave the thread no turn at all in that window.
    assert len(during) >= 10, (len(during), t1 - t0)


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
        reuleaux.build_map(ur5_arm, resolution=0.15, chunk=4, progress=progress, **SLOW)
    assert len(calls) == 1 and calls[0].voxels_done < calls[0].voxels_total


def test_ctrl_c_interrupts_and_resume_completes(tmp_path, ur5_arm):
    """SIGINT arriving while the library works (the GIL released) stops the build."""
    out = tmp_path / "slow.h5"
    seen = []
    timers = []

    def progress(p):
        seen.append(p)
        if not timers:  # Ctrl-C 50 ms after the first report, while the build goes on
            timers.append(threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGINT)))
            timers[0].start()

    options = {"resolution": 0.15, "chunk": 4, **SLOW}
    try:
        with pytest.raises(KeyboardInterrupt):
            reuleaux.build_map(ur5_arm, output=str(out), progress=progress, **options)
    finally:
        for t in timers:
            t.cancel()
    assert seen[-1].voxels_done < seen[-1].voxels_total, "the build ended before the interrupt"
    assert not out.exists(), "an interrupted build must not write its output"
    checkpoint = tmp_path / "slow.h5.checkpoint"
    assert checkpoint.exists(), sorted(p.name for p in tmp_path.iterdir())

    # The module stays usable, and resuming gives the map of an uninterrupted build.
    resumed = reuleaux.build_map(ur5_arm, output=str(out), resume=True, **options)
    assert out.exists() and not checkpoint.exists()
    full = tmp_path / "full.h5"
    reuleaux.build_map(ur5_arm, output=str(full), **options)
    same, report = h5diff(out, full)
    assert same, report
    assert len(resumed.centres) > 0
