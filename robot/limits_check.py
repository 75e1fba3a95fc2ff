"""Baxter's joint limits, and a monitor that counts every sample that breaks them.

Why a monitor of its own: TOPP-RA and Ruckig each promise to respect the limits
they are given, but the promise holds only for what they were told and only at
their own grid points.  Every trajectory the simulation actually executes is
therefore sampled again here, at the control rate, against the robot's limits;
the count is what ``htask run`` reports as ``limit_violations``.

Limits (fact sheet ``../shared/baxter/FACTS.md``):

* positions: the URDF joint ranges of section 2;
* velocities and accelerations: Rethink's own MoveIt configuration
  (``baxter_moveit_config/config/joint_limits.yaml``, section 6): 0.75 rad/s for
  s0..e1, 1.0 rad/s for the wrist, 2.0 rad/s^2 everywhere.  They are lower than
  the URDF velocities (1.5 / 4.0 rad/s), which are hardware maxima, and they are
  the only published acceleration limits from Rethink.
* jerk: nothing is published.  Ruckig needs a bound, so :data:`ARM_JERK_LIMIT`
  is a stated choice (10 rad/s^3: full acceleration is reached in 0.2 s), not a
  fact about the robot; it is not checked as a violation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ARM_JOINTS: tuple[str, ...] = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")
"""Arm joint suffixes, proximal to distal (the ``baxter_interface`` order)."""

ARM_POSITION_LOWER = np.array([-1.70167993878, -2.147, -3.05417993878, -0.05, -3.059, -1.57079632679, -3.059])
ARM_POSITION_UPPER = np.array([1.70167993878, 1.047, 3.05417993878, 2.618, 3.059, 2.094, 3.059])
ARM_VELOCITY_LIMIT = np.array([0.75, 0.75, 0.75, 0.75, 1.0, 1.0, 1.0])
ARM_ACCELERATION_LIMIT = np.full(7, 2.0)
ARM_JERK_LIMIT = np.full(7, 10.0)


@dataclass(frozen=True)
class JointLimits:
    """Per-joint bounds of one arm; arrays in :data:`ARM_JOINTS` order."""

    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray

    @property
    def dof(self) -> int:
        return len(self.lower)

    def scaled(self, factor: float) -> "JointLimits":
        """The same position range with velocity, acceleration and jerk scaled by ``factor``.

        Planners get slightly reduced limits so that interpolation between their
        grid points cannot push the executed samples past the real ones.
        """
        return JointLimits(self.lower, self.upper, self.velocity * factor, self.acceleration * factor,
                           self.jerk * factor)


BAXTER_ARM_LIMITS = JointLimits(ARM_POSITION_LOWER, ARM_POSITION_UPPER, ARM_VELOCITY_LIMIT,
                                ARM_ACCELERATION_LIMIT, ARM_JERK_LIMIT)

TOLERANCE = 1e-6
"""Absolute slack (rad, rad/s, rad/s^2) for floating-point round-off only."""


@dataclass
class ViolationCount:
    """How many samples broke a limit, by kind.  A sample counts once per kind, whatever the joint."""

    position: int = 0
    velocity: int = 0
    acceleration: int = 0
    samples: int = 0
    worst: dict[str, float] = field(default_factory=lambda: {"position": 0.0, "velocity": 0.0, "acceleration": 0.0})

    @property
    def total(self) -> int:
        return self.position + self.velocity + self.acceleration

    def add(self, other: "ViolationCount") -> None:
        self.position += other.position
        self.velocity += other.velocity
        self.acceleration += other.acceleration
        self.samples += other.samples
        for key, value in other.worst.items():
            self.worst[key] = max(self.worst[key], value)


def check_samples(q: np.ndarray, qd: np.ndarray | None, qdd: np.ndarray | None,
                  limits: JointLimits = BAXTER_ARM_LIMITS, tolerance: float = TOLERANCE) -> ViolationCount:
    """Count samples (rows) of ``q``/``qd``/``qdd`` outside ``limits``.

    ``worst`` records the largest excess beyond each bound, which is what one
    wants to see when a count is not zero.
    """
    count = ViolationCount()
    q = np.atleast_2d(np.asarray(q, dtype=float))
    if q.size == 0:
        return count
    count.samples = q.shape[0]
    excess = np.maximum(q - limits.upper, limits.lower - q).max(axis=1)
    count.position = int((excess > tolerance).sum())
    count.worst["position"] = max(0.0, float(excess.max()))
    if qd is not None:
        v = (np.abs(np.atleast_2d(qd)) - limits.velocity).max(axis=1)
        count.velocity = int((v > tolerance).sum())
        count.worst["velocity"] = max(0.0, float(v.max()))
    if qdd is not None:
        a = (np.abs(np.atleast_2d(qdd)) - limits.acceleration).max(axis=1)
        count.acceleration = int((a > tolerance).sum())
        count.worst["acceleration"] = max(0.0, float(a.max()))
    return count


class LimitMonitor:
    """Accumulates violations over everything one arm (or a team) executes."""

    def __init__(self, limits: JointLimits = BAXTER_ARM_LIMITS) -> None:
        self.limits = limits
        self.count = ViolationCount()

    def check(self, q: np.ndarray, qd: np.ndarray | None = None, qdd: np.ndarray | None = None) -> ViolationCount:
        """Check a block of samples and add them to the running count."""
        found = check_samples(q, qd, qdd, self.limits)
        self.count.add(found)
        return found

    @property
    def violations(self) -> int:
        return self.count.total
