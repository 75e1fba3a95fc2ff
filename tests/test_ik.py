"""IK per arm: verified top-down solutions in the shared zone, typed failures outside it."""

from __future__ import annotations

import numpy as np
import pytest

from htask.core.errors import IKFailed, RobotError, Unreachable
from htask.robot import kinematics as kin
from htask.robot.ik import ArmIK, rotation_error, top_down_rotation

BASE = np.array([0.0, 0.0, 0.93])


@pytest.mark.parametrize("side", kin.SIDES)
def test_random_top_down_targets_in_both_arm_zone(side):
    rng = np.random.default_rng(11 if side == "left" else 12)
    ik = ArmIK(side)
    seed = None
    for _ in range(20):
        target = np.array([rng.uniform(0.45, 0.70), rng.uniform(-0.2, 0.2), rng.uniform(0.80, 1.00)])
        yaw = rng.uniform(-np.pi, np.pi)
        result = ik.solve_top_down(target, yaw, seed)
        assert kin.ARMS[side].within_limits(result.q)
        pose = kin.fk(side, result.q)
        assert np.linalg.norm(pose[:3, 3] + BASE - target) < 2e-3
        assert pose[2, 2] < -0.999, "gripper points down"
        # the gripper x axis is at yaw or yaw + pi (a parallel gripper is symmetric)
        cos_yaw = abs(pose[0, 0] * np.cos(yaw) + pose[1, 0] * np.sin(yaw))
        assert cos_yaw > 0.999
        seed = result.q


def test_solution_verified_against_pybullet_fk():
    """The numpy FK the solver uses is the URDF's: check one answer in PyBullet itself."""
    import pybullet
    from pybullet_utils.bullet_client import BulletClient

    from htask.robot.urdf_gen import URDF_PATH

    result = ArmIK("left").solve_top_down([0.62, 0.10, 0.85], 0.3)
    client = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        body = client.loadURDF(str(URDF_PATH), BASE.tolist(), useFixedBase=True)
        index = {client.getJointInfo(body, i)[1].decode(): i for i in range(client.getNumJoints(body))}
        links = {client.getJointInfo(body, i)[12].decode(): i for i in range(client.getNumJoints(body))}
        for name, value in zip(kin.ARMS["left"].joint_names, result.q):
            client.resetJointState(body, index[name], float(value))
        state = client.getLinkState(body, links["left_gripper"], computeForwardKinematics=True)
        assert np.linalg.norm(np.array(state[4]) - [0.62, 0.10, 0.85]) < 2e-3
        rot = np.array(client.getMatrixFromQuaternion(state[5])).reshape(3, 3)
        assert np.linalg.norm(rotation_error(top_down_rotation(0.3), rot)) < 0.02 or \
            np.linalg.norm(rotation_error(top_down_rotation(0.3 + np.pi), rot)) < 0.02
    finally:
        client.disconnect()


@pytest.mark.parametrize("side", kin.SIDES)
def test_far_target_is_unreachable(side):
    with pytest.raises(Unreachable):
        ArmIK(side).solve_top_down([1.2, 0.0, 0.80], 0.0)


def test_within_reach_but_outside_limits_is_ik_failed():
    """Behind the robot at table height: close enough in distance, but no joint configuration gets there."""
    ik = ArmIK("left", restarts=3)
    with pytest.raises(IKFailed):
        ik.solve_top_down([-0.6, -0.4, 0.8], 0.0)


def test_failures_are_robot_errors():
    assert issubclass(Unreachable, RobotError) and issubclass(IKFailed, RobotError)


def test_position_only_solve():
    result = ArmIK("right").solve([0.6, -0.3, 1.0])
    assert np.linalg.norm(kin.fk("right", result.q)[:3, 3] + BASE - [0.6, -0.3, 1.0]) < 2e-3
