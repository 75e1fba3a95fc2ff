"""One arm's pick and place (and pour), planned from perception: what to do, before anything moves.

The plan is run by :mod:`htask.robot.execution` (one physics step per
``next()``) and judged by :mod:`htask.robot.oracle` on the true world state;
this module only decides: grasp, IK waypoints, timed segments.

Sequence of a ``place`` action (all heights are of the gripper endpoint):

1. **to hover**: home -> above the object at a clearance height over every
   object on the table (TOPP-RA over IK waypoints);
2. **descend**: straight down (TOPP-RA over IK waypoints on the vertical line)
   to a pre-grasp point :data:`PREGRASP_ABOVE_TOP_M` above the object's top;
3. **approach**: pre-grasp -> grasp point, a Ruckig jerk-limited move
   re-targeted online: the hand camera re-detects the object's tag every
   :data:`htask.robot.execution.REPERCEIVE_EVERY` steps, and if it moved (someone pushed it) the IK
   goal is recomputed and Ruckig bends the motion toward it.  Ruckig moves on
   a straight line in *joint* space; over the whole hover height that line
   bows up to 12 mm sideways in Cartesian space, enough for an open finger to
   land on a 4 cm-wide object and tip it over, so the joint-space part is
   kept to the last few centimetres;
4. **grasp**: close the fingers, then attach only if the closed gripper is on
   the object (:mod:`htask.robot.grasp`);
5. **lift** straight up to the carry height (clear of every object, counting
   the held object's own length below the fingers);
6. **carry** at that height to above the destination;
7. **lower** until the object's bottom is :data:`DROP_CLEARANCE_M` above its
   support (the table, or the top of the object it is stacked on);
8. **release** and **retreat** up and back home.

A ``pour`` action carries the object above the cup, tilts it by turning the
gripper about a horizontal axis (through the endpoint, IK per tilt step) and
back, then puts it back where it was picked up.

Where things are comes **only** from perception (tag detections, through
:mod:`htask.robot.perception`); the scene file tells the robot which tag an
instance carries and its shape and size (what a person would tell it), never
its pose.  Collision awareness: every free-space segment (to hover, carry,
retreat) is checked against the world's geometry at sampled configurations
(arm links vs objects and table, the held object excluded) and its endpoint
must not dip below the lower of its two ends; a dipping segment gets more
Cartesian waypoints, a colliding one is a typed failure.

Success is not decided here: after the arm has let go and the scene settled,
:func:`htask.robot.oracle.judge` checks the true world state against the
plan's :class:`~htask.robot.oracle.Expectation` (position error, upright,
supported by the target, nothing else moved).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np

from htask.core.errors import IKFailed, ObjectNotFound, RobotError, Unreachable
from htask.core.failures import UNREACHABLE
from htask.core.rates import CONTROL_RATE_HZ
from htask.recipes.scene import SceneObject
from htask.robot import grasp as grasping
from htask.robot import kinematics as kin
from htask.recipes.team import PickAndPlace
from htask.robot.limits_check import LimitMonitor
from htask.robot.online import plan_point_to_point
from htask.robot.oracle import Expectation
from htask.robot.trajectory import SampledTrajectory, time_parametrize

if TYPE_CHECKING:
    from htask.robot.ik import ArmIK
    from htask.robot.world import World

CLEARANCE_M = 0.05
"""Free-space segments keep the gripper (and the held object) this far above every object top."""
HOVER_M = 0.10
"""The descent starts at least this far above the grasp point."""
PREGRASP_ABOVE_TOP_M = 0.015
"""The Ruckig approach starts with the endpoint this far above the object's top (the finger blades reach
5 mm below the endpoint, so they are 1 cm clear of the top there)."""
GRASP_DEPTH_M = 0.03
"""Endpoint this far below the object's top (or half its height, if less)."""
FINGERTIP_BELOW_ENDPOINT_M = 0.005
"""The finger blades reach this far below the endpoint."""
TABLE_CLEARANCE_M = 0.003
"""A grasp never puts the fingertips lower than this above the table top, whatever perception says."""
DROP_CLEARANCE_M = 0.005
POUR_TILT_DEG = (30.0, 60.0, 85.0)
POUR_HOLD_STEPS = 60
SETTLE_STEPS = 60
GRASP_SETTLE_STEPS = 12
COLLISION_SAMPLES = 6
COLLISION_MARGIN_M = 0.005


class PlanningFailed(RobotError):
    """A free-space segment would hit the table or an object."""

    kind = UNREACHABLE


@dataclass(frozen=True)
class Sighting:
    """Where perception saw a tag: the tag (top-face centre) position in the world, and the yaw."""

    top: np.ndarray
    yaw: float


DESTINATION_LOOKS = 5
"""Head-camera frames averaged for the support an object is stacked on.  Its release point is planned from
the head alone (nothing corrects it later, as the hand camera corrects a grasp), and one frame's 4 mm noise
per axis left a lettuce 2.4 cm off its bread in a random scene (seed 7046): five frames halve it and more."""

Perceive = Callable[[int, str], Sighting]
"""(tag id, camera name "head" | "left_hand" | "right_hand") -> Sighting; raises ObjectNotFound."""


@dataclass
class ArmContext:
    """What one arm needs to plan and act: the world, its IK, the scene knowledge, perception."""

    world: "World"
    side: str
    ik: "ArmIK"
    knowledge: dict[str, SceneObject]
    perceive: Perceive
    monitor: LimitMonitor = field(default_factory=LimitMonitor)
    home: np.ndarray | None = None
    stacks: dict[str, str] = field(default_factory=dict)
    """support instance -> the instance this team put on it; a covered tag is found through what covers it."""

    def __post_init__(self) -> None:
        if self.home is None:
            self.home = np.asarray(kin.NAMED_POSES["untuck"][self.side], dtype=float)

    @property
    def table_top(self) -> float:
        return self.world.scene.table.top_height_m

    @property
    def clear_z(self) -> float:
        """Top of the tallest object standing on the table, plus the clearance."""
        tallest = max((o.height_m for o in self.knowledge.values()), default=0.0)
        return self.table_top + tallest + CLEARANCE_M


@dataclass
class Segment:
    """A timed joint trajectory, with what the arm is doing during it."""

    name: str
    traj: SampledTrajectory
    holding: bool = False


@dataclass
class ActionPlan:
    """Everything decided before moving: targets, joint trajectories, and the Ruckig approach goal."""

    action: PickAndPlace
    side: str
    obj: SceneObject
    sighting: Sighting
    grasp_point: np.ndarray
    yaw: float
    q_hover: np.ndarray
    q_grasp: np.ndarray
    approach_duration_s: float
    to_hover: Segment
    descend: Segment
    q_pregrasp: np.ndarray
    after_grasp: list[Segment]
    after_release: list[Segment]
    target_center: np.ndarray
    keep_still: tuple[str, ...]
    pour_segments: tuple[int, int] | None = None
    expect: Expectation | None = None
    """What the oracle checks afterwards (None: the object goes back where it was)."""
    q_pregrasp_height: float = 0.0
    """World z of the endpoint at the pre-grasp point."""
    pour_point: np.ndarray | None = None
    """Where the gripper tilts over the cup (pour only)."""
    home_xy: np.ndarray | None = None
    """The gripper's home position on the table plane (world x, y)."""

    @property
    def duration_s(self) -> float:
        steps = (self.to_hover.traj.duration_s + self.descend.traj.duration_s + self.approach_duration_s
                 + sum(s.traj.duration_s for s in self.after_grasp + self.after_release))
        extra = (GRASP_SETTLE_STEPS + grasping.CLOSE_STEPS + grasping.OPEN_STEPS + SETTLE_STEPS) / CONTROL_RATE_HZ
        if self.pour_segments is not None:
            extra += POUR_HOLD_STEPS / CONTROL_RATE_HZ
        return steps + extra


# --------------------------------------------------------------------------- geometry


def above_table(ctx: "ArmContext", point: np.ndarray) -> np.ndarray:
    """``point`` raised, if needed, so that the fingertips stay clear of the table top.

    Why: the grasp height comes from a tag sighting (head camera noise 4 mm
    per axis); for a flat object (bread is 2.5 cm) a low sighting would drive
    the fingertips into the table, where they cannot close.
    """
    floor = ctx.table_top + FINGERTIP_BELOW_ENDPOINT_M + TABLE_CLEARANCE_M
    if point[2] >= floor:
        return point
    raised = np.array(point, dtype=float)
    raised[2] = floor
    return raised


def grasp_depth(obj: SceneObject) -> float:
    return min(GRASP_DEPTH_M, obj.height_m / 2)


def grasp_yaws(obj: SceneObject, seen_yaw: float, home_yaw: float) -> list[float]:
    """Gripper yaws to try: across a box's narrow side; any for round objects (nearest the home yaw first)."""
    if obj.shape == "box" and abs(obj.size[0] - obj.size[1]) > 1e-6:
        across_x = obj.size[0] < obj.size[1]
        base = seen_yaw + (math.pi / 2 if across_x else 0.0)
        return [base]
    return [home_yaw + d for d in (0.0, math.pi / 4, -math.pi / 4, math.pi / 2)]


def gripper_yaw(rotation: np.ndarray) -> float:
    """Yaw of the gripper x axis projected on the table plane."""
    return math.atan2(rotation[1, 0], rotation[0, 0])


def tilt_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


# --------------------------------------------------------------------------- planning


class Planner:
    """Turns a PickAndPlace into an :class:`ActionPlan` for one arm (no physics steps)."""

    def __init__(self, ctx: ArmContext) -> None:
        self.ctx = ctx

    # IK helpers ------------------------------------------------------------
    def _ik(self, position: Sequence[float], yaw: float, seed: np.ndarray) -> np.ndarray:
        return self.ctx.ik.solve_top_down(position, yaw, seed=seed, allow_flip=False).q

    def _line(self, start: np.ndarray, end: np.ndarray, yaw: float, seed: np.ndarray, pieces: int,
              rotation: np.ndarray | None = None) -> list[np.ndarray]:
        """IK along the straight Cartesian line start -> end (seeded, so the joint path is continuous)."""
        qs = []
        q = seed
        for k in range(1, pieces + 1):
            p = start + (end - start) * k / pieces
            if rotation is None:
                q = self._ik(p, yaw, q)
            else:
                q = self.ctx.ik.solve(p, rotation, seed=q).q
            qs.append(q)
        return qs

    def _fk_endpoint(self, q: np.ndarray) -> np.ndarray:
        return self.ctx.world.base_to_world(kin.fk(self.ctx.side, q)[:3, 3])

    def _segment(self, name: str, waypoints: list[np.ndarray], holding: bool = False,
                 ignore: tuple[int, ...] = (), check: bool = True) -> Segment:
        traj = time_parametrize(np.array(waypoints))
        if check and not traj.empty:
            self._check_free(name, traj, ignore)
        return Segment(name, traj, holding)

    def _check_free(self, name: str, traj: SampledTrajectory, ignore: tuple[int, ...]) -> None:
        """No dip below the lower end, and no arm link near the table or an object at sampled configurations."""
        ends = [self._fk_endpoint(traj.q[0])[2], self._fk_endpoint(traj.q[-1])[2]]
        floor = min(ends) - 0.01
        for i in np.linspace(0, len(traj) - 1, 12).astype(int):
            if self._fk_endpoint(traj.q[i])[2] < floor:
                raise PlanningFailed(f"{self.ctx.side} arm: segment '{name}' dips below its ends")
        world = self.ctx.world
        for i in np.linspace(0, len(traj) - 1, COLLISION_SAMPLES).astype(int)[1:-1]:
            hits = [h for h in world.arm_collisions(self.ctx.side, COLLISION_MARGIN_M, traj.q[i], ignore)
                    if h.what in ("table", "object")]
            if hits:
                raise PlanningFailed(f"{self.ctx.side} arm: segment '{name}' would touch the {hits[0].what}")

    # the plan --------------------------------------------------------------
    def check_grasp(self, action: PickAndPlace) -> None:
        """Raise the typed error if this arm cannot see and reach ``action``'s object top-down (moves nothing).

        The first half of :meth:`plan` (sighting, reach, IK at hover, pre-grasp and
        grasp), without the destination, which may still change before the action runs.
        """
        ctx = self.ctx
        obj = ctx.knowledge.get(action.obj)
        if obj is None:
            raise ObjectNotFound(f"the scene does not describe '{action.obj}' (no tag known)")
        seen = ctx.perceive(obj.tag, "head")
        grasp_point = above_table(ctx, seen.top - np.array([0.0, 0.0, grasp_depth(obj)]))
        hover = grasp_point.copy()
        hover[2] = max(grasp_point[2] + HOVER_M, ctx.clear_z)
        for point in (grasp_point, hover):
            if not ctx.ik.reachable(point):
                raise Unreachable(f"{ctx.side} arm cannot reach {action.obj} at {np.round(point, 3).tolist()}")
        home = ctx.home
        for yaw in grasp_yaws(obj, seen.yaw, gripper_yaw(kin.fk(ctx.side, home)[:3, :3])):
            try:
                q_hover = self._ik(hover, yaw, home)
                self._ik(grasp_point, yaw, q_hover)
                return
            except IKFailed:
                continue
        raise Unreachable(f"{ctx.side} arm: {action.obj} at {np.round(grasp_point, 3).tolist()} is outside its "
                          f"top-down workspace (no IK at the grasp or above it at any grasp yaw)")

    def plan(self, action: PickAndPlace) -> ActionPlan:
        ctx = self.ctx
        obj = ctx.knowledge.get(action.obj)
        if obj is None:
            raise ObjectNotFound(f"the scene does not describe '{action.obj}' (no tag known)")
        seen = ctx.perceive(obj.tag, "head")
        depth = grasp_depth(obj)
        grasp_point = above_table(ctx, seen.top - np.array([0.0, 0.0, depth]))
        hover = grasp_point.copy()
        hover[2] = max(grasp_point[2] + HOVER_M, ctx.clear_z)
        home = ctx.home
        home_rot = kin.fk(ctx.side, home)[:3, :3]
        # Reachability first (cheap, and the typed error the tree needs).
        for point in (grasp_point, hover):
            if not ctx.ik.reachable(point):
                raise Unreachable(f"{ctx.side} arm cannot reach {action.obj} at {np.round(point, 3).tolist()}")
        last: RobotError | None = None
        posed = False  # some yaw has a top-down pose above the object (else it is outside the workspace)
        for yaw in grasp_yaws(obj, seen.yaw, gripper_yaw(home_rot)):
            try:
                q_hover = self._ik(hover, yaw, home)
                posed = True
                pregrasp = grasp_point.copy()
                pregrasp[2] = min(hover[2], seen.top[2] + PREGRASP_ABOVE_TOP_M)
                q_descend = self._line(hover, pregrasp, yaw, q_hover, 2)
                q_grasp = self._line(pregrasp, grasp_point, yaw, q_descend[-1], 1)[-1]
                return self._plan_rest(action, obj, seen, grasp_point, hover, yaw, q_hover, q_descend, q_grasp)
            except (IKFailed, PlanningFailed) as exc:
                last = exc
        assert last is not None
        if not posed:
            raise Unreachable(f"{ctx.side} arm: {action.obj} at {np.round(grasp_point, 3).tolist()} is outside its "
                              f"top-down workspace (no IK above it at any grasp yaw)")
        raise last

    def _destination(self, action: PickAndPlace, obj: SceneObject) -> tuple[np.ndarray, float, str | None]:
        """(x, y of the target, z of the support surface, the supporting instance or None)."""
        ctx = self.ctx
        places = ctx.world.scene.places
        if action.destination in places:
            x, y = places[action.destination]
            return np.array([x, y]), ctx.table_top, None
        if action.destination not in ctx.knowledge:
            raise ObjectNotFound(f"destination '{action.destination}' is neither a place nor a known object")
        # "On Bread1" means on top of whatever this team already stacked on Bread1 (its tag is covered).
        name = action.destination
        while name in ctx.stacks and ctx.stacks[name] != action.obj:
            name = ctx.stacks[name]
        tag = ctx.knowledge[name].tag
        top = np.mean([ctx.perceive(tag, "head").top for _ in range(DESTINATION_LOOKS)], axis=0)
        return top[:2].copy(), float(top[2]), name

    def _plan_rest(self, action: PickAndPlace, obj: SceneObject, seen: Sighting, grasp_point: np.ndarray,
                   hover: np.ndarray, yaw: float, q_hover: np.ndarray, q_descend: list[np.ndarray],
                   q_grasp: np.ndarray) -> ActionPlan:
        ctx = self.ctx
        depth = grasp_depth(obj)
        below = obj.height_m - depth  # held object's length under the endpoint
        carry_z = max(ctx.clear_z + below, hover[2])
        to_hover = self._segment("to hover", [ctx.home, q_hover])
        descend = Segment("descend", time_parametrize(np.array([q_hover] + q_descend)))
        q_pregrasp = q_descend[-1]
        approach = plan_point_to_point(q_pregrasp, q_grasp)
        lift_point = np.array([grasp_point[0], grasp_point[1], carry_z])
        q_lift = self._line(grasp_point, lift_point, yaw, q_grasp, 3)
        segments: list[Segment] = [Segment("lift", time_parametrize(np.array([q_grasp] + q_lift)), True)]
        origin_center = np.array([seen.top[0], seen.top[1], seen.top[2] - obj.height_m / 2])
        pour: tuple[int, int] | None = None
        if action.variant == "pour":
            cup = ctx.knowledge.get(action.destination)
            if cup is None:
                raise ObjectNotFound(f"pour target '{action.destination}' is not a known object")
            cup_seen = ctx.perceive(cup.tag, "head")
            pour_z = max(carry_z, cup_seen.top[2] + below + CLEARANCE_M)
            above_cup = np.array([cup_seen.top[0], cup_seen.top[1], pour_z])
            q_above_cup = self._carry(segments, lift_point, above_cup, yaw, q_lift[-1], "carry to cup")
            tilt_path = self._tilt(above_cup, yaw, q_above_cup)
            pour = (len(segments), len(segments) + 1)
            segments.append(Segment("tilt", time_parametrize(np.array([q_above_cup] + tilt_path)), True))
            segments.append(Segment("untilt", time_parametrize(np.array(tilt_path[::-1] + [q_above_cup])), True))
            target_xy, support_z = origin_center[:2], seen.top[2] - obj.height_m
            start_carry, q_start = above_cup, q_above_cup
            expect = Expectation(obj)
        else:
            target_xy, support_z, support = self._destination(action, obj)
            start_carry, q_start = lift_point, q_lift[-1]
            if support is None:
                place = ctx.world.scene.places[action.destination]
                expect = Expectation(obj, place_xy=(float(place[0]), float(place[1])))
            else:
                expect = Expectation(obj, support=ctx.knowledge[support])
        target_center = np.array([target_xy[0], target_xy[1], support_z + obj.height_m / 2])
        release_point = np.array([target_xy[0], target_xy[1], support_z + obj.height_m - depth + DROP_CLEARANCE_M])
        above_dest = np.array([target_xy[0], target_xy[1], max(carry_z, release_point[2] + HOVER_M)])
        if not ctx.ik.reachable(release_point):
            raise Unreachable(f"{ctx.side} arm cannot reach the destination {np.round(release_point, 3).tolist()}")
        q_above_dest = self._carry(segments, start_carry, above_dest, yaw, q_start, "carry")
        q_release = self._line(above_dest, release_point, yaw, q_above_dest, 3)
        segments.append(Segment("lower", time_parametrize(np.array([q_above_dest] + q_release)), True))
        q_up = self._line(release_point, above_dest, yaw, q_release[-1], 2)
        after_release = [Segment("retreat", time_parametrize(np.array([q_release[-1]] + q_up)))]
        after_release.append(self._segment("home", [q_up[-1], ctx.home]))
        others = tuple(n for n in ctx.knowledge if n != action.obj)
        return ActionPlan(action, ctx.side, obj, seen, grasp_point, yaw, q_hover, q_grasp, approach.duration_s,
                          to_hover, descend, q_pregrasp, segments, after_release, target_center, others, pour,
                          expect, pour_point=above_cup if action.variant == "pour" else None,
                          home_xy=self._fk_endpoint(ctx.home)[:2],
                          q_pregrasp_height=float(self._fk_endpoint(q_pregrasp)[2]))

    def _carry(self, segments: list[Segment], start: np.ndarray, end: np.ndarray, yaw: float,
               q_start: np.ndarray, name: str) -> np.ndarray:
        """A level Cartesian carry from start to end; more waypoints for longer moves."""
        pieces = max(1, int(np.linalg.norm(end - start) / 0.12))
        qs = self._line(start, end, yaw, q_start, pieces)
        segments.append(self._segment(name, [q_start] + qs, holding=True, check=False))
        self._check_dip(name, segments[-1].traj)
        return qs[-1]

    def _check_dip(self, name: str, traj: SampledTrajectory) -> None:
        if traj.empty:
            return
        floor = min(self._fk_endpoint(traj.q[0])[2], self._fk_endpoint(traj.q[-1])[2]) - 0.01
        for i in np.linspace(0, len(traj) - 1, 12).astype(int):
            if self._fk_endpoint(traj.q[i])[2] < floor:
                raise PlanningFailed(f"{self.ctx.side} arm: segment '{name}' dips below its ends")

    def _tilt(self, point: np.ndarray, yaw: float, q_start: np.ndarray) -> list[np.ndarray]:
        """Joint waypoints tilting the gripper about a horizontal axis through the endpoint."""
        from htask.robot.ik import top_down_rotation

        base = top_down_rotation(yaw)
        last: RobotError | None = None
        axes = (np.array([1.0, 0.0, 0.0]), np.array([-1.0, 0.0, 0.0]),
                np.array([0.0, 1.0, 0.0]), np.array([0.0, -1.0, 0.0]))
        # First every axis with IK seeded only by the previous tilt step (a continuous tilt, and a
        # failing axis costs one descent instead of fifteen restarts: about 0.8 s per pour otherwise),
        # then, only if no axis tilts continuously, the full restarting solver.
        for attempts in (1, None):
            for axis in axes:
                try:
                    qs, q = [], q_start
                    for deg in POUR_TILT_DEG:
                        q = self.ctx.ik.solve(point, tilt_rotation(axis, math.radians(deg)) @ base, seed=q,
                                              max_attempts=attempts).q
                        qs.append(q)
                    return qs
                except IKFailed as exc:
                    last = exc
        assert last is not None
        raise last
