"""Randomized scenes from a seed: the same objects as a template, at new places.

Why: the paper's three table setups test only three layouts; ``--seed N``
gives any number of reproducible ones.  The objects keep their instance name,
category, tag, shape, size, mass and colour (so recipes and scorers still
apply); only positions and yaws change.  Positions are drawn inside the zone
both-arm top-down picking covers (fact sheet section 8: x 0.45-0.75 m,
|y| <= 0.45 m, one arm or the other reaching every point), on the table, apart
from each other and clear of the scene's named places so a placed object never
lands on a bystander.  Sampling is rejection sampling with a bounded number of
draws; a layout that cannot be packed raises ``InvalidInput`` instead of
looping.

API: ``random_scene(seed, template=None)`` -> ``htask.recipes.scene.Scene``
(template defaults to the built-in ``table-1``).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from htask.core.errors import InvalidInput
from htask.recipes.scene import Scene, SceneObject, resolve_scene

X_RANGE = (0.45, 0.75)
Y_MAX = 0.45
OBJECT_GAP_M = 0.04      # free space between two objects' footprints (room for the fingers)
PLACE_CLEARANCE_M = 0.10  # free radius around each named place
TABLE_EDGE_MARGIN_M = 0.02
MAX_DRAWS_PER_OBJECT = 500


def footprint_radius(obj: SceneObject) -> float:
    """Radius of a circle around the object's footprint at any yaw."""
    if obj.shape == "box":
        return math.hypot(obj.size[0], obj.size[1]) / 2
    return obj.size[0]


def random_scene(seed: int, template: Scene | None = None, *, yaw_range_deg: float = 30.0) -> Scene:
    """A reproducible random layout of ``template``'s objects (same seed, same scene)."""
    base = template if template is not None else resolve_scene(None)
    rng = np.random.default_rng(seed)
    table = base.table
    placed: list[tuple[float, float, float]] = []  # x, y, radius
    objects = []
    for obj in base.objects:
        radius = footprint_radius(obj)
        x_lo = max(X_RANGE[0], table.center[0] - table.size[0] / 2 + radius + TABLE_EDGE_MARGIN_M)
        x_hi = min(X_RANGE[1], table.center[0] + table.size[0] / 2 - radius - TABLE_EDGE_MARGIN_M)
        y_hi = min(Y_MAX, table.center[1] + table.size[1] / 2 - radius - TABLE_EDGE_MARGIN_M)
        y_lo = max(-Y_MAX, table.center[1] - table.size[1] / 2 + radius + TABLE_EDGE_MARGIN_M)
        for _ in range(MAX_DRAWS_PER_OBJECT):
            x, y = float(rng.uniform(x_lo, x_hi)), float(rng.uniform(y_lo, y_hi))
            if any(math.hypot(x - px, y - py) < radius + pr + OBJECT_GAP_M for px, py, pr in placed):
                continue
            if any(math.hypot(x - px, y - py) < radius + PLACE_CLEARANCE_M for px, py in base.places.values()):
                continue
            break
        else:
            raise InvalidInput(f"random scene {seed}: no free spot for '{obj.instance}' after "
                               f"{MAX_DRAWS_PER_OBJECT} draws (too many or too large objects)")
        placed.append((x, y, radius))
        yaw = float(rng.uniform(-yaw_range_deg, yaw_range_deg)) if obj.shape == "box" else 0.0
        objects.append(replace(obj, position=(round(x, 4), round(y, 4)), yaw_deg=round(yaw, 2)))
    return Scene(f"random-{seed}", f"{base.name} objects at random places (seed {seed})", table,
                 dict(base.places), tuple(objects), source=f"<random seed {seed} from {base.name}>")
