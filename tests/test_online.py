"""Ruckig moves: limits respected, exact arrival, and re-targeting in mid-motion."""

from __future__ import annotations

import numpy as np
import pytest

from htask.robot.limits_check import BAXTER_ARM_LIMITS, check_samples
from htask.robot.online import OnlineMove, OnlineMoveFailed, plan_point_to_point

HOME = np.array([0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0])
GOAL = HOME + np.array([0.4, 0.2, -0.3, 0.3, 0.6, -0.4, 0.8])


def run(move: OnlineMove, steps: int = 10_000, retarget_at: int | None = None, new_target=None):
    qs, qds, qdds = [], [], []
    for i in range(steps):
        if retarget_at is not None and i == retarget_at:
            assert move.retarget(new_target)
        state = move.step()
        qs.append(state.q)
        qds.append(state.qd)
        qdds.append(state.qdd)
        if state.finished:
            return np.array(qs), np.array(qds), np.array(qdds)
    pytest.fail("move did not finish")


def test_point_to_point_respects_limits_and_arrives() -> None:
    traj = plan_point_to_point(HOME, GOAL)
    assert check_samples(traj.q, traj.qd, traj.qdd).total == 0
    np.testing.assert_allclose(traj.q[-1], GOAL, atol=1e-9)
    np.testing.assert_allclose(traj.qd[-1], 0, atol=1e-9)
    # Jerk stays within the stated bound (finite differences of the commanded acceleration).
    jerk = np.abs(np.diff(traj.qdd, axis=0)) * 240
    assert jerk.max() <= BAXTER_ARM_LIMITS.jerk.max() * 1.01
    # Phase synchronisation: a rest-to-rest move is a straight line in joint space.
    direction = (GOAL - HOME) / np.linalg.norm(GOAL - HOME)
    offsets = traj.q - HOME
    off_line = offsets - np.outer(offsets @ direction, direction)
    assert np.abs(off_line).max() < 1e-6


def test_retarget_mid_motion_keeps_limits_and_reaches_new_goal() -> None:
    move = OnlineMove(HOME, GOAL)
    planned = move.remaining_s()
    new_goal = GOAL + np.array([0.1, -0.1, 0.1, 0.05, -0.2, 0.1, -0.3])
    q, qd, qdd = run(move, retarget_at=int(0.4 * planned * 240), new_target=new_goal)
    assert move.retargets == 1
    np.testing.assert_allclose(q[-1], new_goal, atol=1e-9)
    assert check_samples(q, qd, qdd).total == 0
    # No stop at the switch: velocity is continuous across the re-target.
    assert np.abs(np.diff(qd, axis=0)).max() < 2.0 / 240 * 1.01


def test_retarget_to_the_same_goal_is_not_counted() -> None:
    move = OnlineMove(HOME, GOAL)
    move.step()
    assert not move.retarget(GOAL.copy())
    assert move.retargets == 0


def test_target_outside_the_range_is_rejected() -> None:
    bad = HOME.copy()
    bad[3] = -1.0  # e1 lower limit is -0.05
    with pytest.raises(OnlineMoveFailed):
        OnlineMove(HOME, bad)
    move = OnlineMove(HOME, GOAL)
    with pytest.raises(OnlineMoveFailed):
        move.retarget(bad)


def test_zero_move_is_empty() -> None:
    assert plan_point_to_point(HOME, HOME).empty
