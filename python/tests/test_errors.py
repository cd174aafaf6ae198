# SPDX-License-Identifier: BSD-3-Clause
"""Bad input from Python: exceptions with the library's message, refused shapes and dtypes."""

import numpy as np
import pytest

import reuleaux


def test_error_classes():
    assert issubclass(reuleaux.Error, RuntimeError)
    assert issubclass(reuleaux.ArrayError, reuleaux.Error)
    assert issubclass(reuleaux.ArrayError, ValueError)


def test_missing_robot_file(tmp_path):
    missing = tmp_path / "nothing.urdf"
    with pytest.raises(reuleaux.Error, match="nothing.urdf: robot description file does not exist"):
        reuleaux.Robot.from_urdf(str(missing))


def test_malformed_robot_file(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'>")
    with pytest.raises(reuleaux.Error, match="bad.urdf: malformed XML"):
        reuleaux.Robot.from_urdf(str(bad))


def test_unknown_link(ur5):
    with pytest.raises(reuleaux.Error, match="no link named 'nowhere'"):
        ur5.chain("base_link", "nowhere")


def test_unknown_solver(ur5):
    with pytest.raises(reuleaux.Error, match="warp"):
        ur5.chain("base_link", "tool0", ik="warp")


def test_bad_joint_shapes(ur5_arm):
    with pytest.raises(reuleaux.ArrayError, match=r"q: expected shape \(6,\) or \(N, 6\).* got \(5,\)"):
        ur5_arm.fk(np.zeros(5))
    with pytest.raises(reuleaux.ArrayError, match=r"got \(2, 3, 6\)"):
        ur5_arm.jacobian(np.zeros((2, 3, 6)))
    with pytest.raises(ValueError, match="got \\(4, 7\\)"):
        ur5_arm.in_collision(np.zeros((4, 7)))


def test_bad_dtypes(ur5_arm):
    with pytest.raises(reuleaux.ArrayError, match="expected real numbers, got an array of dtype <U1"):
        ur5_arm.fk(["a"] * 6)
    with pytest.raises(reuleaux.ArrayError, match="dtype complex128"):
        ur5_arm.fk(np.zeros(6, dtype=complex))
    with pytest.raises(reuleaux.ArrayError, match="q: not an array of numbers"):
        ur5_arm.fk([[0.0] * 6, [0.0] * 5])


def test_bad_poses(ur5_arm):
    with pytest.raises(reuleaux.ArrayError, match=r"T: expected a homogeneous transform .* got \(3, 3\)"):
        ur5_arm.ik(np.eye(3))
    skewed = np.eye(4)
    skewed[0, 1] = 0.5
    with pytest.raises(reuleaux.ArrayError, match="T: not a rigid transform"):
        ur5_arm.ik(skewed)
    batch = np.tile(np.eye(4), (3, 1, 1))
    batch[2, 0, 3] = np.nan
    with pytest.raises(reuleaux.ArrayError, match=r"T\[2\]: has a non-finite value"):
        ur5_arm.ik_batch(batch)
    with pytest.raises(reuleaux.ArrayError, match="one transform"):
        ur5_arm.ik(batch)
    with pytest.raises(reuleaux.ArrayError, match="norm 1"):
        reuleaux.pose([0, 0, 0], [0, 0, 0, 2])


def test_bad_tool(ur5):
    with pytest.raises(reuleaux.ArrayError, match="tool: expected x y z roll pitch yaw"):
        ur5.chain("base_link", "tool0", tool=[0, 0, 1])


def test_missing_map_file(tmp_path):
    with pytest.raises(reuleaux.Error, match="nothing.h5"):
        reuleaux.Map.load(str(tmp_path / "nothing.h5"))


def test_not_a_map_file(tmp_path):
    bad = tmp_path / "text.h5"
    bad.write_text("not a map")
    with pytest.raises(reuleaux.Error, match="text.h5"):
        reuleaux.Map.load(str(bad))


def test_bad_build_options(ur5_arm):
    with pytest.raises(reuleaux.Error, match="resolution"):
        reuleaux.build_map(ur5_arm, resolution=-0.1)
    with pytest.raises(reuleaux.ArrayError, match="lattice"):
        reuleaux.build_map(ur5_arm, lattice="hexagonal")
    with pytest.raises(reuleaux.Error, match="sampl"):
        reuleaux.build_map(ur5_arm, samples="spiral")
