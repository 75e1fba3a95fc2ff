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
  samples *between* its grid points still respect the real limits;
* no path inside the joint range is refused a timing (issue 13): a grid that
  stays one interval is split (TOPP-RA cannot start and stop at rest on one
  constant-acceleration interval: a straight move under 0.15 rad got an
  infinite duration and an OverflowError), and if TOPP-RA still fails, or a
  sample is not finite or over a limit, a uniform-speed timing (half the
  acceleration budget each for the ramps and the curvature) replaces it, and
  for a spline that leaves the joint range, each straight piece is timed
  rest-to-rest.  ``optimal_duration_s`` stays TOPP-RA's own duration
  whenever it had one.

Cost: TOPP-RA's Python loops run once per grid point, so the grid is the
price of a segment.  ``toppra``'s own proposal (through ``TOPPRA``: intervals
of at most 0.05 and an error bound of 1e-3) then doubles the grid to at least
100 points (129 on our paths).
:func:`gridpoints` keeps the curvature refinement (a grid interval is halved
while 0.5 * |q''| * ds^2 exceeds :data:`GRID_MAX_ERROR` or it is longer than
:data:`GRID_MAX_STEP`) without the 100-point floor: about 22 points on the
paper's segments, whose timed durations come out 0.3 % longer in total (1.5 %
for the worst segment) than on the library's grid, and no sample over a limit
on them or on 60 wiggly random paths (``python -m bench.sim`` reports both; a
uniform grid of 40 points broke the acceleration limit on such paths).  The two constraint objects are
built once per limits and margin: their constructors format every limit
array into assertion messages (a third of a millisecond per segment).

``toppra`` imports scipy and matplotlib, so it is imported only when a path is
actually timed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from htask.core.errors import RobotError
from htask.core.failures import IK_FAILED
from htask.core.rates import CONTROL_RATE_HZ
from htask.robot.limits_check import BAXTER_ARM_LIMITS, JointLimits, check_samples

PARAMETRIZER = "ParametrizeConstAccel"
DEFAULT_MARGIN = 0.95
GRID_MAX_ERROR = 5e-4
"""rad: largest 0.5 * |q''| * ds^2 on a grid interval (``TOPPRA``'s default: 1e-3, plus a 100-point floor)."""
GRID_MAX_STEP = 0.15
"""Longest grid interval, in path length (joint-space chord, rad)."""
GRID_MIN_INTERVALS = 4
"""A grid that stays one interval is split into this many: on a single interval TOPP-RA's constant path
acceleration cannot start and stop at rest, so a short straight move (under ``GRID_MAX_STEP``, no
curvature to refine on) got an infinite duration.  Longer grids are left as they were."""
_CONSTRAINTS: dict[tuple[int, float], tuple[JointLimits, list]] = {}


class TrajectoryFailed(RobotError):
    """TOPP-RA found no feasible timing (should not happen for rest-to-rest paths within limits)."""

    kind = IK_FAILED


@dataclass(frozen=True)
class SampledTrajectory:
    """A timed joint trajectory sampled every ``1/rate_hz`` s (last sample exactly at the end).

    ``optimal_duration_s`` is TOPP-RA's continuous duration; ``duration_s`` is
    the time of the last sample, which equals it (the end is sampled exactly)
    unless a fallback timing made the samples (then it is longer).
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
        elif len(points) == 3:
            # Three points: "not-a-knot" is the parabola through them.  The same parabola as a spline
            # clamped to its end slopes, because scipy solves the 3-point not-a-knot case with a dense
            # scipy.linalg.solve that costs 0.1-5 ms (BLAS threads) instead of microseconds.
            f01 = (points[1] - points[0]) / (ss[1] - ss[0])
            f12 = (points[2] - points[1]) / (ss[2] - ss[1])
            f012 = (f12 - f01) / (ss[2] - ss[0])
            start = f01 + f012 * (ss[0] - ss[1])
            end = f01 + f012 * (2 * ss[2] - ss[0] - ss[1])
            path = ta.SplineInterpolator(ss, points, bc_type=((1, start), (1, end)))
        else:
            path = ta.SplineInterpolator(ss, points, bc_type="not-a-knot")
        probe = path(np.linspace(0.0, ss[-1], 20 * len(points)))
        if np.all(probe >= limits.lower - 1e-9) and np.all(probe <= limits.upper + 1e-9):
            return path
        points = _refine(points)
    raise TrajectoryFailed("the joint path leaves the joint range between its waypoints")


def gridpoints(path, max_error: float = GRID_MAX_ERROR, max_step: float = GRID_MAX_STEP) -> np.ndarray:
    """TOPP-RA grid on ``path``: intervals halved until short and flat enough (vectorised per pass)."""
    points = np.array([float(path.path_interval[0]), float(path.path_interval[1])])
    for _ in range(30):
        step = np.diff(points)
        mids = points[:-1] + 0.5 * step
        error = 0.5 * np.abs(np.atleast_2d(path(mids, 2))).max(axis=1) * step * step
        split = (step > max_step) | (error > max_error)
        if not split.any():
            break
        points = np.sort(np.concatenate([points, mids[split]]))
    if len(points) == 2:
        points = np.linspace(points[0], points[1], GRID_MIN_INTERVALS + 1)
    return points


def _constraints(limits: JointLimits, margin: float) -> list:
    """TOPP-RA's velocity and acceleration constraints for ``limits`` scaled by ``margin`` (built once)."""
    key = (id(limits), margin)
    cached = _CONSTRAINTS.get(key)
    if cached is not None and cached[0] is limits:
        return cached[1]
    import toppra.constraint as constraint

    vlim = limits.velocity * margin
    alim = limits.acceleration * margin
    made = [
        constraint.JointVelocityConstraint(np.column_stack([-vlim, vlim])),
        constraint.JointAccelerationConstraint(np.column_stack([-alim, alim])),
    ]
    _CONSTRAINTS[key] = (limits, made)
    return made


def time_parametrize(waypoints: np.ndarray | list, limits: JointLimits = BAXTER_ARM_LIMITS, *,
                     rate_hz: float = CONTROL_RATE_HZ, margin: float = DEFAULT_MARGIN,
                     dedupe_tol: float = 1e-6, library_grid: bool = False) -> SampledTrajectory:
    """Time a joint path rest-to-rest under ``limits`` and sample it at ``rate_hz``.

    ``waypoints`` is an (N, dof) array.  The TOPP-RA grid comes from
    :func:`gridpoints`, or with ``library_grid`` from toppra's own (finer)
    proposal, the reference the benchmark compares against.  Raises
    :class:`TrajectoryFailed` if a waypoint lies outside the joint range or
    TOPP-RA finds no timing.
    """
    started = time.perf_counter()
    pts = dedupe_waypoints(np.asarray(waypoints, dtype=float), dedupe_tol)
    dof = pts.shape[1] if pts.ndim == 2 and pts.shape[1] else limits.dof
    if pts.shape[0] < 2:
        return SampledTrajectory.make_empty(dof, rate_hz)
    if np.any(pts < limits.lower - 1e-9) or np.any(pts > limits.upper + 1e-9):
        raise TrajectoryFailed("a waypoint lies outside the joint range")

    import toppra.algorithm as algo

    try:
        path = _spline(pts, limits)
    except TrajectoryFailed:
        if len(pts) == 2:
            raise
        return _stop_and_go(pts, limits, rate_hz, margin, library_grid, started)
    grid = None if library_grid else gridpoints(path)
    # The solver named: toppra otherwise probes for optional solver packages on every call.
    instance = algo.TOPPRA(_constraints(limits, margin), path, gridpoints=grid, solver_wrapper="seidel",
                           parametrizer=PARAMETRIZER)
    try:
        timed = instance.compute_trajectory(0.0, 0.0)
    except (ArithmeticError, ValueError):
        timed = None
    topp = float(timed.duration) if timed is not None else float("nan")
    feasible = bool(np.isfinite(topp) and topp > 0.0)
    if feasible:
        duration = topp
        t = _sample_times(duration, rate_hz)
        q, qd, qdd = _sample(timed, path, t)
        feasible = _within(q, qd, qdd, limits)
    if not feasible:
        # Never fail a path that lies in the joint range: the uniform-speed timing (half the acceleration
        # budget each for ramps and curvature) is feasible, and stopping at every waypoint is the last resort.
        duration, t, q, qd, qdd = _uniform_timing(path, limits, rate_hz)
        if not _within(q, qd, qdd, limits):
            if len(pts) > 2:
                return _stop_and_go(pts, limits, rate_hz, margin, library_grid, started)
            raise TrajectoryFailed("no timing within the limits for a straight move (should not happen)")
    # Pin the ends exactly: rest at the given start and goal.
    q[0], q[-1] = pts[0], pts[-1]
    qd[0] = qd[-1] = 0.0
    # The optimum stays TOPP-RA's own where it had one, even when the samples come from the fallback.
    optimum = topp if np.isfinite(topp) and topp > 0.0 else duration
    return SampledTrajectory(t, q, qd, qdd, rate_hz, optimum, time.perf_counter() - started,
                             len(instance.problem_data.gridpoints), pts)


def _stop_and_go(pts: np.ndarray, limits: JointLimits, rate_hz: float, margin: float, library_grid: bool,
                 started: float) -> SampledTrajectory:
    """Each straight piece of the polyline timed rest-to-rest, back to back.

    The fallback when no spline through the waypoints stays inside the joint range (waypoints on a
    joint's limit): a straight piece between two in-range points is in range, and stopping at
    every corner keeps the joint velocities continuous.
    """
    parts = [time_parametrize(pts[i:i + 2], limits, rate_hz=rate_hz, margin=margin, library_grid=library_grid)
             for i in range(len(pts) - 1)]
    parts = [p for p in parts if not p.empty]
    t, q, qd, qdd = [parts[0].t], [parts[0].q], [parts[0].qd], [parts[0].qdd]
    offset = parts[0].duration_s
    for part in parts[1:]:
        t.append(part.t[1:] + offset)
        q.append(part.q[1:])
        qd.append(part.qd[1:])
        qdd.append(part.qdd[1:])
        offset += part.duration_s
    return SampledTrajectory(np.concatenate(t), np.vstack(q), np.vstack(qd), np.vstack(qdd), rate_hz,
                             sum(p.optimal_duration_s for p in parts), time.perf_counter() - started,
                             sum(p.gridpoints for p in parts), pts)


def _within(q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, limits: JointLimits) -> bool:
    """Every sample finite and within the position, velocity and acceleration limits."""
    if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(qdd))):
        return False
    return check_samples(q, qd, qdd, limits).total == 0


def _sample_times(duration: float, rate_hz: float) -> np.ndarray:
    """0, 1/rate, ... and the end exactly (a last short interval rather than overshooting it)."""
    n = int(np.floor(duration * rate_hz + 1e-9))
    t = np.arange(n + 1) / rate_hz
    if t[-1] < duration - 1e-9:
        t = np.append(t, duration)
    else:
        t[-1] = duration
    return t


def _uniform_timing(path, limits: JointLimits, rate_hz: float
                    ) -> tuple[float, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A trapezoidal path-speed timing of ``path``, within the limits by construction (the fallback).

    Half the acceleration budget goes to the ramps (q' * s'') and half to the curvature (q'' * s'^2),
    so their sum stays under the limit wherever both act at once.
    """
    length = float(path.path_interval[1] - path.path_interval[0])
    probe = np.linspace(float(path.path_interval[0]), float(path.path_interval[1]), 200)
    d1 = np.abs(np.atleast_2d(path(probe, 1))).max(axis=0)
    d2 = np.abs(np.atleast_2d(path(probe, 2))).max(axis=0)
    with np.errstate(divide="ignore"):
        speed = float(min(np.min(limits.velocity / np.maximum(d1, 1e-12)),
                          np.min(np.sqrt(0.5 * limits.acceleration / np.maximum(d2, 1e-12)))))
        accel = float(np.min(0.5 * limits.acceleration / np.maximum(d1, 1e-12)))
    if length >= speed * speed / accel:
        ramp, cruise = speed / accel, length / speed - speed / accel
    else:
        ramp, cruise = float(np.sqrt(length / accel)), 0.0
        speed = accel * ramp
    duration = 2.0 * ramp + cruise
    t = _sample_times(duration, rate_hz)
    up, down = t < ramp, t > ramp + cruise
    s = np.where(up, 0.5 * accel * t * t, speed * (t - 0.5 * ramp))
    rest = duration - t
    s = np.where(down, length - 0.5 * accel * rest * rest, s)
    sd = np.where(up, accel * t, np.where(down, accel * rest, speed))
    sdd = np.where(up, accel, np.where(down, -accel, 0.0))
    s = np.clip(s + float(path.path_interval[0]), float(path.path_interval[0]), float(path.path_interval[1]))
    d1s, d2s = np.atleast_2d(path(s, 1)), np.atleast_2d(path(s, 2))
    return duration, t, np.atleast_2d(path(s)), d1s * sd[:, None], d2s * (sd * sd)[:, None] + d1s * sdd[:, None]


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
