"""Time-optimal timing of a joint path with TOPP-RA, sampled at the 240 Hz control rate.

The planner produces *where* an arm goes (a list of joint waypoints from IK);
this module decides *when*: the fastest timing along that geometric path that
keeps every joint under Baxter's velocity and acceleration limits
(:mod:`htask.robot.limits_check`).  It uses TOPP-RA (reachability analysis)
with a cubic spline through the waypoints and the ``ParametrizeConstAccel``
output parametrizer, which makes the path acceleration piecewise constant
between grid points; that is exactly what a fixed-rate controller samples.

Robustness, because IK output is messy:

* consecutive waypoints closer than ``dedupe_tol`` are merged (a repeated
  waypoint would make the spline's knot vector non-increasing);
* a path with no length at all is an empty trajectory, not an error;
* the spline is parametrised by joint-space chord length, and if it swings
  outside the joint range between waypoints the polyline is refined and the
  spline rebuilt (a few rounds converge to the polyline, which lies inside
  the range because the waypoints do);
* the limits given to TOPP-RA are scaled by ``margin`` (0.95) so that the
  samples *between* its grid points still respect the real limits.

``toppra`` imports scipy and matplotlib, so it is imported only when a path is
actually timed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from htask.core.errors import RobotError
from htask.robot.limits_check import BAXTER_ARM_LIMITS, JointLimits

CONTROL_RATE_HZ = 240.0
PARAMETRIZER = "ParametrizeConstAccel"
DEFAULT_MARGIN = 0.95


class TrajectoryFailed(RobotError):
    """TOPP-RA found no feasible timing (should not happen for rest-to-rest paths within limits)."""

    kind = "trajectory_failed"


@dataclass(frozen=True)
class SampledTrajectory:
    """A timed joint trajectory sampled every ``1/rate_hz`` s (last sample exactly at the end).

    ``optimal_duration_s`` is TOPP-RA's continuous duration; ``duration_s`` is
    the time of the last sample, which equals it (the end is sampled exactly).
    An empty trajectory has no samples and zero duration.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    rate_hz: float = CONTROL_RATE_HZ
    optimal_duration_s: float = 0.0
    plan_time_s: float = 0.0
    gridpoints: int = 0
    waypoints: np.ndarray | None = None
    """The deduplicated joint waypoints it was timed over (for baselines and diagnostics)."""

    def __len__(self) -> int:
        return int(self.t.shape[0])

    @property
    def empty(self) -> bool:
        return len(self) == 0

    @property
    def duration_s(self) -> float:
        return float(self.t[-1]) if len(self) else 0.0

    @property
    def steps(self) -> int:
        """Control steps needed to play it: one per sample after the first."""
        return max(0, len(self) - 1)

    @staticmethod
    def make_empty(dof: int, rate_hz: float = CONTROL_RATE_HZ) -> "SampledTrajectory":
        z = np.zeros((0, dof))
        return SampledTrajectory(np.zeros(0), z, z.copy(), z.copy(), rate_hz)


def dedupe_waypoints(waypoints: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """Drop each waypoint within ``tol`` (max-norm, rad) of the last kept one."""
    pts = np.atleast_2d(np.asarray(waypoints, dtype=float))
    if pts.shape[0] == 0:
        return pts
    kept = [pts[0]]
    for p in pts[1:]:
        if np.max(np.abs(p - kept[-1])) > tol:
            kept.append(p)
    # The last waypoint is the goal: if it was merged into its predecessor, use its exact value.
    kept[-1] = pts[-1]
    return np.array(kept)


def _refine(points: np.ndarray) -> np.ndarray:
    """Insert the midpoint of every segment (pulls a spline toward the polyline)."""
    mids = 0.5 * (points[:-1] + points[1:])
    out = np.empty((2 * len(points) - 1, points.shape[1]))
    out[0::2] = points
    out[1::2] = mids
    return out


def _spline(points: np.ndarray, limits: JointLimits, max_refinements: int = 4):
    """A chord-length cubic spline through ``points`` that stays inside the joint range."""
    import toppra as ta

    for _ in range(max_refinements + 1):
        chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
        ss = np.concatenate([[0.0], np.cumsum(chords)])
        if len(points) == 2:
            # Two points: a straight line (what "not-a-knot" degenerates to anyway).
            path = ta.SplineInterpolator(ss, points, bc_type="natural")
        else:
            path = ta.SplineInterpolator(ss, points, bc_type="not-a-knot")
        probe = path(np.linspace(0.0, ss[-1], 20 * len(points)))
        if np.all(probe >= limits.lower - 1e-9) and np.all(probe <= limits.upper + 1e-9):
            return path
        points = _refine(points)
    raise TrajectoryFailed("the joint path leaves the joint range between its waypoints")


def time_parametrize(waypoints: np.ndarray | list, limits: JointLimits = BAXTER_ARM_LIMITS, *,
                     rate_hz: float = CONTROL_RATE_HZ, margin: float = DEFAULT_MARGIN,
                     dedupe_tol: float = 1e-6) -> SampledTrajectory:
    """Time a joint path rest-to-rest under ``limits`` and sample it at ``rate_hz``.

    ``waypoints`` is an (N, dof) array.  Raises :class:`TrajectoryFailed` if a
    waypoint lies outside the joint range or TOPP-RA finds no timing.
    """
    started = time.perf_counter()
    pts = dedupe_waypoints(np.asarray(waypoints, dtype=float), dedupe_tol)
    dof = pts.shape[1] if pts.ndim == 2 and pts.shape[1] else limits.dof
    if pts.shape[0] < 2:
        return SampledTrajectory.make_empty(dof, rate_hz)
    if np.any(pts < limits.lower - 1e-9) or np.any(pts > limits.upper + 1e-9):
        raise TrajectoryFailed("a waypoint lies outside the joint range")

    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    path = _spline(pts, limits)
    vlim = limits.velocity * margin
    alim = limits.acceleration * margin
    constraints = [
        constraint.JointVelocityConstraint(np.column_stack([-vlim, vlim])),
        constraint.JointAccelerationConstraint(np.column_stack([-alim, alim])),
    ]
    instance = algo.TOPPRA(constraints, path, parametrizer=PARAMETRIZER)
    timed = instance.compute_trajectory(0.0, 0.0)
    if timed is None:
        raise TrajectoryFailed("TOPP-RA found no feasible time parametrisation")
    duration = float(timed.duration)
    n = int(np.floor(duration * rate_hz + 1e-9))
    t = np.arange(n + 1) / rate_hz
    if t[-1] < duration - 1e-9:
        t = np.append(t, duration)
    else:
        t[-1] = duration
    q, qd, qdd = _sample(timed, path, t)
    # Pin the ends exactly: rest at the given start and goal.
    q[0], q[-1] = pts[0], pts[-1]
    qd[0] = qd[-1] = 0.0
    return SampledTrajectory(t, q, qd, qdd, rate_hz, duration, time.perf_counter() - started,
                             len(instance.problem_data.gridpoints), pts)


def _sample(timed, path, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, qd, qdd of the const-accel parametrisation at times ``t``.

    Same formulas as ``ParametrizeConstAccel.__call__`` (s, sdot, sddot per
    grid interval, then the chain rule through the spline), vectorised: the
    library evaluates the interval of every sample in a Python loop, which
    dominated planning time.  Falls back to the library call if its internals
    are not there.
    """
    ts, vs, us, ss = (getattr(timed, name, None) for name in ("_ts", "_velocities", "_us", "_ss"))
    if ts is None or vs is None or us is None or ss is None:
        return np.asarray(timed(t, 0)), np.asarray(timed(t, 1)), np.asarray(timed(t, 2))
    idx = np.clip(np.searchsorted(ts, t, side="right") - 1, 0, len(us) - 1)
    dt = t - ts[idx]
    u = us[idx]
    v = vs[idx] + dt * u
    s = np.clip(ss[idx] + dt * vs[idx] + 0.5 * dt * dt * u, ss[0], ss[-1])
    d1, d2 = path(s, 1), path(s, 2)
    return path(s), d1 * v[:, None], d2 * (v * v)[:, None] + d1 * u[:, None]


def constant_velocity_duration(waypoints: np.ndarray | list, limits: JointLimits = BAXTER_ARM_LIMITS) -> float:
    """Duration of the baseline timing: one constant path speed with accelerate/decelerate ramps.

    The classic uniform-scaling timing of the same spline: the cruise speed is
    the highest that keeps every joint under its velocity limit (and under its
    acceleration limit from path curvature, q'' * sdot^2) *everywhere* on the
    path; the path acceleration of the two ramps is the lowest that keeps
    q' * sddot within the acceleration limits everywhere.  TOPP-RA instead
    adapts speed and acceleration to each point of the path.
    """
    pts = dedupe_waypoints(np.asarray(waypoints, dtype=float))
    if len(pts) < 2:
        return 0.0
    path = _spline(pts, limits)
    length = float(path.path_interval[1])
    ss = np.linspace(0.0, length, 400)
    d1 = np.abs(path(ss, 1))
    d2 = np.abs(path(ss, 2))
    with np.errstate(divide="ignore"):
        speed = float(min(np.min(limits.velocity / d1), np.min(np.sqrt(limits.acceleration / d2))))
        accel = float(np.min(limits.acceleration / d1))
    if length >= speed * speed / accel:
        return length / speed + speed / accel
    return 2.0 * float(np.sqrt(length / accel))
