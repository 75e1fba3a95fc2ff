"""Tag perception: what each camera sees, typed failures, and the noise model."""

from __future__ import annotations

import numpy as np
import pytest

from htask.core.errors import ObjectNotFound
from htask.recipes.scene import resolve_scene
from htask.robot.perception import Perception
from htask.robot.world import World

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("scene", ["table-1", "table-2", "table-3"])
def test_head_camera_sees_every_table_object(scene):
    spec = resolve_scene(scene)
    with World(spec, arm_pose="tuck") as world:  # arms out of the head camera's view
        seen = Perception(world).detect(["head"])
        assert sorted(seen) == sorted(o.tag for o in spec.objects)
        for obj in spec.objects:
            det = seen[obj.tag]
            assert det.instance == obj.instance and det.category == obj.category
            top = world.oracle.object_pose(obj.instance)[0] + [0, 0, obj.height_m / 2]
            assert np.linalg.norm(det.position - top) < 0.03, "noisy, but near the tag on the top face"


@pytest.mark.parametrize("scene", ["table-1", "table-2", "table-3"])
def test_all_cameras_together_see_every_object_with_arms_untucked(scene):
    spec = resolve_scene(scene)
    with World(spec) as world:
        assert sorted(Perception(world).detect()) == sorted(o.tag for o in spec.objects)


def test_an_arm_occludes_the_head_camera():
    """In untuck the left gripper hangs between the head camera and a sugar placed below it."""
    scene = resolve_scene("table-3")
    below_left_gripper = [0.70, 0.28, scene.table.top_height_m + 0.045]
    with World(scene) as world:
        perception = Perception(world)
        world.move_object("Sugar", below_left_gripper)
        world.step(60)
        assert 3 not in perception.detect(["head"])
        assert perception.locate("Sugar").camera == "left_hand"
        world.reset("tuck")
        world.move_object("Sugar", below_left_gripper)
        world.step(60)
        assert 3 in perception.detect(["head"])


def test_locate_by_instance_and_category():
    with World(resolve_scene("table-1")) as world:
        perception = Perception(world)
        assert perception.locate("Cup").tag == 1
        assert [d.instance for d in perception.locate_all("bread")] == ["Bread1", "Bread2"]
        with pytest.raises(ObjectNotFound):
            perception.locate("Coffee")  # not in the scene at all


def test_removed_object_is_not_found():
    with World(resolve_scene("table-1")) as world:
        world.remove_object("Teapot")
        perception = Perception(world)
        with pytest.raises(ObjectNotFound):
            perception.locate("Teapot")
        assert perception.locate("Cup").instance == "Cup"


def test_out_of_view_and_out_of_range():
    with World(resolve_scene("table-1")) as world:
        perception = Perception(world)
        world.set_head_pan(1.3963, teleport=True)  # head turned hard left: the right-hand side leaves its view
        seen = perception.detect(["head"])
        assert 5 not in seen and 7 not in seen  # Bread1, Meat on the right
        world.set_head_pan(0.0, teleport=True)
        perception.configure("head", max_range_m=0.5)
        assert perception.detect(["head"]) == {}
        with pytest.raises(ObjectNotFound):
            perception.locate("Cup", cameras=["head"])


def test_hand_camera_sees_only_its_side_and_an_arm_can_occlude():
    with World(resolve_scene("table-1")) as world:
        perception = Perception(world)
        left = set(perception.detect(["left_hand"]))
        assert left and left <= {1, 2, 3, 4}, "in untuck the left hand camera looks at the tea things"
        # an occluder between the head camera and the cup hides its tag
        cup = world.oracle.object_pose("Cup")[0]
        cam = perception.detectors["head"].pose()[0]
        blocker = world.client.createMultiBody(0, world.client.createCollisionShape(world.p.GEOM_SPHERE, radius=0.03),
                                               -1, (cam + 0.5 * (cup - cam)).tolist())
        assert 1 not in perception.detect(["head"])
        perception.configure("head", occlusion=False)
        assert 1 in perception.detect(["head"])
        world.client.removeBody(blocker)


def test_noise_statistics_match_sigma():
    with World(resolve_scene("table-1")) as world:
        sigma = 0.01
        perception = Perception(world, seed=3)
        perception.configure("head", sigma_position_m=sigma, sigma_yaw_rad=0.05)
        truth = world.bodies.tag_pose(world.oracle.body("Cheese"))[0]
        samples = np.array([perception.detect(["head"])[9].position for _ in range(400)])
        errors = samples - truth
        assert np.abs(errors.mean(axis=0)).max() < 3 * sigma / np.sqrt(400) + 1e-4
        assert errors.std(axis=0) == pytest.approx([sigma] * 3, rel=0.15)
        again = Perception(world, seed=3)
        again.configure("head", sigma_position_m=sigma, sigma_yaw_rad=0.05)
        assert np.allclose(again.detect(["head"])[9].position, samples[0]), "same seed, same noise"
