"""The robot's activity in words (htask.cli.narration), from a real run's events on the fake team."""

from __future__ import annotations

import pytest

from htask.cli.narration import Narration, action_words, activity_line, robot_words
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.spreading import Executor
from htask.robot.fake import FakeTeam

RECIPES = load_builtin_recipes()


def _events(skill: str, robots: int) -> list:
    events: list = []
    Executor(list(RECIPES.values()), FakeTeam(robots), skill=skill).run(events.append)
    return events


def test_each_leaf_reads_as_its_action():
    tea = RECIPES["tea"]
    words = {leaf.node_id: action_words(tea, leaf.node_id) for leaf in tea.root.leaves()}
    for leaf in tea.root.leaves():
        a = leaf.action
        verb = "pouring" if a.variant == "pour" else "placing"
        assert words[leaf.node_id].startswith(f"{verb} {a.obj} ")
        assert ("_" not in words[leaf.node_id]), words  # a named place reads as words
    assert action_words(tea, tea.root.node_id) is None  # an inner node has no action


@pytest.mark.parametrize("skill", sorted(RECIPES))
@pytest.mark.parametrize("robots", [1, 2])
def test_a_log_gets_one_line_per_action_started(skill: str, robots: int):
    tree = RECIPES[skill]
    lines: list[str] = []
    narrate = Narration(tree, lines.append, starts_only=True)
    events = _events(skill, robots)
    for event in events:
        narrate(event)
    started = [e for e in events if e.to_dict()["field"] == "status" and e.to_dict()["new"] == "running"]
    assert len(lines) == len(started) > 0
    for line, event in zip(lines, started):
        data = event.to_dict()
        assert f"{robot_words(data['robot'])}: {action_words(tree, data['node'])}" in line


def test_a_spinner_follows_both_arms_and_goes_idle_at_the_end():
    tree = RECIPES["tea"]
    lines: list[str] = []
    narrate = Narration(tree, lines.append)
    for event in _events("tea", 2):
        narrate(event)
    assert any("left arm:" in line and "right arm:" in line for line in lines)  # the two pours overlap
    assert lines[-1].endswith(tree.name.lower()) and narrate.doing == {}
    assert activity_line(tree, {}, 3.0) == f"t =   3.0 s  {tree.name.lower()}"
