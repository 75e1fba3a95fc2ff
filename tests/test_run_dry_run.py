"""``htask run SKILL --dry-run``: stage display, JSON report, trace, errors; golden outputs."""

from __future__ import annotations

import json

import pytest

from htask.core.errors import ExitCode


@pytest.mark.parametrize("skill", ["tea", "sandwich"])
@pytest.mark.parametrize("robots", ["1", "2"])
def test_dry_run_text_matches_golden(cli, golden, skill, robots):
    result = cli("run", skill, "--dry-run", "--robots", robots)
    assert result.code == 0, result.stderr
    assert result.stdout.startswith(f"Skill {skill}:")
    assert "Stage 0" in result.stdout and "Summary:" in result.stdout
    golden(f"run/{skill}-robots{robots}.txt", result.stdout)


@pytest.mark.parametrize("skill", ["tea", "sandwich"])
@pytest.mark.parametrize("robots", ["1", "2"])
def test_dry_run_json_matches_golden(cli, golden, skill, robots):
    result = cli("run", skill, "--dry-run", "--robots", robots, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)  # exactly one document
    assert doc["skill"] == skill and doc["success"] is True
    for action in doc["actions"]:
        assert set(action) >= {"node", "object", "robot", "start", "end", "success"}
        assert 0.0 <= action["start"] < action["end"] <= doc["time"]
    assert doc["events"] and {"node", "robot", "field", "old", "new", "time"} <= set(doc["events"][0])
    golden(f"run/{skill}-robots{robots}.json", result.stdout)


def test_tea_json_shows_the_paper_order_and_both_arms(cli):
    doc = json.loads(cli("run", "tea", "--dry-run", "--json").stdout)
    objects = [a["object"] for a in doc["actions"]]
    assert objects[0] == "Cup" and sorted(objects[1:]) == ["Sugar", "Tea"]
    assert {a["robot"] for a in doc["actions"][1:]} == {"left", "right"}


def test_fallback_is_visible_and_a_failed_run_exits_1(cli):
    fell_back = cli("run", "sandwich", "--dry-run", "--fail", "Meat")
    assert fell_back.code == 0
    assert "OR 0.1 falls back from 0.1.0" in fell_back.stdout
    failed = cli("run", "tea", "--dry-run", "--fail", "Cup", "--json")
    assert failed.code == ExitCode.FAILED
    doc = json.loads(failed.stdout)
    assert doc["success"] is False and [a["object"] for a in doc["actions"]] == ["Cup"]
    assert "htask: error: skill tea failed" in failed.stderr


def test_trace_holds_the_same_events_as_the_json(cli, tmp_path):
    trace = tmp_path / "tea.jsonl"
    result = cli("run", "tea", "--dry-run", "--trace", trace, "--json")
    assert result.code == 0
    lines = [json.loads(line) for line in trace.read_text().splitlines()]
    assert lines == json.loads(result.stdout)["events"]
    assert "wrote" in result.stderr


def test_physics_runs_need_a_scene_or_dry_run(cli):
    result = cli("run", "tea")
    assert result.code == ExitCode.USAGE
    assert result.stderr.strip() == "htask: error: physics runs need --scene FILE or --dry-run for now"
    assert result.stdout == ""


def test_bad_robot_count_and_unknown_skill(cli):
    assert cli("run", "tea", "--dry-run", "--robots", "3").code == ExitCode.USAGE
    unknown = cli("run", "teh", "--dry-run")
    assert unknown.code == ExitCode.FAILED and "tea" in unknown.stderr
