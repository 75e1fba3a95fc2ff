"""TOPP-RA timing: limits respected, time-optimal on a case with a known answer, messy input handled."""

from __future__ import annotations

import numpy as np
import pytest

from htask.robot.limits_check import BAXTER_ARM_LIMITS, check_samples
from htask.robot.trajectory import (
    DEFAULT_MARGIN,
    PARAMETRIZER,
    TrajectoryFailed,
    constant_velocity_duration,
    dedupe_waypoints,
    time_parametrize,
)

HOME = np.array([0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0])  # Baxter's neutral pose (fact sheet section 3)


def random_path(rng: np.random.Generator, n: int) -> np.ndarray:
    lo, hi = BAXTER_ARM_LIMITS.lower + 0.3, BAXTER_ARM_LIMITS.upper - 0.3
    pts = [HOME]
    for _ in range(n - 1):
        pts.append(np.clip(pts[-1] + rng.normal(0, 0.3, 7), lo, hi))
    return np.array(pts)


@pytest.mark.parametrize("seed", range(6))
def test_random_paths_respect_limits_and_end_at_rest(seed: int) -> None:
    path = random_path(np.random.default_rng(seed), 2 + seed)
    traj = time_parametrize(path)
    assert check_samples(traj.q, traj.qd, traj.qdd).total == 0
    np.testing.assert_allclose(traj.q[0], path[0], atol=1e-9)
    np.testing.assert_allclose(traj.q[-1], path[-1], atol=1e-9)
    assert np.all(traj.qd[0] == 0) and np.all(traj.qd[-1] == 0)
    # Sampled at exactly the control rate, last sample at the end.
    assert np.allclose(np.diff(traj.t)[:-1], 1 / 240)
    assert traj.t[-1] == pytest.approx(traj.optimal_duration_s)
    # The samples are consistent with each other (qd is the derivative of q).
    fd = np.diff(traj.q, axis=0) / np.diff(traj.t)[:, None]
    mid = 0.5 * (traj.qd[1:] + traj.qd[:-1])
    assert np.max(np.abs(fd - mid)) < 0.02


@pytest.mark.parametrize("seed", range(6, 12))
def test_coarse_grid_stays_within_limits_and_near_the_library_grid(seed: int) -> None:
    """Our grid (no 100-point floor) on wiggly paths: no sample over a limit, within 2 % of the library grid."""
    path = random_path(np.random.default_rng(seed), 2 + seed)
    traj = time_parametrize(path)
    assert check_samples(traj.q, traj.qd, traj.qdd).total == 0
    reference = time_parametrize(path, library_grid=True)
    assert traj.duration_s == pytest.approx(reference.duration_s, rel=0.02)


def test_smooth_path_gets_far_fewer_grid_points_than_the_library_floor() -> None:
    goal = HOME + 0.4
    traj = time_parametrize([HOME, goal])
    reference = time_parametrize([HOME, goal], library_grid=True)
    assert traj.gridpoints < reference.gridpoints / 2
    assert traj.duration_s == pytest.approx(reference.duration_s, rel=0.01)


def test_single_joint_line_is_time_optimal() -> None:
    """One joint moving 1 rad: bang-coast-bang time D/v + v/a under the planning limits."""
    goal = HOME.copy()
    goal[0] += 1.0
    traj = time_parametrize([HOME, goal])
    v = BAXTER_ARM_LIMITS.velocity[0] * DEFAULT_MARGIN
    a = BAXTER_ARM_LIMITS.acceleration[0] * DEFAULT_MARGIN
    optimum = 1.0 / v + v / a
    assert traj.duration_s == pytest.approx(optimum, rel=0.02)
    # The velocity limit is actually reached (the timing is not just conservative).
    assert np.max(np.abs(traj.qd[:, 0])) == pytest.approx(v, rel=0.01)


def test_duplicate_waypoints_are_merged() -> None:
    mid = HOME + 0.2
    goal = HOME + 0.4
    messy = np.array([HOME, HOME, mid, mid + 1e-9, mid, goal, goal])
    assert len(dedupe_waypoints(messy)) == 3
    clean = time_parametrize([HOME, mid, goal])
    traj = time_parametrize(messy)
    assert traj.duration_s == pytest.approx(clean.duration_s, rel=1e-6)
    assert check_samples(traj.q, traj.qd, traj.qdd).total == 0


@pytest.mark.parametrize("path", [[HOME], [HOME, HOME], [HOME, HOME + 1e-8, HOME]])
def test_zero_length_path_is_an_empty_trajectory(path) -> None:
    traj = time_parametrize(np.array(path))
    assert traj.empty and traj.duration_s == 0.0 and traj.steps == 0
    assert traj.q.shape == (0, 7)


def test_waypoint_outside_the_joint_range_is_a_typed_failure() -> None:
    bad = HOME.copy()
    bad[1] = 2.0  # s1 upper limit is 1.047
    with pytest.raises(TrajectoryFailed):
        time_parametrize([HOME, bad])


def test_uses_the_constant_acceleration_parametrizer(monkeypatch: pytest.MonkeyPatch) -> None:
    import toppra.algorithm as algo
    import toppra.parametrizer as tparam

    seen = []
    original = algo.TOPPRA.__init__

    def spy(self, *args, **kwargs):
        original(self, *args, **kwargs)
        seen.append(self.parametrizer)

    monkeypatch.setattr(algo.TOPPRA, "__init__", spy)
    time_parametrize([HOME, HOME + 0.3])
    assert PARAMETRIZER == "ParametrizeConstAccel"
    assert seen == [tparam.ParametrizeConstAccel]


def test_topp_ra_beats_the_constant_velocity_baseline_on_a_curved_path() -> None:
    path = random_path(np.random.default_rng(42), 6)
    traj = time_parametrize(path)
    baseline = constant_velocity_duration(path)
    # One cruise speed and one ramp acceleration must suit the worst point of the
    # whole path, so on a curved path TOPP-RA (adapting to each point) is faster.
    assert traj.duration_s < baseline
    # On a straight single-joint line the two coincide (same limits, no curvature).
    goal = HOME.copy()
    goal[0] += 1.0
    line = time_parametrize([HOME, goal], margin=1.0)
    assert constant_velocity_duration([HOME, goal]) == pytest.approx(line.duration_s, rel=0.02)
