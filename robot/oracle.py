"""Ground truth, for judging only: true object poses, the verdict on an action, what moved.

Why its own module (the ravens layout): the arm's action program
(:mod:`htask.robot.planning`, run by :mod:`htask.robot.execution`) decides from perception alone; whether it
*succeeded* is a question about the true world state, asked here and nowhere
else.  Before this the verdict measured the object against the target the
robot itself had sighted (head-camera noise included), checked only the
centre, and could not tell a tilted object on the plate's edge from a placed
one.

:func:`judge` asks, after the arm let go and the scene settled:

1. **upright**: the object's z axis within :data:`UPRIGHT_TOLERANCE_DEG` of
   vertical, and the object above the table top (not on the floor);
2. **supported** by its target: its bottom on the support's true top (the
   table for a named place, the true top of the object it was stacked on)
   within :data:`SUPPORT_GAP_M`, and its centre over the support's footprint;
3. **position error**: its centre from the true target centre (the named
   place, the support's true centre, or for a pour the object's own pose
   before the action), within :data:`PLACE_TOLERANCE_M`;
4. **nothing else moved** more than :data:`DISTURB_TOLERANCE_M`.

For a pour, :func:`pour_check` is asked at the moment of pouring (the team
relays the program's notice): the object tilted, its centre above the true
cup and within the cup's radius plus the tolerance of it.

Failures are typed from :mod:`htask.core.failures`: ``knocked_over`` (1),
``slipped`` (2, 3), ``disturbed`` (4).  An object removed from the world
mid-run has no pose; it is reported, never raised (``KeyError`` used to end
the run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterable

import numpy as np

from htask.core.errors import Disturbed, KnockedOver, Misplaced

if TYPE_CHECKING:
    from htask.recipes.scene import SceneObject
    from htask.recipes.team import ActionOutcome
    from htask.robot.world import World

PLACE_TOLERANCE_M = 0.025
DISTURB_TOLERANCE_M = 0.01
UPRIGHT_TOLERANCE_DEG = 20.0
SUPPORT_GAP_M = 0.015
"""The object's bottom may float or sink this much relative to its support's top (contact slop, noise)."""


class Oracle:
    """Ground-truth object poses of one world, for scoring only (never for deciding what to do)."""

    def __init__(self, world: "World") -> None:
        self._world = world

    def object_pose(self, instance: str) -> tuple[np.ndarray, np.ndarray]:
        """(position, quaternion xyzw) of an instance's body in the world frame; KeyError if absent."""
        body = self._world.bodies.body_of_instance.get(instance)
        if body is None:
            raise KeyError(instance)
        return self._world.object_pose(body)

    def pose_or_none(self, instance: str) -> tuple[np.ndarray, np.ndarray] | None:
        """Like :meth:`object_pose`, None for an instance no longer in the world."""
        body = self._world.bodies.body_of_instance.get(instance)
        return None if body is None else self._world.object_pose(body)

    def poses(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return {name: self._world.object_pose(body) for name, body in self._world.bodies.body_of_instance.items()}

    def positions(self, names: Iterable[str] | None = None) -> dict[str, np.ndarray]:
        """Centre positions of ``names`` (default: every object) that are still in the world."""
        wanted = self._world.bodies.body_of_instance if names is None else names
        out = {}
        for name in wanted:
            pose = self.pose_or_none(name)
            if pose is not None:
                out[name] = pose[0]
        return out

    def body(self, instance: str) -> int:
        """Body id of an instance (evaluation and tests only)."""
        return self._world.bodies.body_of_instance[instance]


@dataclass(frozen=True)
class Expectation:
    """What an action should leave behind, in terms the oracle can check on the true state.

    ``place_xy`` for a named place; ``support`` for a stack (the instance it
    goes on); neither for a pour (the object goes back where it was).
    """

    obj: "SceneObject"
    place_xy: tuple[float, float] | None = None
    support: "SceneObject | None" = None


def tilt_deg(quaternion: np.ndarray) -> float:
    """Angle between a body's z axis and the world's vertical."""
    x, y, z, w = (float(v) for v in quaternion)
    zz = 1.0 - 2.0 * (x * x + y * y)  # R[2, 2]
    return math.degrees(math.acos(max(-1.0, min(1.0, zz))))


def moved_objects(before: dict[str, np.ndarray], after: dict[str, np.ndarray],
                  tolerance: float = DISTURB_TOLERANCE_M) -> dict[str, float]:
    """name -> distance for every object whose centre moved more than ``tolerance`` (removed: inf)."""
    out = {}
    for name, pos in before.items():
        now = after.get(name)
        d = float("inf") if now is None else float(np.linalg.norm(now - pos))
        if d > tolerance:
            out[name] = d
    return out


def judge(world: "World", expect: Expectation, before: dict[str, np.ndarray], duration_s: float,
          details: dict | None = None) -> "ActionOutcome":
    """The verdict on one action from the true world state (see the module docstring)."""
    from htask.recipes.team import ActionOutcome

    oracle: Oracle = world.oracle
    obj = expect.obj
    info: dict = dict(details or {})
    pose = oracle.pose_or_none(obj.instance)
    if pose is None:
        exc = Misplaced(f"{obj.instance} is no longer in the world")
        return ActionOutcome(False, duration_s, exc.kind, str(exc), {**info, "placement_error_m": None})
    center, quat = pose
    table_top = world.scene.table.top_height_m
    if expect.support is not None:
        support_pose = oracle.pose_or_none(expect.support.instance)
        if support_pose is None:
            exc = Misplaced(f"{expect.support.instance}, the support for {obj.instance}, is no longer in the world")
            return ActionOutcome(False, duration_s, exc.kind, str(exc), {**info, "placement_error_m": None})
        s_center = support_pose[0]
        support_top = float(s_center[2]) + expect.support.height_m / 2
        target = np.array([s_center[0], s_center[1], support_top + obj.height_m / 2])
        reach = _footprint_half(expect.support)
    elif expect.place_xy is not None:
        support_top = table_top
        target = np.array([expect.place_xy[0], expect.place_xy[1], table_top + obj.height_m / 2])
        reach = PLACE_TOLERANCE_M
    else:  # a pour: back where it was
        start = before.get(obj.instance)
        target = np.asarray(start if start is not None else center, dtype=float)
        support_top = float(target[2]) - obj.height_m / 2
        reach = PLACE_TOLERANCE_M
    error = float(np.linalg.norm(center - target))
    tilt = tilt_deg(quat)
    bottom_gap = float(center[2]) - obj.height_m / 2 - support_top
    offset_xy = float(np.linalg.norm(center[:2] - target[:2]))
    present = oracle.positions(k for k in before if k != obj.instance)
    # An object taken out of the world (a fault, not this arm's doing) is not 'disturbed' by the action.
    moved = moved_objects({k: v for k, v in before.items() if k in present}, present)
    info.update(placement_error_m=round(error, 4), tilt_deg=round(tilt, 1),
                support_gap_m=round(bottom_gap, 4),
                disturbed=sorted(moved), disturbed_by_m={k: round(v, 4) for k, v in sorted(moved.items())})
    if tilt > UPRIGHT_TOLERANCE_DEG or float(center[2]) < table_top:
        exc = KnockedOver(f"{obj.instance} ended tilted {tilt:.0f} degrees" if float(center[2]) >= table_top
                          else f"{obj.instance} fell off the table")
        return ActionOutcome(False, duration_s, exc.kind, str(exc), info)
    if abs(bottom_gap) > SUPPORT_GAP_M or offset_xy > reach:
        exc = Misplaced(f"{obj.instance} is not on its target support (bottom {bottom_gap * 100:+.1f} cm from its "
                        f"top, {offset_xy * 100:.1f} cm off centre)")
        return ActionOutcome(False, duration_s, exc.kind, str(exc), info)
    if error > PLACE_TOLERANCE_M:
        exc = Misplaced(f"{obj.instance} ended {error * 100:.1f} cm from its target")
        return ActionOutcome(False, duration_s, exc.kind, str(exc), info)
    if moved:
        exc = Disturbed(f"moving {obj.instance} disturbed {', '.join(sorted(moved))}")
        return ActionOutcome(False, duration_s, exc.kind, str(exc), info)
    return ActionOutcome(True, duration_s, None, "", info)


POUR_TILT_MIN_DEG = 25.0
"""A pour counts when the object is tilted at least this much (the program tilts to 85 degrees)."""


def pour_check(world: "World", obj: str, cup: str) -> dict:
    """At the pour: is ``obj`` tilted, with its centre over the true cup's opening (plus its own radius)?"""
    oracle: Oracle = world.oracle
    held, target = oracle.pose_or_none(obj), oracle.pose_or_none(cup)
    if held is None or target is None:
        return {"over_cup": False, "offset_m": None, "tilt_deg": None}
    cup_spec = next((o for o in world.scene.objects if o.instance == cup), None)
    reach = (cup_spec.size[0] if cup_spec is not None else 0.03) + PLACE_TOLERANCE_M
    offset = float(np.linalg.norm(held[0][:2] - target[0][:2]))
    tilt = tilt_deg(held[1])
    return {"over_cup": bool(offset <= reach and tilt >= POUR_TILT_MIN_DEG and held[0][2] > target[0][2]),
            "offset_m": round(offset, 4), "tilt_deg": round(tilt, 1)}


def _footprint_half(obj: "SceneObject") -> float:
    """Half the smaller footprint extent: a centre within it stands on the object."""
    if obj.shape == "box":
        return min(obj.size[0], obj.size[1]) / 2
    return float(obj.size[0])
