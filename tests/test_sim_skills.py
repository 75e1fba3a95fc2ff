"""Baxter in PyBullet (DIRECT, fixed seeds): the paper's skills on the paper's scenes, judged by the world."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from htask.recipes.loader import find_recipe
from htask.recipes.scene import resolve_scene
from htask.recipes.team import PickAndPlace

pytestmark = pytest.mark.slow

SCENES = ("table-1", "table-2", "table-3")


@pytest.fixture(scope="module")
def runs():
    """Each (skill, scene) run once for the whole module (physics is the expensive part)."""
    from htask.robot.sim_run import run_skill_in_sim

    cache = {}

    def get(skill: str, scene: str, robots: int = 2):
        key = (skill, scene, robots)
        if key not in cache:
            cache[key] = run_skill_in_sim(find_recipe(skill), None, resolve_scene(scene), robots=robots, seed=0)
        return cache[key]

    return get


def skill_instances(skill: str) -> set[str]:
    return {i for use in find_recipe(skill).objects for i in use.instances}


@pytest.mark.parametrize("scene", SCENES)
@pytest.mark.parametrize("skill", ["tea", "sandwich"])
def test_skill_completes_and_only_its_objects_move(runs, skill: str, scene: str) -> None:
    run = runs(skill, scene)
    report = run.report
    assert report["success"], report["actions"]
    assert report["limit_violations"] == 0
    assert report["arm_proximity_events"] == 0
    assert set(report["moved_objects"]) <= skill_instances(skill)
    for action in report["actions"]:
        assert action["success"]
        assert action["placement_error_m"] is not None and action["placement_error_m"] < 0.025
        assert action["arm"] in ("left", "right")
    if skill == "sandwich":
        # Bread, one filling (the OR), bread: exactly three objects moved, both slices among them.
        assert {"Bread1", "Bread2"} <= set(report["moved_objects"])
        assert len(report["moved_objects"]) == 3
    else:
        assert "Cup" in report["moved_objects"]  # tea and sugar are poured and put back
        pours = [a for a in report["actions"] if a["object"] in ("Tea", "Sugar")]
        assert pours and all(a["details"]["pour"]["over_cup"] for a in pours), "tilted over the true cup"
    assert report["sim_time_s"] > 0 and report["wall_time_s"] > 0


@pytest.mark.parametrize("scene", SCENES)
def test_sandwich_layers_stack_on_the_plate(runs, scene: str) -> None:
    """Bread1, the filling and Bread2 end above the plate, each on the one before."""
    run = runs("sandwich", scene)
    final = {k: np.array(v) for k, v in run.extra["final_positions"].items()}
    order = [a["object"] for a in run.report["actions"] if a["success"]]
    plate = np.array(resolve_scene(scene).places["plate"])
    heights = []
    for name in order:
        assert np.linalg.norm(final[name][:2] - plate) < 0.03, name
        heights.append(final[name][2])
    assert heights == sorted(heights) and len(set(order)) == 3


def test_coffee_a_skill_taught_by_a_file_completes_in_physics() -> None:
    """The tutorial's coffee (docs/tutorial.md): mug, coffee poured, then milk OR cream poured, on its table."""
    from pathlib import Path

    from htask.robot.sim_run import run_skill_in_sim

    scene = resolve_scene(str(Path(__file__).parent / "data" / "coffee-table.yaml"))
    report = run_skill_in_sim(find_recipe("coffee"), None, scene, robots=2, seed=0).report
    assert report["success"], report["actions"]
    assert report["limit_violations"] == 0 and report["arm_proximity_events"] == 0
    done = [a["object"] for a in report["actions"] if a["success"]]
    assert done[:2] == ["Mug", "Coffee"] and len(done) == 3 and done[2] in ("Milk", "Cream")  # one alternative
    assert set(report["moved_objects"]) <= skill_instances("coffee") and "Mug" in report["moved_objects"]
    for action in report["actions"]:
        assert action["placement_error_m"] is not None and action["placement_error_m"] < 0.025
    pours = [a for a in report["actions"] if a["object"] != "Mug"]
    assert all(a["details"]["pour"]["over_cup"] for a in pours), "tilted over the true mug"


def test_unreachable_object_is_a_typed_failure() -> None:
    from htask.robot.sim_run import run_skill_in_sim

    scene = resolve_scene("table-1")
    objects = tuple(dataclasses.replace(o, position=(1.1, o.position[1])) if o.instance == "Cup" else o
                    for o in scene.objects)
    far = dataclasses.replace(scene, objects=objects)
    run = run_skill_in_sim(find_recipe("tea"), None, far, robots=2, seed=0)
    report = run.report
    assert not report["success"]
    assert report["moved_objects"] == []
    # The pre-start check finds it before anything moves: no action starts, the Cup leaf fails typed.
    assert report["actions"] == []
    failed = [e for e in report["events"] if e["new"] == "failed" and e["node"] != "skill"]
    assert failed and failed[0]["reason"] == "unreachable"
    assert run.result.reason.endswith(": unreachable") and "Cup" in run.result.reason


def test_object_moved_during_the_approach_is_followed() -> None:
    """The dynamic environment: the cup is pushed 2.5 cm while the hand descends; Ruckig re-targets."""
    from htask.robot.execution import execute
    from htask.robot.sim_team import SimTeam
    from htask.robot.world import World

    with World(resolve_scene("table-1")) as world:
        team = SimTeam(world, 2, seed=1)
        ctx, planner = team.contexts["left"], team.planners["left"]
        plan = planner.plan(PickAndPlace("0.0", "Cup", "cup", "serving_area"))
        program = execute(ctx, plan)
        for _ in range(plan.to_hover.traj.steps + 10):
            next(program)
            world.step(1)
        pos, _ = world.oracle.object_pose("Cup")
        world.move_object("Cup", [pos[0] + 0.025, pos[1] - 0.01, pos[2]])
        outcome = None
        for _ in range(20_000):
            try:
                next(program)
            except StopIteration as stop:
                outcome = stop.value
                break
            world.step(1)
        assert outcome is not None and outcome.success, outcome
        assert outcome.details["retargets"] >= 1
        final, _ = world.oracle.object_pose("Cup")
        np.testing.assert_allclose(final[:2], world.scene.places["serving_area"], atol=0.025)
        assert team.monitor.violations == 0 and team.limit_violations == 0, "no sample over a limit, no jump"


def test_grasp_needs_the_object_between_the_fingers_and_slips_under_overload() -> None:
    """No constraint from closing on air; a held cup pulled harder than 2*mu*F gets away -> GraspSlipped."""
    from htask.core.errors import GraspSlipped
    from htask.robot import grasp
    from htask.robot.sim_team import SimTeam
    from htask.robot.world import World

    with World(resolve_scene("table-1")) as world:
        team = SimTeam(world, 2, seed=0)
        plan = team.planners["left"].plan(PickAndPlace("0.0", "Cup", "cup", "serving_area"))
        # Closing above the cup (hover) grips nothing: no constraint.
        world.set_arm_joints("left", plan.q_hover)
        world.set_gripper("left", 0.0)
        world.step(grasp.CLOSE_STEPS)
        with pytest.raises(grasp.NoGrasp):
            grasp.attach(world, "left", plan.grasp_point)
        world.set_gripper("left", 1.0, teleport=True)
        world.set_arm_joints("left", plan.q_grasp)
        world.step(10)
        world.set_gripper("left", 0.0)
        world.step(grasp.CLOSE_STEPS)
        held = grasp.attach(world, "left", plan.grasp_point)
        assert held.body == world.oracle.body("Cup")
        assert grasp.check_slip(world, held) < 0.005
        cup = world.oracle.body("Cup")
        with pytest.raises(GraspSlipped):
            for _ in range(240):
                where, _ = world.oracle.object_pose("Cup")
                world.client.applyExternalForce(cup, -1, [0.0, 0.0, 400.0], where.tolist(), world.p.WORLD_FRAME)
                world.step(1)
                grasp.check_slip(world, held)


def test_arm_watch_sees_arms_that_come_close_and_ignores_distant_ones() -> None:
    from htask.robot import kinematics as kin
    from htask.robot.sim_team import SimTeam
    from htask.robot.world import World

    with World(resolve_scene("table-1")) as world:
        team = SimTeam(world, 2, seed=0)
        team._watch_arms()
        assert team.stats.proximity_events == 0 and team.stats.min_arm_distance_m == float("inf")
        # Both arms swung in front of the torso into each other.
        world.set_arm_joints("left", [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        world.set_arm_joints("right", [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        team._watch_arms()
        assert team.stats.proximity_events > 0 and team.stats.min_arm_distance_m < 0.03
        world.set_arm_joints("left", kin.NAMED_POSES["untuck"]["left"])
