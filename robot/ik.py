"""Inverse kinematics for one Baxter arm, within the URDF joint limits.

Why our own solver instead of ``pybullet.calculateInverseKinematics``: PyBullet's
IK needs a live physics client, quietly returns configurations outside the
limits or far from the target, and cannot be verified without moving the
robot.  This is a damped-least-squares (Levenberg-Marquardt style) solver on
the pure-numpy FK of :mod:`htask.robot.kinematics` (the same numbers the URDF
is generated from), with joint-limit clamping, a null-space pull toward a rest
pose, and deterministic restarts.  Every answer is verified: endpoint position
error below ``position_tolerance_m`` (default 1 mm; the contract is < 2 mm),
orientation error below ``orientation_tolerance_rad``, all joints inside the
limits.  Otherwise it raises a typed error the task tree can react to:

* :class:`htask.core.errors.Unreachable` - the point is farther from the
  shoulder than the arm can reach (fact sheet section 8: 1.22 m from the S1
  point), so no solver could succeed;
* :class:`htask.core.errors.IKFailed` - within reach, but no configuration
  inside the limits reaches the pose.

Targets are in the **world** frame (Baxter's base at ``base_position``,
default ``(0, 0, BASE_HEIGHT_M)``) and refer to the ``*_gripper`` endpoint.

API: ``ArmIK(side).solve(position, rotation, seed=q)`` and
``ArmIK(side).solve_top_down(position, yaw, seed=q)`` -> :class:`IKResult`;
``top_down_rotation(yaw)`` gives the gripper-pointing-down orientation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from htask.core.errors import IKFailed, Unreachable
from htask.robot.kinematics import BASE_HEIGHT_M
from htask.robot import kinematics as kin

MAX_REACH_M = 1.22
"""Largest endpoint distance from the zero-pose S1 point found over the joint limits (fact sheet section 8)."""


@dataclass(frozen=True)
class IKResult:
    """A verified IK solution."""

    q: np.ndarray
    position_error_m: float
    orientation_error_rad: float
    iterations: int
    attempts: int


def top_down_rotation(yaw: float) -> np.ndarray:
    """Gripper z axis straight down, gripper x axis at ``yaw`` about world z (fingers close along y)."""
    c, s = np.cos(yaw), np.sin(yaw)
    # Rz(yaw) @ Rx(pi): x -> (c, s, 0), y -> (s, -c, 0), z -> (0, 0, -1)
    return np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


def rotation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle, world frame) turning ``current`` into ``target``."""
    r = target @ current.T
    cos_angle = np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0)
    angle = float(np.arccos(cos_angle))
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    norm = np.linalg.norm(axis)
    if angle < 1e-9:
        return 0.5 * axis
    if norm < 1e-9:  # angle close to pi: take the axis from the symmetric part
        sym = (r + np.eye(3)) / 2.0
        axis = sym[:, int(np.argmax(np.diag(sym)))]
        return angle * axis / np.linalg.norm(axis)
    return angle * axis / norm


class ArmIK:
    """IK for one arm; deterministic (the restart generator has a fixed seed)."""

    def __init__(self, side: str, base_position: Sequence[float] = (0.0, 0.0, BASE_HEIGHT_M), *,
                 rest_pose: Sequence[float] | None = None, position_tolerance_m: float = 1e-3,
                 orientation_tolerance_rad: float = 0.01, max_iterations: int = 150, restarts: int = 12,
                 damping: float = 0.05, seed: int = 0) -> None:
        self.side = side
        self.spec = kin.ARMS[side]
        self.base_position = np.asarray(base_position, dtype=float)
        self.lower = np.asarray(self.spec.lower)
        self.upper = np.asarray(self.spec.upper)
        self.rest = np.asarray(rest_pose if rest_pose is not None else kin.NAMED_POSES["untuck"][side], dtype=float)
        self.position_tolerance_m = position_tolerance_m
        self.orientation_tolerance_rad = orientation_tolerance_rad
        self.max_iterations = max_iterations
        self.restarts = restarts
        self.damping = damping
        self.seed = seed
        self.shoulder = kin.fk_frames(side, np.zeros(7))[1][:3, 3]  # S1 point in base

    # ------------------------------------------------------------------ public
    def reachable(self, position: Sequence[float]) -> bool:
        """Cheap necessary condition: within the arm's maximal reach of the shoulder."""
        local = np.asarray(position, dtype=float) - self.base_position
        return bool(np.linalg.norm(local - self.shoulder) <= MAX_REACH_M)

    def solve_top_down(self, position: Sequence[float], yaw: float = 0.0, seed: Sequence[float] | None = None,
                       *, allow_flip: bool = True) -> IKResult:
        """Endpoint at ``position`` pointing straight down with ``yaw``.

        A parallel gripper is symmetric under a half turn, so with
        ``allow_flip`` the solver also accepts ``yaw + pi`` and keeps whichever
        solution is closer to the seed (less wrist travel).
        """
        yaws = [yaw, yaw + np.pi] if allow_flip else [yaw]
        best: IKResult | None = None
        failure: IKFailed | None = None
        reference = np.asarray(seed, dtype=float) if seed is not None else self.rest
        for candidate in yaws:
            try:
                result = self.solve(position, top_down_rotation(candidate), seed)
            except IKFailed as exc:
                failure = exc
                continue
            if best is None or np.linalg.norm(result.q - reference) < np.linalg.norm(best.q - reference):
                best = result
        if best is None:
            assert failure is not None
            raise failure
        return best

    def solve(self, position: Sequence[float], rotation: np.ndarray | None = None,
              seed: Sequence[float] | None = None, *, max_attempts: int | None = None) -> IKResult:
        """Joint angles putting the endpoint at ``position`` (world) with ``rotation`` (3x3, world).

        ``rotation=None`` solves for position only.  ``max_attempts`` caps the
        starts tried (the seed first, then the rest and neutral poses, then the
        random restarts): ``max_attempts=1`` asks only "is there a solution
        continuous with the seed?", which fails in one descent instead of
        fifteen when the answer is no.
        """
        target = np.asarray(position, dtype=float) - self.base_position
        if not self.reachable(position):
            distance = float(np.linalg.norm(target - self.shoulder))
            raise Unreachable(f"{self.side} arm: target {np.round(position, 3).tolist()} is {distance:.2f} m from the "
                              f"shoulder, beyond the {MAX_REACH_M} m reach")
        best_error = np.inf
        for attempt, start in enumerate(self._starts(seed, max_attempts), start=1):
            q, iterations, pos_err, ori_err = self._descend(np.clip(start, self.lower, self.upper), target, rotation)
            if pos_err <= self.position_tolerance_m and ori_err <= self.orientation_tolerance_rad \
                    and self.spec.within_limits(q):
                return IKResult(q, pos_err, ori_err, iterations, attempt)
            best_error = min(best_error, pos_err)
        raise IKFailed(f"{self.side} arm: no configuration within the joint limits reaches "
                       f"{np.round(position, 3).tolist()} (best position error {best_error * 1000:.1f} mm)")

    # ------------------------------------------------------------------ solver
    def _starts(self, seed: Sequence[float] | None, max_attempts: int | None):
        """Start configurations in order, made only when asked for (the first one usually converges;
        drawing all random restarts up front was a third of the IK time).  Same sequence as eager."""
        fixed = ([np.asarray(seed, dtype=float)] if seed is not None else []) + \
            [self.rest, np.asarray(kin.NAMED_POSES["neutral"][self.side])]
        limit = len(fixed) + self.restarts if max_attempts is None else max(1, max_attempts)
        for start in fixed[:limit]:
            yield start
        rng = None
        for _ in range(max(0, limit - len(fixed))):
            if rng is None:
                rng = np.random.default_rng(self.seed)
            yield rng.uniform(self.lower, self.upper)

    def _errors(self, q: np.ndarray, target: np.ndarray, rotation: np.ndarray | None):
        jac, tip = kin.jacobian(self.side, q)
        e_pos = target - tip[:3, 3]
        pos_err = math.sqrt(e_pos.dot(e_pos))
        if rotation is None:
            return jac[:3], e_pos, e_pos, pos_err, 0.0
        e_rot = rotation_error(rotation, tip[:3, :3])
        return jac, np.concatenate([e_pos, e_rot]), e_pos, pos_err, math.sqrt(e_rot.dot(e_rot))

    def _descend(self, q: np.ndarray, target: np.ndarray, rotation: np.ndarray | None):
        """Damped least squares with clamping; returns (q, iterations, position error, orientation error)."""
        # The constant matrices are built once per descent, not per iteration (this loop runs
        # thousands of times per plan; numpy's per-call overhead dominates at this size).
        m = 3 if rotation is None else 6
        damped = self.damping ** 2 * np.eye(m)
        regular = 1e-6 * np.eye(m)
        eye7 = np.eye(7)
        lower, upper, rest = self.lower, self.upper, self.rest
        pos_stop, ori_stop = self.position_tolerance_m * 0.1, self.orientation_tolerance_rad * 0.1
        pos_err = ori_err = np.inf
        iterations = 0
        for iterations in range(1, self.max_iterations + 1):
            jac, err, _, pos_err, ori_err = self._errors(q, target, rotation)
            if pos_err < pos_stop and ori_err < ori_stop:
                break
            jac_t = jac.T
            jjt = jac.dot(jac_t)
            dq = jac_t.dot(np.linalg.solve(jjt + damped, err))
            # Null-space pull toward the rest pose keeps the elbow and wrist away from their limits.
            pinv = jac_t.dot(np.linalg.inv(jjt + regular))
            dq += (eye7 - pinv.dot(jac)).dot(0.1 * (rest - q))
            step = np.abs(dq).max()
            if step > 0.4:
                dq *= 0.4 / step
            q = np.minimum(np.maximum(q + dq, lower), upper)
        else:
            _, _, _, pos_err, ori_err = self._errors(q, target, rotation)
        return q, iterations, pos_err, ori_err


def solve_top_down(side: str, position: Sequence[float], yaw: float = 0.0,
                   seed: Sequence[float] | None = None) -> IKResult:
    """Convenience wrapper: a default :class:`ArmIK` for ``side``."""
    return ArmIK(side).solve_top_down(position, yaw, seed)
