"""The typed run report is built from the executor's event stream alone (issue 12, part 2)."""

from __future__ import annotations

import json

from htask.recipes.events import ACCOUNT, SKILL_NODE, Event, WorldAccount, traced
from htask.recipes.loader import find_recipe
from htask.recipes.report import RunReport, render_summary, report_from_json
from htask.recipes.spreading import Executor
from htask.robot.fake import FakeTeam, Scripted


def _dry_run(skill: str = "sandwich", **script: Scripted) -> tuple[RunReport, list[Event]]:
    events: list[Event] = []
    result = Executor([find_recipe(skill)], FakeTeam(2, script=script)).run(events.append)
    return result.report, events


def test_the_executors_report_is_the_one_its_events_give() -> None:
    report, events = _dry_run()
    assert report == RunReport.from_events(events)
    assert report.success and report.account is None
    assert [a.obj for a in report.actions] == ["Bread1", "Meat", "Bread2"]  # one alternative of the OR


def test_a_failure_kind_travels_on_the_actions_end_event() -> None:
    report, events = _dry_run(Meat=Scripted(success=False))
    failed = [a for a in report.actions if not a.success]
    assert failed and failed[0].obj == "Meat" and failed[0].failure == "scripted_failure"
    assert render_summary(report).count("FAILED") == len(failed)


def test_a_world_account_makes_it_a_physics_report() -> None:
    report, events = _dry_run()
    account = WorldAccount(("Bread1",), 0, 12.5, 0.25, 0, float("inf"))
    events.append(Event(SKILL_NODE, None, ACCOUNT, None, None, report.time_s, report.ticks, payload=account))
    physics = RunReport.from_events(events, keep_events=True)
    doc = physics.to_json()
    assert physics.account == account and doc["moved_objects"] == ["Bread1"] and doc["min_arm_distance_m"] is None
    assert {"placement_error_m", "arm", "duration_s", "message", "details"} <= set(doc["actions"][0])
    assert len(doc["events"]) == len(traced(events)) == len(events) - 1  # the account is no state change
    assert report_from_json(json.loads(json.dumps(doc))).to_json() == {k: v for k, v in doc.items() if k != "events"}
