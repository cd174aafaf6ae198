# SPDX-License-Identifier: BSD-3-Clause
"""Forward and inverse kinematics, Jacobians and self-collision from Python."""

import numpy as np
import pytest
from conftest import DATA_DIR, cli_json, random_configurations, shared_robot

import reuleaux


def rotation_angle(Ra, Rb):
    c = (np.trace(Ra.T @ Rb) - 1.0) / 2.0
    return np.arccos(np.clip(c, -1.0, 1.0))


def wrapped(d):
    return (d + np.pi) % (2 * np.pi) - np.pi


def check_round_trip(chain, q, exhaustive, fk_tol=1e-8):
    """FK -> IK -> FK: every solution reproduces the pose; a closed-form solver finds q itself."""
    T = chain.fk(q)
    assert T.shape == (len(q), 4, 4)
    batch = chain.ik_batch(T)
    assert len(batch) == len(q)
    solved = 0
    for i in range(len(q)):
        result = batch[i]
        if result.status != "solved":
            assert len(result.solutions) == 0
            continue
        solved += 1
        assert result.solutions.shape[1] == chain.dof
        back = chain.fk(result.solutions)
        assert np.abs(back[:, :3, 3] - T[i, :3, 3]).max() < fk_tol
        assert max(rotation_angle(B[:3, :3], T[i, :3, :3]) for B in back) < 1e-6
        lo, hi = chain.lower - 1e-9, chain.upper + 1e-9
        assert np.all((result.solutions >= lo) & (result.solutions <= hi))
        if exhaustive:
            distance = np.abs(wrapped(result.solutions - q[i])).max(axis=1)
            assert distance.min() < 1e-6, f"pose {i}: q is not among the solutions"
    return solved


def test_fk_ik_round_trip_ur5_closed_form(ur5_arm):
    assert ur5_arm.solver == "ur"
    q = random_configurations(ur5_arm, 300, seed=1)
    assert check_round_trip(ur5_arm, q, exhaustive=True) == 300


def test_fk_ik_round_trip_kuka_opw():
    robot = reuleaux.Robot.from_urdf(str(shared_robot("kuka_kr6r900_2", "kuka_kr6r900_2.urdf")))
    chain = robot.chain("base_link", "tool0", ik="opw", collision=False)
    assert chain.solver == "opw"
    q = random_configurations(chain, 200, seed=2)
    assert check_round_trip(chain, q, exhaustive=True) == 200


def test_fk_ik_round_trip_iiwa_numeric():
    robot = reuleaux.Robot.from_urdf(str(shared_robot("iiwa14", "iiwa14.urdf")))
    chain = robot.chain("iiwa_link_0", "iiwa_link_ee", collision=False)
    assert chain.solver == "numeric" and chain.dof == 7
    q = random_configurations(chain, 40, seed=3)
    # A numeric search may miss a pose; it must find most, and whatever it finds must be exact.
    assert check_round_trip(chain, q, exhaustive=False, fk_tol=1e-5) >= 36


def test_fk_ik_round_trip_arm7_shoulder():
    # The bundled 7-DOF arm has a spherical shoulder: joint 7 swept, the rest in closed form.
    robot = reuleaux.Robot.from_urdf(str(DATA_DIR / "robots" / "arm7" / "arm7.urdf"))
    chain = robot.chain("arm7_link_0", "arm7_link_ee", ik="shoulder:24", collision=False)
    assert chain.solver == "shoulder"
    q = random_configurations(chain, 200, seed=5)
    # With q's own joint 7 on the sweep, the closed form would return q; between two values it
    # returns neighbours on the self-motion, so only the poses are compared.
    assert check_round_trip(chain, q, exhaustive=False, fk_tol=1e-9) >= 190


def test_fk_single_and_batch_agree(ur5_arm):
    q = random_configurations(ur5_arm, 5, seed=4)
    batch = reuleaux.fk(ur5_arm, q)
    for i in range(5):
        np.testing.assert_array_equal(ur5_arm.fk(q[i]), batch[i])
    assert ur5_arm.fk(q[0]).shape == (4, 4)
    assert ur5_arm.fk(np.zeros((0, 6))).shape == (0, 4, 4)
    assert ur5_arm.fk(list(q[0])).shape == (4, 4)  # any sequence of numbers
    assert ur5_arm.fk(np.zeros(6, dtype=np.int32)).shape == (4, 4)


def test_fk_matches_the_published_ur5_geometry(ur5_arm):
    # UR5 DH (shared robots' README): at q = 0 the tool sits at
    # x = a2 + a3 = -0.81725, y = -(d4 + d6) = -0.19145, z = d1 - d5 = -0.005491 (base_link
    # frame of the ROS description, which is turned by pi about z from the DH base).
    T = ur5_arm.fk(np.zeros(6))
    np.testing.assert_allclose(T[:3, 3], [0.81725, 0.19145, -0.005491], atol=1e-6)


def test_jacobian_matches_finite_differences(ur5_arm):
    q = random_configurations(ur5_arm, 3, seed=5)
    J = reuleaux.jacobian(ur5_arm, q)
    assert J.shape == (3, 6, 6)
    h = 1e-6
    for i in range(3):
        T0 = ur5_arm.fk(q[i])
        for j in range(6):
            dq = np.zeros(6)
            dq[j] = h
            T1 = ur5_arm.fk(q[i] + dq)
            linear = (T1[:3, 3] - T0[:3, 3]) / h
            W = (T1[:3, :3] @ T0[:3, :3].T - np.eye(3)) / h  # skew(omega)
            angular = np.array([W[2, 1], W[0, 2], W[1, 0]])
            np.testing.assert_allclose(J[i, :3, j], linear, atol=1e-5)
            np.testing.assert_allclose(J[i, 3:, j], angular, atol=1e-5)
    np.testing.assert_array_equal(ur5_arm.jacobian(q[0]), J[0])


def test_ik_matches_the_cli(ur5_urdf, ur5_arm):
    q = np.array([0.3, -1.2, 1.1, -0.4, 1.3, 0.2])
    T = ur5_arm.fk(q)
    w = np.sqrt(max(0.0, 1.0 + np.trace(T[:3, :3]))) / 2.0
    quat = [(T[2, 1] - T[1, 2]) / (4 * w), (T[0, 2] - T[2, 0]) / (4 * w),
            (T[1, 0] - T[0, 1]) / (4 * w), w]
    pose = [*T[:3, 3], *quat]
    out = cli_json("ik", ur5_urdf, "--base", "base_link", "--tip", "tool0", "--ik", "ur",
                   "--json", "--pose", *[repr(float(v)) for v in pose])
    mine = reuleaux.ik(ur5_arm, reuleaux.pose(pose[:3], pose[3:]))
    theirs = np.array([s["q"] for s in out["solutions"]])
    assert out["status"] == mine.status == "solved"
    assert mine.solutions.shape == theirs.shape and len(theirs) >= 8
    np.testing.assert_allclose(np.sort(mine.solutions, axis=0), np.sort(theirs, axis=0), atol=1e-9)


def test_unreachable_pose_is_a_result_not_an_error(ur5_arm):
    result = ur5_arm.ik(reuleaux.pose([3.0, 0.0, 0.0]))
    assert result.status in ("out of reach", "no solution")
    assert result.solutions.shape == (0, 6) and len(result) == 0


def test_ik_batch_arrays(ur5_arm):
    q = random_configurations(ur5_arm, 10, seed=6)
    T = ur5_arm.fk(q)
    T[3] = reuleaux.pose([5.0, 0.0, 0.0])  # out of reach
    batch = reuleaux.ik_batch(ur5_arm, T)
    counts = batch.counts
    assert counts[3] == 0 and batch.status[3] != "solved"
    np.testing.assert_array_equal(np.diff(batch.offsets), counts)
    assert batch.solutions.shape == (counts.sum(), 6)
    for i in range(10):
        np.testing.assert_array_equal(batch[i].solutions,
                                      batch.solutions[batch.offsets[i]:batch.offsets[i + 1]])
    np.testing.assert_array_equal(batch[-1].solutions, batch[9].solutions)
    with pytest.raises(IndexError):
        batch[10]


def test_tool_offset(ur5):
    plain = ur5.chain("base_link", "tool0", collision=False)
    tooled = ur5.chain("base_link", "tool0", tool=[0, 0, 0.1, 0, 0, 0], collision=False)
    q = random_configurations(plain, 4, seed=7)
    offset = reuleaux.pose_rpy(0, 0, 0.1)
    np.testing.assert_allclose(tooled.fk(q), plain.fk(q) @ offset, atol=1e-12)
    np.testing.assert_allclose(tooled.tool, offset)
    as_matrix = ur5.chain("base_link", "tool0", tool=offset, collision=False)
    np.testing.assert_allclose(as_matrix.fk(q), tooled.fk(q), atol=1e-12)


def test_srdf_group(ur5_urdf):
    robot = reuleaux.Robot.from_urdf(str(ur5_urdf), srdf=str(ur5_urdf.with_suffix(".srdf")))
    assert "manipulator" in robot.groups
    chain = robot.group("manipulator")
    assert chain.dof == 6 and chain.base_link == "base_link"
    with pytest.raises(reuleaux.Error, match="no planning group named 'legs'"):
        robot.group("legs")


def test_self_collision(ur5_arm, ur5):
    folded = [0.0, -1.57, 3.1, 0.0, 0.0, 0.0]  # forearm folded back onto the upper arm
    straight = [0.0, -1.57, 0.0, -1.57, 0.0, 0.0]  # pointing up
    assert ur5_arm.in_collision(folded) is True
    assert ur5_arm.in_collision(straight) is False
    batch = ur5_arm.in_collision(np.array([folded, straight, folded]))
    assert batch.dtype == bool
    np.testing.assert_array_equal(batch, [True, False, True])
    with pytest.raises(reuleaux.Error, match="collision=False"):
        ur5.chain("base_link", "tool0", collision=False).in_collision(straight)


def test_prismatic_joint_and_fixed_joint_positions():
    """The mobile manipulator's torso: a prismatic joint of the chain (m), or a fixed position."""
    urdf = str(DATA_DIR / "robots" / "mobile_manipulator" / "mobile_manipulator.urdf")
    robot = reuleaux.Robot.from_urdf(urdf)
    chain = robot.chain("base_link", "arm_tool0", collision=False)
    assert chain.dof == 7 and chain.joint_names[0] == "torso_lift_joint"
    q = random_configurations(chain, 5, seed=9)
    q[:, 0] = 0.0
    lifted = chain.fk(q)
    lifted[:, 2, 3] += 0.25  # the torso lifts along the base's z axis
    q[:, 0] = 0.25
    np.testing.assert_allclose(chain.fk(q), lifted, atol=1e-12)
    held = reuleaux.Robot.from_urdf(urdf, joints={"torso_lift_joint": 0.25}, base="arm_base_link")
    assert held.chain().dof == 6
    with pytest.raises(reuleaux.Error, match="'torso_lift_joint' is part of the chain"):
        held.chain("base_link", "arm_tool0")
    with pytest.raises(reuleaux.Error, match="nowhere_joint"):
        reuleaux.Robot.from_urdf(urdf, joints={"nowhere_joint": 0.1})


def test_scene_collision(tmp_path, ur5, ur5_arm):
    q = np.array([0.3, -1.2, 1.1, -0.4, 1.3, 0.2])
    x, y, z = ur5_arm.fk(q)[:3, 3]
    scene_file = tmp_path / "scene.yaml"
    scene_file.write_text(f"""\
objects:
  - name: block
    type: box
    size: [0.1, 0.1, 0.1]
    pose: {{position: [{x}, {y}, {z}]}}
    frame: world
""")
    scene = reuleaux.Scene.load(str(scene_file), ur5)
    assert ur5_arm.scene_collision(scene, q) is True  # the tool is inside the block
    far = reuleaux.pose_rpy(3.0, 0.0, 0.0)
    assert ur5_arm.scene_collision(scene, q, base=far) is False  # the robot moved away
    tucked = [0.0, -1.57, 0.0, -1.57, 0.0, 0.0]
    np.testing.assert_array_equal(ur5_arm.scene_collision(scene, [q, tucked]), [True, False])
    with pytest.raises(reuleaux.Error, match="collision=False"):
        ur5.chain("base_link", "tool0", collision=False).scene_collision(scene, q)
