"""Property test of the trajectory layer: any start/goal pair in the joint range gets a finite, valid timing.

Why: a straight move shorter than one TOPP-RA grid interval used to get an infinite duration and an
uncaught OverflowError (issue 13, item 1).  Hypothesis throws identical, nearly identical and far apart
pairs, and short multi-waypoint paths, at :func:`time_parametrize`.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from htask.robot.limits_check import BAXTER_ARM_LIMITS, check_samples
from htask.robot.trajectory import CONTROL_RATE_HZ, time_parametrize

LOWER, UPPER = BAXTER_ARM_LIMITS.lower, BAXTER_ARM_LIMITS.upper

fraction = st.floats(0.0, 1.0, allow_nan=False)
configuration = st.lists(fraction, min_size=7, max_size=7).map(lambda f: LOWER + np.array(f) * (UPPER - LOWER))
# Offsets from nothing at all through below the dedupe tolerance and one grid interval to the whole range.
scale = st.sampled_from([0.0, 1e-9, 1e-7, 2e-6, 1e-4, 1e-3, 0.01, 0.05, 0.1, 0.149, 0.3, 1.0, 3.0])
direction = st.lists(st.floats(-1.0, 1.0, allow_nan=False), min_size=7, max_size=7).map(np.array)


def _near(start: np.ndarray, size: float, unit: np.ndarray) -> np.ndarray:
    return np.clip(start + size * unit, LOWER, UPPER)


def _assert_valid(waypoints: np.ndarray) -> None:
    traj = time_parametrize(waypoints)
    if traj.empty:
        # Only a path with no length (after merging waypoints within 1e-6 rad) has no samples.
        assert np.max(np.abs(np.diff(waypoints, axis=0))) <= 1e-6 * len(waypoints)
        return
    assert np.isfinite(traj.duration_s) and traj.duration_s > 0.0
    assert np.all(np.isfinite(traj.q)) and np.all(np.isfinite(traj.qd)) and np.all(np.isfinite(traj.qdd))
    assert np.allclose(traj.q[0], waypoints[0]) and np.allclose(traj.q[-1], waypoints[-1])
    assert np.all(traj.qd[0] == 0.0) and np.all(traj.qd[-1] == 0.0)
    assert np.all(np.diff(traj.t) > 0.0) and np.all(np.diff(traj.t) <= 1.0 / CONTROL_RATE_HZ + 1e-12)
    found = check_samples(traj.q, traj.qd, traj.qdd)
    assert found.total == 0, found
    # What a 240 Hz controller receives: one sample per step; its finite-difference speed is in the limit.
    if len(traj) > 1:
        speed = np.abs(np.diff(traj.q, axis=0)) * CONTROL_RATE_HZ
        assert np.all(speed <= BAXTER_ARM_LIMITS.velocity * 1.001 + 1e-9)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(configuration, scale, direction)
def test_two_point_moves_of_any_length_get_a_valid_timing(start, size, unit) -> None:
    _assert_valid(np.array([start, _near(start, size, unit)]))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(configuration, st.lists(st.tuples(scale, direction), min_size=1, max_size=4))
def test_short_and_repeated_waypoint_paths_get_a_valid_timing(start, steps) -> None:
    points = [start]
    for size, unit in steps:
        points.append(_near(points[-1], size, unit))
    _assert_valid(np.array(points))


def test_the_reported_short_move_is_finite() -> None:
    """The issue's reproduction: a 0.1 rad straight move, bang-bang optimal under the timing's limits."""
    traj = time_parametrize(np.array([[0.0] * 7, [0.1] + [0.0] * 6]))
    accel = BAXTER_ARM_LIMITS.acceleration[0] * 0.95
    assert abs(traj.duration_s - 2 * np.sqrt(0.1 / accel)) < 0.01
