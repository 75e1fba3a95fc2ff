"""Jerk-limited point-to-point moves with Ruckig, re-targetable while they run.

TOPP-RA (:mod:`htask.robot.trajectory`) times a *known* path offline.  The
final approach to an object is different: the object may be pushed while the
arm is on its way (the paper's dynamic environment), so the goal must be
allowed to change mid-motion without a stop.  Ruckig computes, every control
cycle (1/240 s), a time-optimal jerk-limited trajectory from the arm's current
position, velocity *and acceleration* to the current target, so changing the
target simply bends the motion, keeping velocity, acceleration and jerk
continuous and within limits.

Limits: Baxter's velocity and acceleration limits (fact sheet section 6, see
:mod:`htask.robot.limits_check`) and the jerk bound :data:`ARM_JERK_LIMIT`
(10 rad/s^3), which is our own choice because none is published.  Phase
synchronisation is requested so that a rest-to-rest move is a straight line in
joint space (all joints start and stop together, proportionally); Ruckig falls
back to time synchronisation when a re-targeted state makes that impossible.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from htask.core.errors import RobotError
from htask.core.failures import IK_FAILED
from htask.robot.limits_check import BAXTER_ARM_LIMITS, JointLimits
from htask.core.rates import CONTROL_RATE_HZ
from htask.robot.trajectory import SampledTrajectory

ONLINE_MARGIN = 0.99
"""Ruckig meets its limits exactly; 1 % keeps round-off from counting as a violation."""


class OnlineMoveFailed(RobotError):
    """Ruckig rejected the input (a target outside the limits, or an internal error)."""

    kind = IK_FAILED


@dataclass(frozen=True)
class MoveState:
    """The arm's commanded state after one control cycle."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    finished: bool


class OnlineMove:
    """One arm's Ruckig move, advanced one control cycle per :meth:`step`.

    ``retarget`` may be called at any time; the next :meth:`step` plans from the
    current state to the new target.  ``retargets`` counts how often the goal
    actually changed.
    """

    def __init__(self, q_start: np.ndarray, q_target: np.ndarray, limits: JointLimits = BAXTER_ARM_LIMITS,
                 *, rate_hz: float = CONTROL_RATE_HZ, margin: float = ONLINE_MARGIN) -> None:
        from ruckig import InputParameter, OutputParameter, Ruckig, Synchronization

        self.limits = limits
        self.dof = limits.dof
        self.dt = 1.0 / rate_hz
        self._result_finished = None
        self._otg = Ruckig(self.dof, self.dt)
        self._inp = InputParameter(self.dof)
        self._out = OutputParameter(self.dof)
        inp = self._inp
        inp.current_position = list(map(float, q_start))
        inp.current_velocity = [0.0] * self.dof
        inp.current_acceleration = [0.0] * self.dof
        inp.target_velocity = [0.0] * self.dof
        inp.target_acceleration = [0.0] * self.dof
        inp.max_velocity = list(limits.velocity * margin)
        inp.max_acceleration = list(limits.acceleration * margin)
        inp.max_jerk = list(limits.jerk * margin)
        inp.synchronization = Synchronization.Phase
        self._check_target(q_target)
        inp.target_position = list(map(float, q_target))
        self.retargets = 0
        self.time_s = 0.0
        self.finished = False
        self.q = np.asarray(q_start, dtype=float).copy()
        self.qd = np.zeros(self.dof)
        self.qdd = np.zeros(self.dof)

    def _check_target(self, q_target: np.ndarray) -> None:
        q = np.asarray(q_target, dtype=float)
        if q.shape != (self.dof,) or np.any(q < self.limits.lower) or np.any(q > self.limits.upper):
            raise OnlineMoveFailed("Ruckig target outside the joint range")

    @property
    def target(self) -> np.ndarray:
        return np.array(self._inp.target_position)

    def retarget(self, q_target: np.ndarray, tol: float = 1e-6) -> bool:
        """Move the goal; returns whether it changed by more than ``tol`` (rad)."""
        q = np.asarray(q_target, dtype=float)
        if np.max(np.abs(q - self.target)) <= tol:
            return False
        self._check_target(q)
        self._inp.target_position = list(map(float, q))
        self.retargets += 1
        self.finished = False
        return True

    def remaining_s(self) -> float:
        """Time left on the current plan (after at least one step), else an estimate from a fresh plan."""
        if self.finished:
            return 0.0
        from ruckig import Result, Trajectory

        traj = Trajectory(self.dof)
        result = self._otg.calculate(self._inp, traj)
        if result not in (Result.Working, Result.Finished):
            raise OnlineMoveFailed(f"Ruckig could not plan the move ({result})")
        return float(traj.duration)

    def step(self) -> MoveState:
        """Advance one control cycle."""
        from ruckig import Result

        if self.finished:
            return MoveState(self.q, self.qd, self.qdd, True)
        result = self._otg.update(self._inp, self._out)
        if result not in (Result.Working, Result.Finished):
            raise OnlineMoveFailed(f"Ruckig could not plan the move ({result})")
        out = self._out
        self.q = np.array(out.new_position)
        self.qd = np.array(out.new_velocity)
        self.qdd = np.array(out.new_acceleration)
        out.pass_to_input(self._inp)
        self.time_s += self.dt
        self.finished = result == Result.Finished
        return MoveState(self.q, self.qd, self.qdd, self.finished)


def plan_point_to_point(q_start: np.ndarray, q_target: np.ndarray, limits: JointLimits = BAXTER_ARM_LIMITS,
                        *, rate_hz: float = CONTROL_RATE_HZ, max_steps: int = 100_000) -> SampledTrajectory:
    """A whole rest-to-rest Ruckig move, sampled at ``rate_hz`` (for planning and cost estimates)."""
    q0 = np.asarray(q_start, dtype=float)
    if np.max(np.abs(np.asarray(q_target, dtype=float) - q0)) <= 1e-9:
        return SampledTrajectory.make_empty(len(q0), rate_hz)
    move = OnlineMove(q0, q_target, limits, rate_hz=rate_hz)
    qs, qds, qdds = [q0], [np.zeros(len(q0))], [np.zeros(len(q0))]
    for _ in range(max_steps):
        state = move.step()
        qs.append(state.q)
        qds.append(state.qd)
        qdds.append(state.qdd)
        if state.finished:
            break
    else:
        raise OnlineMoveFailed("Ruckig move did not finish within its step budget")
    t = np.arange(len(qs)) / rate_hz
    return SampledTrajectory(t, np.array(qs), np.array(qds), np.array(qdds), rate_hz, float(t[-1]))
