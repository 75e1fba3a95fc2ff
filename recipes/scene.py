"""Scene files: the objects on the table, their tags, poses, shapes and masses.

A scene is what the world builder spawns and what the scorer reads item
categories from.  Like recipes, a scene file is validated completely before it
is used; every problem is one ``path:line:col: error: message`` line.

Frame: Baxter's base frame projected onto the floor (x forward, y left), in
metres (the robot's own geometry, such as its base height, lives in
``htask.robot``).  Objects stand on the table top, so a pose gives x, y and a yaw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from htask.core.errors import InvalidInput
from htask.core.sourcefile import Diagnostic, SourceDocument, SourceError, did_you_mean, read_yaml

SCENE_FORMAT = 1

SHAPES = {"box": 3, "cylinder": 2, "sphere": 1}
"""Shape name -> number of size values: box (x, y, z), cylinder (radius, height), sphere (radius)."""

COLOURS: dict[str, tuple[float, float, float, float]] = {
    "white": (0.95, 0.95, 0.95, 1.0),
    "red": (0.80, 0.15, 0.15, 1.0),
    "green": (0.20, 0.70, 0.25, 1.0),
    "blue": (0.20, 0.35, 0.85, 1.0),
    "yellow": (0.95, 0.85, 0.25, 1.0),
    "brown": (0.55, 0.30, 0.15, 1.0),
    "wheat": (0.90, 0.78, 0.55, 1.0),
    "grey": (0.55, 0.55, 0.58, 1.0),
    "black": (0.10, 0.10, 0.10, 1.0),
    "orange": (0.95, 0.55, 0.15, 1.0),
}

TOP_KEYS = {"htask_scene", "name", "description", "table", "places", "objects"}
TABLE_KEYS = {"top_height_m", "center", "size"}
OBJECT_KEYS = {"instance", "category", "tag", "pose", "shape", "size", "mass_kg", "colour"}
POSE_KEYS = {"position", "yaw_deg"}


@dataclass(frozen=True)
class Table:
    top_height_m: float
    center: tuple[float, float]
    size: tuple[float, float]

    def contains(self, x: float, y: float) -> bool:
        return abs(x - self.center[0]) <= self.size[0] / 2 and abs(y - self.center[1]) <= self.size[1] / 2


@dataclass(frozen=True)
class SceneObject:
    instance: str
    category: str
    tag: int
    position: tuple[float, float]
    yaw_deg: float
    shape: str
    size: tuple[float, ...]
    mass_kg: float
    colour: tuple[float, float, float, float]

    def footprint(self) -> list[tuple[float, float]]:
        """Convex outline on the table top (x, y), for overlap checks; circles as 16-gons."""
        x0, y0 = self.position
        if self.shape == "box":
            hx, hy = self.size[0] / 2, self.size[1] / 2
            corners = [(hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy)]
        else:
            r = self.size[0]
            corners = [(r * math.cos(k * math.pi / 8), r * math.sin(k * math.pi / 8)) for k in range(16)]
        c, s = math.cos(math.radians(self.yaw_deg)), math.sin(math.radians(self.yaw_deg))
        return [(x0 + c * dx - s * dy, y0 + s * dx + c * dy) for dx, dy in corners]

    @property
    def height_m(self) -> float:
        """Height of the object standing upright."""
        if self.shape == "box":
            return self.size[2]
        if self.shape == "cylinder":
            return self.size[1]
        return 2 * self.size[0]


@dataclass(frozen=True)
class Scene:
    name: str
    description: str
    table: Table
    places: dict[str, tuple[float, float]]
    objects: tuple[SceneObject, ...]
    source: str = "<memory>"

    @property
    def categories(self) -> list[str]:
        """Distinct item categories, sorted (the columns of the score table)."""
        return sorted({o.category for o in self.objects})

    def instances_of(self, category: str) -> list[SceneObject]:
        return [o for o in self.objects if o.category == category]


def footprints_overlap(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> bool:
    """Separating-axis test for two convex polygons."""
    for polygon in (a, b):
        for i, (x1, y1) in enumerate(polygon):
            x2, y2 = polygon[(i + 1) % len(polygon)]
            nx, ny = y1 - y2, x2 - x1
            pa = [nx * x + ny * y for x, y in a]
            pb = [nx * x + ny * y for x, y in b]
            if max(pa) <= min(pb) or max(pb) <= min(pa):
                return False
    return True


MIN_OBJECT_GAP_M = 0.016
"""The scene format's promise: objects stand at least this far apart, so that an open gripper fits
between neighbours.  A robot that implements the team protocol must need no more room than this
(``htask.robot.kinematics.GRIPPER_CLEARANCE_M`` for Baxter; tests/test_layers.py checks it)."""


def _segment_point_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0.0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length2))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def footprint_gap(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> float:
    """Distance between two convex outlines on the table (0 when they overlap)."""
    if footprints_overlap(a, b):
        return 0.0
    best = math.inf
    for poly, other in ((a, b), (b, a)):
        for i, (x1, y1) in enumerate(other):
            x2, y2 = other[(i + 1) % len(other)]
            for px, py in poly:
                best = min(best, _segment_point_distance(px, py, x1, y1, x2, y2))
    return best


def bounding_radius(obj: "SceneObject") -> float:
    """Radius of a circle around the object's footprint at any yaw."""
    if obj.shape == "box":
        return math.hypot(obj.size[0], obj.size[1]) / 2
    return obj.size[0]


def near_pairs(objects: "list[SceneObject]", reach: float) -> list[tuple[int, int]]:
    """Index pairs (i < j) whose bounding circles come within ``reach``, sorted by (j, i).

    Near-linear: every object goes into the cells of a uniform grid that its
    bounding square (grown by ``reach``) covers, and only objects sharing a
    cell are compared.  The cell is twice the median bounding radius plus
    ``reach``, so a typical object covers one to four cells whatever the
    scene's size (10,000 objects in well under a second; ``python -m
    bench.scene_check``).  The old all-pairs loop was quadratic.

    An object far larger than the median would cover a huge number of cells
    (a radius of 1e300 m once exhausted the memory of a fuzz run), so an
    object spanning more than ``WIDE_CELLS`` cells a side stays out of the
    grid and is compared with every object directly: the cost is bounded by
    the number of objects times the number of such giants.
    """
    if len(objects) < 2:
        return []
    radii = [bounding_radius(o) for o in objects]
    cell = 2.0 * sorted(radii)[len(radii) // 2] + reach
    grid: dict[tuple[int, int], list[int]] = {}
    wide: list[int] = []
    for index, (obj, r) in enumerate(zip(objects, radii)):
        x, y = obj.position
        grow = r + reach / 2
        span = 2.0 * grow / cell
        if not math.isfinite(span) or span > WIDE_CELLS:
            wide.append(index)
            continue
        for cx in range(math.floor((x - grow) / cell), math.floor((x + grow) / cell) + 1):
            for cy in range(math.floor((y - grow) / cell), math.floor((y + grow) / cell) + 1):
                grid.setdefault((cx, cy), []).append(index)

    def near(i: int, j: int) -> bool:
        return math.dist(objects[i].position, objects[j].position) <= radii[i] + radii[j] + reach

    pairs: set[tuple[int, int]] = set()
    for members in grid.values():
        for k, i in enumerate(members):
            for j in members[k + 1:]:
                if near(i, j):
                    pairs.add((i, j) if i < j else (j, i))
    for i in wide:
        for j in range(len(objects)):
            if j != i and near(i, j):
                pairs.add((i, j) if i < j else (j, i))
    return sorted(pairs, key=lambda p: (p[1], p[0]))


WIDE_CELLS = 64
"""Cells a side beyond which :func:`near_pairs` compares an object with all others instead of gridding it."""


def fits_on(obj: "SceneObject", table: Table) -> bool:
    """Whether the object's outline, at its yaw, is no wider than the table along either axis.

    An object may overhang an edge (only its centre must be on the table), but
    one wider than the table cannot stand on it at all; such sizes are typos
    (a radius in millimetres) or fuzz, and would reach the simulator unchecked.
    """
    outline = obj.footprint()
    xs, ys = [x for x, _ in outline], [y for _, y in outline]
    width, depth = max(xs) - min(xs), max(ys) - min(ys)
    return math.isfinite(width) and math.isfinite(depth) and width <= table.size[0] and depth <= table.size[1]


def builtin_scene_path(name: str) -> Path:
    """Path of a scene shipped with htask, e.g. ``table-1``."""
    return Path(str(resources.files("htask.recipes").joinpath("scenes", f"{name}.yaml")))


def builtin_scene_names() -> list[str]:
    folder = resources.files("htask.recipes").joinpath("scenes")
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


DEFAULT_SCENE = "table-1"


class _SceneChecker:
    def __init__(self, doc: SourceDocument) -> None:
        self.doc = doc
        self.problems: list[Diagnostic] = []

    def err(self, pointer: tuple, message: str, *, key: bool = False) -> None:
        self.problems.append(self.doc.error(pointer, message, key=key))

    def keys(self, value: dict, allowed: set[str], pointer: tuple, required: set[str]) -> None:
        for k in value:
            if k not in allowed:
                self.err(pointer + (k,), f"unknown key '{k}'{did_you_mean(k, allowed)}", key=True)
        for k in sorted(required - set(value)):
            self.err(pointer, f"missing key '{k}'")

    def number(self, value: Any, pointer: tuple, *, positive: bool = False) -> float | None:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.err(pointer, f"expected a number, got {type(value).__name__} {value!r}")
            return None
        if positive and value <= 0:
            self.err(pointer, f"must be positive, got {value}")
            return None
        return float(value)

    def vector(self, value: Any, length: int, pointer: tuple, *, positive: bool = False) -> tuple[float, ...] | None:
        if not isinstance(value, list) or len(value) != length:
            self.err(pointer, f"expected a list of {length} numbers")
            return None
        numbers = [self.number(v, pointer + (i,), positive=positive) for i, v in enumerate(value)]
        return None if any(n is None for n in numbers) else tuple(n for n in numbers if n is not None)

    def string(self, value: Any, pointer: tuple) -> str | None:
        if not isinstance(value, str) or not value.strip():
            self.err(pointer, f"expected a non-empty string, got {value!r}")
            return None
        return value

    def check(self) -> Scene | None:
        data = self.doc.data
        if not isinstance(data, dict):
            self.err((), "a scene file must be a mapping with 'htask_scene', 'table' and 'objects'")
            return None
        self.keys(data, TOP_KEYS, (), {"htask_scene", "name", "table", "objects"})
        if "htask_scene" in data and data["htask_scene"] != SCENE_FORMAT:
            self.err(("htask_scene",), f"unsupported scene format {data['htask_scene']!r}; this htask reads {SCENE_FORMAT}")
        name = self.string(data.get("name", "?"), ("name",)) if "name" in data else None
        table = self.table(data.get("table"))
        places: dict[str, tuple[float, float]] = {}
        raw_places = data.get("places", {})
        if not isinstance(raw_places, dict):
            self.err(("places",), "expected a mapping of place name to [x, y]")
        else:
            for place, xy in raw_places.items():
                vec = self.vector(xy, 2, ("places", place))
                if vec is not None:
                    places[str(place)] = (vec[0], vec[1])
                    if table and not table.contains(*vec):
                        self.err(("places", place), f"place '{place}' is not on the table")
        objects = self.objects(data.get("objects"), table, places)
        if self.problems or name is None or table is None or objects is None:
            return None
        return Scene(name, str(data.get("description", "")), table, places, tuple(objects), self.doc.path)

    def table(self, value: Any) -> Table | None:
        if not isinstance(value, dict):
            if value is not None:
                self.err(("table",), "expected a mapping with top_height_m, center and size")
            return None
        self.keys(value, TABLE_KEYS, ("table",), TABLE_KEYS)
        height = self.number(value.get("top_height_m", 0.0), ("table", "top_height_m"), positive=True)
        center = self.vector(value.get("center"), 2, ("table", "center")) if "center" in value else None
        size = self.vector(value.get("size"), 2, ("table", "size"), positive=True) if "size" in value else None
        if height is None or center is None or size is None:
            return None
        return Table(height, (center[0], center[1]), (size[0], size[1]))

    def objects(self, value: Any, table: Table | None, places: dict) -> list[SceneObject] | None:
        if not isinstance(value, list) or not value:
            if value is not None:
                self.err(("objects",), "expected a non-empty list of objects")
            return None
        result: list[SceneObject] = []
        indices: list[int] = []
        seen_names: dict[str, int] = {}
        seen_tags: dict[int, int] = {}
        for index, raw in enumerate(value):
            ptr = ("objects", index)
            if not isinstance(raw, dict):
                self.err(ptr, "each object must be a mapping")
                continue
            self.keys(raw, OBJECT_KEYS, ptr, OBJECT_KEYS - {"colour"})
            instance = self.string(raw.get("instance"), ptr + ("instance",)) if "instance" in raw else None
            category = self.string(raw.get("category"), ptr + ("category",)) if "category" in raw else None
            if instance is not None:
                if instance in seen_names:
                    self.err(ptr + ("instance",), f"duplicate instance '{instance}' (also object {seen_names[instance] + 1})")
                elif instance in places:
                    self.err(ptr + ("instance",), f"instance '{instance}' has the same name as a place")
                seen_names.setdefault(instance, index)
            tag = raw.get("tag")
            if "tag" in raw:
                if isinstance(tag, bool) or not isinstance(tag, int) or tag < 0:
                    self.err(ptr + ("tag",), f"tag must be a non-negative integer, got {tag!r}")
                    tag = None
                elif tag in seen_tags:
                    self.err(ptr + ("tag",), f"duplicate tag {tag} (also object {seen_tags[tag] + 1})")
                else:
                    seen_tags[tag] = index
            pose = raw.get("pose")
            position, yaw = None, 0.0
            if isinstance(pose, dict):
                self.keys(pose, POSE_KEYS, ptr + ("pose",), {"position"})
                position = self.vector(pose.get("position"), 2, ptr + ("pose", "position")) if "position" in pose else None
                yaw = self.number(pose.get("yaw_deg", 0.0), ptr + ("pose", "yaw_deg")) or 0.0
                if position is not None and table is not None and not table.contains(*position):
                    self.err(ptr + ("pose", "position"), f"object '{instance}' at {list(position)} is not on the table")
            elif "pose" in raw:
                self.err(ptr + ("pose",), "expected {position: [x, y], yaw_deg: angle}")
            shape = raw.get("shape")
            size = None
            if "shape" in raw:
                if not isinstance(shape, str) or shape not in SHAPES:
                    self.err(ptr + ("shape",), f"unknown shape {shape!r}{did_you_mean(str(shape), SHAPES)}")
                    shape = None
                elif "size" in raw:
                    size = self.vector(raw.get("size"), SHAPES[shape], ptr + ("size",), positive=True)
            mass = self.number(raw.get("mass_kg"), ptr + ("mass_kg",), positive=True) if "mass_kg" in raw else None
            colour_name = raw.get("colour", "grey")
            if not isinstance(colour_name, str) or colour_name not in COLOURS:
                self.err(ptr + ("colour",), f"unknown colour {colour_name!r}{did_you_mean(str(colour_name), COLOURS)}")
                colour_name = "grey"
            if None in (instance, category, tag, position, shape, size, mass):
                continue
            placed = SceneObject(instance, category, int(tag), (position[0], position[1]), float(yaw),
                                 shape, tuple(size), float(mass), COLOURS[colour_name])
            if table is not None and not fits_on(placed, table):
                self.err(ptr + ("size",), f"object '{instance}' is larger than the table "
                                          f"({table.size[0]:g} m x {table.size[1]:g} m) at its yaw")
                continue
            result.append(placed)
            indices.append(index)
        self.neighbours(result, indices)
        return result

    def neighbours(self, objects: list[SceneObject], indices: list[int]) -> None:
        """Overlapping objects, and objects closer than the open gripper needs, at the second one's position."""
        outlines: dict[int, list[tuple[float, float]]] = {}

        def outline(i: int) -> list[tuple[float, float]]:
            if i not in outlines:
                outlines[i] = objects[i].footprint()
            return outlines[i]

        for i, j in near_pairs(objects, MIN_OBJECT_GAP_M):
            gap = footprint_gap(outline(j), outline(i))
            ptr = ("objects", indices[j], "pose", "position")
            if gap == 0.0:
                self.err(ptr, f"object '{objects[j].instance}' overlaps '{objects[i].instance}' on the table")
            elif gap < MIN_OBJECT_GAP_M:
                self.err(ptr, f"object '{objects[j].instance}' is {gap * 100:.1f} cm from '{objects[i].instance}'; "
                              f"the open gripper needs {MIN_OBJECT_GAP_M * 100:.1f} cm between objects")


def load_scene(path: Path | str) -> Scene:
    """Read and validate a scene file; raise :class:`InvalidInput` listing every problem."""
    try:
        doc = read_yaml(path)
    except SourceError as exc:
        raise InvalidInput(f"{path}: not a valid scene", [str(exc.diagnostic)]) from None
    checker = _SceneChecker(doc)
    scene = checker.check()
    if scene is None:
        lines = [str(d) for d in checker.problems] or [str(doc.error((), "not a valid scene"))]
        raise InvalidInput(f"{path}: {len(lines)} problem(s) in scene", lines)
    return scene


def resolve_scene(name_or_path: str | None) -> Scene:
    """Load a scene given as a file path or as the name of a built-in scene (default ``table-1``)."""
    if name_or_path is None:
        return load_scene(builtin_scene_path(DEFAULT_SCENE))
    candidate = Path(name_or_path)
    if candidate.exists() or candidate.suffix in (".yaml", ".yml") or "/" in name_or_path:
        return load_scene(candidate)
    if name_or_path in builtin_scene_names():
        return load_scene(builtin_scene_path(name_or_path))
    raise InvalidInput(f"no scene file or built-in scene named '{name_or_path}'"
                       f"{did_you_mean(name_or_path, builtin_scene_names())}")
