"""Faults in a simulated run (issue 13, items 7-8): moved, removed, unreachable, missing, touching and
near-edge objects, each asserting the failure kind and the final state of the task tree."""

from __future__ import annotations

import dataclasses

import pytest

from htask.core.errors import UsageError
from htask.core.failures import FAILURE_KINDS
from htask.recipes.loader import find_recipe
from htask.recipes.scene import resolve_scene
from htask.robot.faults import Fault, parse_perturb, parse_remove

pytestmark = pytest.mark.slow


def _run(skill: str, scene, faults=(), robots: int = 2):
    from htask.robot.sim_run import run_skill_in_sim

    return run_skill_in_sim(find_recipe(skill), None, scene, robots=robots, seed=0, faults=faults)


def _moved(scene, name: str, position: tuple[float, float]):
    objects = tuple(dataclasses.replace(o, position=position) if o.instance == name else o for o in scene.objects)
    return dataclasses.replace(scene, objects=objects)


def _node_states(report) -> dict[str, str]:
    """Final status of every node the events mention."""
    states: dict[str, str] = {}
    for event in report["events"]:
        if event["field"] in ("status", "run"):
            states[event["node"]] = event["new"]
    return states


def test_fault_options_parse_and_bad_ones_are_one_line() -> None:
    assert parse_perturb("Cup:+0.05,0@1.3s") == Fault("move", "Cup", 1.3, 0.05, 0.0)
    assert parse_perturb(" Tea:-0.01,.02@2 ") == Fault("move", "Tea", 2.0, -0.01, 0.02)
    assert parse_remove("Meat@5s") == Fault("remove", "Meat", 5.0)
    for bad in ("Cup:+0.05@1s", "Cup+0.05,0@1s", "Cup:a,b@1s", "Cup:0,0@-1s"):
        with pytest.raises(UsageError, match="--perturb"):
            parse_perturb(bad)
    with pytest.raises(UsageError, match="--remove"):
        parse_remove("Meat")


def test_object_moved_during_the_approach_gets_a_second_look() -> None:
    """5 cm is beyond what the approach follows: the arm looks again from home and succeeds."""
    run = _run("tea", resolve_scene("table-1"), [parse_perturb("Cup:+0.05,0@1.3s")])
    report = run.report
    assert report["success"], report["actions"]
    cup = report["actions"][0]
    assert cup["object"] == "Cup" and cup["success"]
    assert cup["details"]["retries"] == 1 and cup["details"]["first_failure"].split(":")[0] in FAILURE_KINDS
    assert report["faults"][0]["fired_at_s"] == pytest.approx(1.3, abs=1 / 240)
    assert _node_states(report)["skill"] == "succeeded"


def test_removed_filling_makes_the_or_fall_back() -> None:
    """Meat gone before its turn: its leaf fails typed (not_found) and the OR takes Lettuce."""
    run = _run("sandwich", resolve_scene("table-1"), [parse_remove("Meat@1s")])
    report = run.report
    states = _node_states(report)
    assert report["success"], report["reason"]
    meat = [e for e in report["events"] if e["field"] == "status" and e["new"] == "failed"]
    assert meat and {e["reason"] for e in meat} == {"not_found"}
    assert [a["object"] for a in report["actions"] if a["success"]] == ["Bread1", "Lettuce", "Bread2"]
    assert states["skill"] == "succeeded"
    assert "Meat" in report["moved_objects"]  # gone counts as moved


def test_removed_object_in_hand_is_a_typed_failure_not_a_crash() -> None:
    run = _run("sandwich", resolve_scene("table-1"), [parse_remove("Bread1@5s")])
    report = run.report
    assert not report["success"]
    bread = report["actions"][0]
    assert bread["object"] == "Bread1" and not bread["success"]
    assert bread["failure"] in ("slipped", "not_found")
    assert _node_states(report)["skill"] == "failed"
    assert report["limit_violations"] == 0


def test_missing_object_fails_before_anything_moves() -> None:
    """Tea is gone from the start: the pre-start check says not_found; the cup is not carried first."""
    run = _run("tea", resolve_scene("table-1"), [parse_remove("Tea@0s")])
    report = run.report
    assert not report["success"] and report["actions"] == []
    assert report["moved_objects"] == ["Tea"]
    assert run.result.reason.endswith(": not_found") and "before starting" not in run.result.reason
    assert _node_states(report)["skill"] == "failed"


def test_near_edge_object_in_reach_succeeds() -> None:
    """Cup at the far corner of the random-scene zone (x 0.75, y 0.45): still picked and served."""
    run = _run("tea", _moved(resolve_scene("table-1"), "Cup", (0.75, 0.45)))
    report = run.report
    assert report["success"], report["actions"]
    assert report["actions"][0]["details"]["placement_error_m"] < 0.025


def test_touching_neighbour_is_judged_on_the_true_state() -> None:
    """Sugar 1 mm from the Cup (closer than the gripper needs; scene files reject it): whatever happens is
    typed from the failure table, and a success means the oracle saw nothing else move."""
    scene = resolve_scene("table-1")
    cup = next(o for o in scene.objects if o.instance == "Cup")
    sugar = next(o for o in scene.objects if o.instance == "Sugar")
    touching = _moved(scene, "Sugar", (cup.position[0], cup.position[1] + cup.size[0] + sugar.size[0] + 0.001))
    run = _run("tea", touching)
    report = run.report
    for action in report["actions"]:
        assert action["success"] or action["failure"] in FAILURE_KINDS
        if action["success"]:
            assert action["details"]["disturbed"] == []
    assert _node_states(report)["skill"] == ("succeeded" if report["success"] else "failed")


def test_cli_faults_give_typed_json_and_bad_ones_one_line(cli) -> None:  # noqa: ANN001
    import json

    result = cli("run", "sandwich", "--scene", "table-1", "--remove", "Bread1@5s", "--json")
    assert result.code == 1
    report = json.loads(result.stdout)  # stdout is the JSON document alone, even with a body removed mid-grasp
    first = report["actions"][0]
    assert first["failure"] in FAILURE_KINDS and first["message"] and isinstance(first["details"], dict)
    assert report["faults"] == [{"fault": "Bread1 removed at 5 s", "fired_at_s": 5.0}]
    bad = cli("run", "tea", "--scene", "table-1", "--perturb", "Cup@1s")
    assert bad.code == 2 and bad.stdout == "" and bad.stderr.count("\n") == 1 and "--perturb" in bad.stderr
