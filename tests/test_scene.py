"""Scene files: broken scenes give path:line:col errors; random scenes are valid and reproducible."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest

from htask.core.errors import InvalidInput
from htask.recipes.scene import builtin_scene_names, load_scene, resolve_scene
from htask.robot.scene_random import X_RANGE, Y_MAX, footprint_radius, random_scene

GOOD_HEAD = """htask_scene: 1
name: broken
table:
  top_height_m: 0.775
  center: [0.80, 0.0]
  size: [0.70, 1.20]
places:
  serving_area: [0.62, 0.10]
objects:
"""
CUP = """  - instance: Cup
    category: cup
    tag: 1
    pose: {position: [0.56, 0.30], yaw_deg: 0}
    shape: cylinder
    size: [0.022, 0.080]
    mass_kg: 0.12
    colour: white
"""


def _problems(tmp_path: Path, text: str) -> list[str]:
    path = tmp_path / "scene.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InvalidInput) as info:
        load_scene(path)
    return [line.replace(str(path), "scene.yaml") for line in info.value.diagnostics]


def test_builtin_scenes_load():
    assert {"table-1", "table-2", "table-3"} <= set(builtin_scene_names())
    for name in ("table-1", "table-2", "table-3"):
        scene = resolve_scene(name)
        assert len(scene.objects) == 9 and len(scene.categories) == 8


def test_misspelt_shape_points_at_the_value(tmp_path):
    text = GOOD_HEAD + CUP.replace("shape: cylinder", "shape: cylnder")
    assert _problems(tmp_path, text) == [
        "scene.yaml:14:12: error: unknown shape 'cylnder' (did you mean 'cylinder'?)"]


def test_second_object_with_every_kind_of_mistake(tmp_path):
    second = """  - instance: Cup
    category: cup
    tag: 1
    pose: {position: [2.0, 0.30]}
    shape: box
    size: [0.022, -0.080, 0.1]
    mass_kg: heavy
    colour: purple
    texture: x
"""
    problems = _problems(tmp_path, GOOD_HEAD + CUP + second)
    assert sorted(problems) == sorted([
        "scene.yaml:26:5: error: unknown key 'texture'",
        "scene.yaml:18:15: error: duplicate instance 'Cup' (also object 1)",
        "scene.yaml:20:10: error: duplicate tag 1 (also object 1)",
        "scene.yaml:21:22: error: object 'Cup' at [2.0, 0.3] is not on the table",
        "scene.yaml:23:19: error: must be positive, got -0.08",
        "scene.yaml:24:14: error: expected a number, got str 'heavy'",
        "scene.yaml:25:13: error: unknown colour 'purple'",
    ])


def test_missing_keys_and_bad_table(tmp_path):
    text = GOOD_HEAD.replace("  top_height_m: 0.775\n", "  top_height_m: -1\n") + CUP.replace("    tag: 1\n", "")
    problems = _problems(tmp_path, text)
    assert "scene.yaml:4:17: error: must be positive, got -1" in problems
    assert any(p.startswith("scene.yaml:10:5: error: missing key 'tag'") for p in problems)


def test_place_off_the_table_and_wrong_format(tmp_path):
    text = GOOD_HEAD.replace("htask_scene: 1", "htask_scene: 2").replace("[0.62, 0.10]", "[0.10, 0.10]") + CUP
    assert sorted(_problems(tmp_path, text)) == sorted([
        "scene.yaml:1:14: error: unsupported scene format 2; this htask reads 1",
        "scene.yaml:8:17: error: place 'serving_area' is not on the table",
    ])


def test_not_yaml(tmp_path):
    problems = _problems(tmp_path, "objects: [unclosed\n")
    assert len(problems) == 1 and problems[0].startswith("scene.yaml:")


@pytest.mark.parametrize("seed", [0, 1, 7, 42, 1234])
def test_random_scene_is_valid_and_reproducible(seed):
    template = resolve_scene("table-1")
    scene = random_scene(seed, template)
    assert scene == random_scene(seed, template), "same seed, same scene"
    assert [(o.instance, o.category, o.tag, o.shape, o.size, o.mass_kg) for o in scene.objects] == \
        [(o.instance, o.category, o.tag, o.shape, o.size, o.mass_kg) for o in template.objects]
    for obj in scene.objects:
        x, y = obj.position
        assert X_RANGE[0] <= x <= X_RANGE[1] and abs(y) <= Y_MAX
        assert scene.table.contains(x, y)
        for place in scene.places.values():
            assert math.dist(place, obj.position) > footprint_radius(obj) + 0.05, "keeps clear of places"
    for a, b in itertools.combinations(scene.objects, 2):
        assert math.dist(a.position, b.position) > footprint_radius(a) + footprint_radius(b), \
            f"{a.instance} overlaps {b.instance}"


def test_random_scenes_differ_between_seeds():
    assert random_scene(1).objects != random_scene(2).objects


def test_overlapping_objects_are_reported_at_the_second_position(tmp_path):
    second = CUP.replace("instance: Cup", "instance: Cup2").replace("tag: 1", "tag: 2").replace(
        "[0.56, 0.30]", "[0.58, 0.31]")
    problems = _problems(tmp_path, GOOD_HEAD + CUP + second)
    assert problems == ["scene.yaml:21:22: error: object 'Cup2' overlaps 'Cup' on the table"]


def test_paper_scenes_have_no_overlaps():
    for name in builtin_scene_names():
        resolve_scene(name)  # raises InvalidInput on any overlap


def test_a_neighbour_closer_than_the_gripper_needs_is_reported(tmp_path):
    # Cup radius 2.2 cm: centres 5.4 cm apart leave a 1.0 cm gap, under the 1.6 cm the open fingers need.
    second = CUP.replace("instance: Cup", "instance: Cup2").replace("tag: 1", "tag: 2").replace(
        "[0.56, 0.30]", "[0.614, 0.30]")
    problems = _problems(tmp_path, GOOD_HEAD + CUP + second)
    assert len(problems) == 1
    assert problems[0].startswith("scene.yaml:21:22: error: object 'Cup2' is 1.0 cm from 'Cup'")
    wide = second.replace("[0.614, 0.30]", "[0.625, 0.30]")  # 2.1 cm: enough
    path = tmp_path / "wide.yaml"
    path.write_text(GOOD_HEAD + CUP + wide, encoding="utf-8")
    assert len(load_scene(path).objects) == 2


def test_grid_neighbour_search_finds_exactly_the_brute_force_pairs():
    import random

    from htask.recipes.scene import SceneObject, bounding_radius, near_pairs

    rng = random.Random(3)
    objects = [SceneObject(f"o{i}", "thing", i, (rng.uniform(0, 2), rng.uniform(0, 2)), rng.uniform(0, 90),
                           rng.choice(["box", "cylinder"]), (rng.uniform(0.01, 0.08), rng.uniform(0.01, 0.08), 0.05),
                           0.1, (1, 1, 1, 1)) for i in range(400)]
    reach = 0.016
    brute = sorted(((i, j) for i, j in itertools.combinations(range(len(objects)), 2)
                    if math.dist(objects[i].position, objects[j].position)
                    <= bounding_radius(objects[i]) + bounding_radius(objects[j]) + reach), key=lambda p: (p[1], p[0]))
    assert brute and near_pairs(objects, reach) == brute


def test_a_giant_among_small_objects_is_compared_without_gridding_it():
    """A bounding radius of 1e300 m once made the grid exhaust memory; it must still find every near pair."""
    from htask.recipes.scene import SceneObject, bounding_radius, near_pairs

    small = [SceneObject(f"o{i}", "thing", i, (0.1 * i, 0.0), 0.0, "cylinder", (0.01, 0.05), 0.1, (1, 1, 1, 1))
             for i in range(6)]
    giant = SceneObject("giant", "thing", 99, (0.25, 3.0), 0.0, "sphere", (1e300,), 0.1, (1, 1, 1, 1))
    objects = small[:3] + [giant] + small[3:]
    reach = 0.016
    brute = sorted(((i, j) for i, j in itertools.combinations(range(len(objects)), 2)
                    if math.dist(objects[i].position, objects[j].position)
                    <= bounding_radius(objects[i]) + bounding_radius(objects[j]) + reach), key=lambda p: (p[1], p[0]))
    assert near_pairs(objects, reach) == brute
    assert {p for p in brute if 3 in p} == {(i, 3) for i in range(3)} | {(3, j) for j in range(4, 7)}


def test_an_object_wider_than_the_table_is_reported_at_its_size(tmp_path):
    text = GOOD_HEAD + CUP.replace("size: [0.022, 0.080]", "size: [22.0, 0.080]")
    assert _problems(tmp_path, text) == [
        "scene.yaml:15:11: error: object 'Cup' is larger than the table (0.7 m x 1.2 m) at its yaw"]


@pytest.mark.slow
@pytest.mark.parametrize("seed", [2, 19, 41])
def test_random_scene_objects_are_seen_reached_and_apart(seed):
    from htask.recipes.scene import MIN_OBJECT_GAP_M, footprint_gap
    from htask.robot.perception import Perception
    from htask.robot.world import World

    scene = random_scene(seed)
    with World(scene) as world:
        seen = Perception(world, seed=0).detect(["head"])
    assert {o.tag for o in scene.objects} <= set(seen), "every object visible from the home pose"
    for a, b in itertools.combinations(scene.objects, 2):
        assert footprint_gap(a.footprint(), b.footprint()) >= MIN_OBJECT_GAP_M
