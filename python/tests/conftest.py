# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers of the Python tests: the shared robots, the command-line tool, small maps."""

import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import reuleaux

SHARED_ROBOTS = pathlib.Path(os.environ.get("REULEAUX_SHARED_DIR", "/nonexistent")) / "robots"
DATA_DIR = pathlib.Path(os.environ.get("REULEAUX_DATA_DIR", pathlib.Path(__file__).parents[2] / "data"))

# The small map every comparison with the command line uses: UR5, 0.25 m voxels, a 0.75 m
# cube, self-collision checked. The same options for both front ends.
MAP_OPTIONS = {"resolution": 0.25, "radius": 0.75, "threads": 2}
MAP_CLI_OPTIONS = ["--resolution", "0.25", "--radius", "0.75", "--threads", "2"]


def shared_robot(folder, name):
    """A robot description from the shared robots folder, or skip when the folder is absent."""
    path = SHARED_ROBOTS / folder / name
    if not path.exists():
        pytest.skip(f"{path} not found: the shared robots (REULEAUX_SHARED_DIR) are not here")
    return path


def cli():
    path = os.environ.get("REULEAUX_CLI", "")
    if not path or not os.path.exists(path):
        pytest.skip("the reuleaux command-line tool (REULEAUX_CLI) is not built")
    return path


def run_cli(*args, expect=0):
    """Runs the command-line tool and checks its exit status."""
    result = subprocess.run([cli(), *map(str, args)], capture_output=True, text=True)
    assert result.returncode == expect, f"reuleaux {' '.join(map(str, args))}:\n{result.stderr}"
    return result


def cli_json(*args, expect=0):
    return json.loads(run_cli(*args, expect=expect).stdout)


def h5diff(a, b, *objects):
    """True when h5diff finds the files (or the named objects) equal."""
    tool = shutil.which("h5diff")
    if tool is None:
        pytest.skip("h5diff (hdf5-tools) is not installed")
    result = subprocess.run([tool, str(a), str(b), *objects], capture_output=True, text=True)
    assert result.returncode in (0, 1), result.stderr
    return result.returncode == 0, result.stdout


def random_configurations(chain, n, seed):
    """n configurations uniform within the chain's limits (finite ranges, at most +-pi)."""
    rng = np.random.default_rng(seed)
    lo = np.maximum(chain.lower, -np.pi)
    hi = np.minimum(chain.upper, np.pi)
    return lo + (hi - lo) * rng.random((n, chain.dof))


@pytest.fixture(scope="session")
def ur5_urdf():
    return shared_robot("ur5", "ur5.urdf")


@pytest.fixture(scope="session")
def ur5(ur5_urdf):
    return reuleaux.Robot.from_urdf(ur5_urdf)  # a pathlib.Path


@pytest.fixture(scope="session")
def ur5_arm(ur5):
    return ur5.chain("base_link", "tool0")


@pytest.fixture(scope="session")
def cli_map(tmp_path_factory, ur5_urdf):
    """The small UR5 map written by `reuleaux map create`."""
    path = tmp_path_factory.mktemp("cli") / "ur5_r0.25.h5"
    run_cli("map", "create", ur5_urdf, "--base", "base_link", "--tip", "tool0", *MAP_CLI_OPTIONS,
            "-o", path)
    return path


@pytest.fixture(scope="session")
def py_map(ur5_arm):
    """The same map built through Python."""
    return reuleaux.build_map(ur5_arm, **MAP_OPTIONS)
