"""The oracle (robot/oracle.py) judges on the true world state; the failure table (core/failures.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from htask.core import errors
from htask.core.failures import FAILURE_KINDS, failure_kind
from htask.recipes.scene import resolve_scene
from htask.robot.oracle import Expectation, judge, moved_objects, tilt_deg


def test_every_robot_error_kind_is_in_the_one_table() -> None:
    from htask.core import failures
    from htask.robot import grasp, online, planning, sim_team, trajectory

    kinds = set()
    for module in (errors, failures, grasp, online, planning, sim_team, trajectory):
        for value in vars(module).values():
            if isinstance(value, type) and issubclass(value, errors.RobotError) and value is not errors.RobotError:
                kinds.add(value.kind)
    assert kinds <= set(FAILURE_KINDS), kinds - set(FAILURE_KINDS)
    assert failure_kind("step_limit") == "timeout" and failure_kind("slip") == "slipped"
    assert failure_kind(None) is None
    with pytest.raises(ValueError):
        failure_kind("exploded")


def test_tilt_and_moved_objects() -> None:
    half = math.sqrt(0.5)
    assert tilt_deg(np.array([0.0, 0.0, 0.0, 1.0])) == pytest.approx(0.0)
    assert tilt_deg(np.array([half, 0.0, 0.0, half])) == pytest.approx(90.0)
    before = {"a": np.zeros(3), "b": np.zeros(3), "c": np.zeros(3)}
    after = {"a": np.array([0.005, 0, 0]), "b": np.array([0.02, 0, 0])}
    assert moved_objects(before, after) == {"b": pytest.approx(0.02), "c": math.inf}


@pytest.mark.slow
def test_judge_reads_the_true_state() -> None:
    from htask.robot.world import World

    scene = resolve_scene("table-1")
    by_name = {o.instance: o for o in scene.objects}
    with World(scene) as world:
        place = scene.places["serving_area"]
        cup = by_name["Cup"]
        top = scene.table.top_height_m
        before = world.oracle.positions()
        c = world.client
        body = world.oracle.body("Cup")
        # Placed: upright at the place, on the table.
        c.resetBasePositionAndOrientation(body, [place[0] + 0.004, place[1], top + cup.height_m / 2], [0, 0, 0, 1])
        ok = judge(world, Expectation(cup, place_xy=place), before, 1.0)
        assert ok.success and ok.details["placement_error_m"] == pytest.approx(0.004, abs=1e-3)
        # Tipped over at the same place.
        half = math.sqrt(0.5)
        c.resetBasePositionAndOrientation(body, [place[0], place[1], top + cup.size[0]], [half, 0, 0, half])
        tipped = judge(world, Expectation(cup, place_xy=place), before, 1.0)
        assert not tipped.success and tipped.failure == "knocked_over"
        # Upright but floating 3 cm above the table: not supported.
        c.resetBasePositionAndOrientation(body, [place[0], place[1], top + cup.height_m / 2 + 0.03], [0, 0, 0, 1])
        floating = judge(world, Expectation(cup, place_xy=place), before, 1.0)
        assert not floating.success and floating.failure == "slipped"
        # Placed, but a neighbour moved 2 cm.
        c.resetBasePositionAndOrientation(body, [place[0], place[1], top + cup.height_m / 2], [0, 0, 0, 1])
        tea = world.oracle.body("Tea")
        position, quat = c.getBasePositionAndOrientation(tea)
        c.resetBasePositionAndOrientation(tea, [position[0] + 0.02, position[1], position[2]], quat)
        disturbed = judge(world, Expectation(cup, place_xy=place), before, 1.0)
        assert not disturbed.success and disturbed.failure == "disturbed" and disturbed.details["disturbed"] == ["Tea"]
        # Removed from the world: reported, not raised.
        world.remove_object("Cup")
        gone = judge(world, Expectation(cup, place_xy=place), before, 1.0)
        assert not gone.success and gone.details["placement_error_m"] is None
