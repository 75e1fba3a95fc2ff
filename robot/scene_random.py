"""Randomized *reachable* scenes from a seed: the same objects as a template, at new places.

Why: the paper's three table setups test only three layouts; ``--seed N``
gives any number of reproducible ones.  The objects keep their instance name,
category, tag, shape, size, mass and colour (so recipes and scorers still
apply); only positions and yaws change.

"Reachable" is checked, not hoped for.  Every object is

1. **inside an arm's workspace**: drawn in the zone top-down picking covers
   (fact sheet section 8: x 0.45-0.75 m, |y| <= 0.45 m), and then the arm on
   its side of the table must solve top-down IK at its grasp point and at the
   hover point above it, at the yaw the grasp needs (across a box's narrow
   side), within the joint limits;
2. **apart from its neighbours** by :data:`OBJECT_GAP_M` between bounding
   circles, more than the open gripper needs
   (:data:`htask.recipes.scene.MIN_OBJECT_GAP_M`, which the scene checker
   enforces on scene files), and clear of the scene's named places so a placed
   object never lands on a bystander;
3. **visible to the head camera from the home pose**: a world is built for the
   layout and any object whose tag the head camera does not see (the resting
   arms hide a strip near x 0.74, |y| 0.20-0.26) is drawn again.

Sampling is rejection sampling with a bounded number of draws; a layout that
cannot be packed raises ``InvalidInput`` instead of looping.

API: ``random_scene(seed, template=None)`` -> ``htask.recipes.scene.Scene``
(template defaults to the built-in ``table-1``).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from htask.core.errors import InvalidInput, RobotError
from htask.recipes.scene import Scene, SceneObject, bounding_radius, resolve_scene

X_RANGE = (0.45, 0.75)
Y_MAX = 0.45
OBJECT_GAP_M = 0.04      # free space between two objects' bounding circles (room for the fingers)
PLACE_CLEARANCE_M = 0.10  # free radius around each named place
TABLE_EDGE_MARGIN_M = 0.02
MAX_DRAWS_PER_OBJECT = 500
MAX_VISIBILITY_ROUNDS = 20


def footprint_radius(obj: SceneObject) -> float:
    """Radius of a circle around the object's footprint at any yaw."""
    return bounding_radius(obj)


class _Reach:
    """Top-down IK at an object's grasp and hover points, per arm (cached solvers)."""

    def __init__(self, table_top: float) -> None:
        from htask.robot.ik import ArmIK
        from htask.robot.kinematics import BASE_HEIGHT_M

        base = (0.0, 0.0, BASE_HEIGHT_M)
        self.iks = {side: ArmIK(side, base) for side in ("left", "right")}
        self.table_top = table_top

    def ok(self, obj: SceneObject, x: float, y: float, yaw_deg: float) -> bool:
        from htask.robot import kinematics as kin
        from htask.robot.planning import CLEARANCE_M, HOVER_M, grasp_depth, grasp_yaws, gripper_yaw

        top = self.table_top + obj.height_m
        grasp = np.array([x, y, top - grasp_depth(obj)])
        hover = grasp + np.array([0.0, 0.0, HOVER_M + CLEARANCE_M])
        sides = ["left", "right"] if y >= 0 else ["right", "left"]
        for side in sides:
            ik = self.iks[side]
            home = np.asarray(kin.NAMED_POSES["untuck"][side], dtype=float)
            home_yaw = gripper_yaw(kin.fk(side, home)[:3, :3])
            for yaw in grasp_yaws(obj, math.radians(yaw_deg), home_yaw):
                try:
                    q = ik.solve_top_down(hover, yaw, seed=home, allow_flip=False).q
                    ik.solve_top_down(grasp, yaw, seed=q, allow_flip=False)
                    return True
                except RobotError:
                    continue
        return False


def _draw(rng: np.random.Generator, obj: SceneObject, base: Scene, placed: dict[str, tuple[float, float, float]],
          reach: _Reach | None, yaw_range_deg: float) -> tuple[float, float, float]:
    table = base.table
    radius = footprint_radius(obj)
    x_lo = max(X_RANGE[0], table.center[0] - table.size[0] / 2 + radius + TABLE_EDGE_MARGIN_M)
    x_hi = min(X_RANGE[1], table.center[0] + table.size[0] / 2 - radius - TABLE_EDGE_MARGIN_M)
    y_hi = min(Y_MAX, table.center[1] + table.size[1] / 2 - radius - TABLE_EDGE_MARGIN_M)
    y_lo = max(-Y_MAX, table.center[1] - table.size[1] / 2 + radius + TABLE_EDGE_MARGIN_M)
    others = [v for k, v in placed.items() if k != obj.instance]
    for _ in range(MAX_DRAWS_PER_OBJECT):
        x, y = float(rng.uniform(x_lo, x_hi)), float(rng.uniform(y_lo, y_hi))
        yaw = float(rng.uniform(-yaw_range_deg, yaw_range_deg)) if obj.shape == "box" else 0.0
        if any(math.hypot(x - px, y - py) < radius + pr + OBJECT_GAP_M for px, py, pr in others):
            continue
        if any(math.hypot(x - px, y - py) < radius + PLACE_CLEARANCE_M for px, py in base.places.values()):
            continue
        if reach is not None and not reach.ok(obj, x, y, yaw):
            continue
        return round(x, 4), round(y, 4), round(yaw, 2)
    raise InvalidInput(f"random scene: no free reachable spot for '{obj.instance}' after "
                       f"{MAX_DRAWS_PER_OBJECT} draws (too many or too large objects)")


def _unseen(scene: Scene) -> list[str]:
    """Instances whose tag the head camera does not see from the home pose (a world built for the check)."""
    from htask.robot.perception import Perception
    from htask.robot.world import World

    with World(scene) as world:
        seen = Perception(world, seed=0).detect(["head"])
    return [o.instance for o in scene.objects if o.tag not in seen]


def random_scene(seed: int, template: Scene | None = None, *, yaw_range_deg: float = 30.0,
                 check_reach: bool = True) -> Scene:
    """A reproducible random reachable layout of ``template``'s objects (same seed, same scene).

    ``check_reach=False`` skips the IK and camera checks (only the geometric
    zone and gaps), for tests of the generator itself.
    """
    base = template if template is not None else resolve_scene(None)
    rng = np.random.default_rng(seed)
    reach = _Reach(base.table.top_height_m) if check_reach else None
    placed: dict[str, tuple[float, float, float]] = {}
    poses: dict[str, tuple[float, float, float]] = {}
    for obj in base.objects:
        try:
            x, y, yaw = _draw(rng, obj, base, placed, reach, yaw_range_deg)
        except InvalidInput:
            raise InvalidInput(f"random scene {seed}: no free reachable spot for '{obj.instance}' after "
                               f"{MAX_DRAWS_PER_OBJECT} draws (too many or too large objects)") from None
        placed[obj.instance] = (x, y, footprint_radius(obj))
        poses[obj.instance] = (x, y, yaw)

    def build() -> Scene:
        objects = tuple(replace(o, position=poses[o.instance][:2], yaw_deg=poses[o.instance][2]) for o in base.objects)
        return Scene(f"random-{seed}", f"{base.name} objects at random places (seed {seed})", base.table,
                     dict(base.places), objects, source=f"<random seed {seed} from {base.name}>")

    scene = build()
    if not check_reach:
        return scene
    by_name = {o.instance: o for o in base.objects}
    for _ in range(MAX_VISIBILITY_ROUNDS):
        hidden = _unseen(scene)
        if not hidden:
            return scene
        for name in hidden:
            x, y, yaw = _draw(rng, by_name[name], base, placed, reach, yaw_range_deg)
            placed[name] = (x, y, footprint_radius(by_name[name]))
            poses[name] = (x, y, yaw)
        scene = build()
    raise InvalidInput(f"random scene {seed}: some objects stay out of the head camera's view")
