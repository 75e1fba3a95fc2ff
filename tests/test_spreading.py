"""The activation-spreading executor on hand-built trees and the paper's recipes."""

from __future__ import annotations

import pytest

from htask.core.errors import UsageError
from htask.recipes.events import ACTIVE, CLAIMED, COMMITTED, LEVEL, SKILL_NODE, STATE_FIELDS, Event
from htask.recipes.loader import find_recipe
from htask.recipes.behaviours import leaf_potential
from htask.recipes.spreading import Executor, FlatTree
from htask.recipes.synthetic import tree_from_spec
from htask.robot.fake import FakeTeam, Scripted
from htask.recipes.team import INFEASIBLE


def run(spec_or_tree, robots=2, script=None, **kwargs):
    tree = tree_from_spec(spec_or_tree) if isinstance(spec_or_tree, (str, tuple)) else spec_or_tree
    team = FakeTeam(robots, script=script)
    executor = Executor(tree, team, **kwargs)
    events = list(executor.events())
    return executor.result, team, events


def intervals(team, obj):
    return [(f.robot, f.start_s, f.end_s) for f in team.history if f.action.obj == obj]


def ran(team):
    return [f.action.obj for f in sorted(team.history, key=lambda f: (f.start_s, f.end_s))]


@pytest.mark.parametrize("robots", [1, 2])
def test_then_runs_children_strictly_in_order(robots):
    result, team, _ = run(("then", "A", "B", "C", "D"), robots)
    assert result.success
    assert ran(team) == ["A", "B", "C", "D"]
    history = sorted(team.history, key=lambda f: f.start_s)
    for before, after in zip(history, history[1:]):
        assert after.start_s >= before.end_s


def test_and_completes_all_children_on_both_robots_at_once():
    result, team, _ = run(find_recipe("tea"), 2)
    assert result.success
    assert sorted(ran(team)) == ["Cup", "Sugar", "Tea"]
    (tea_robot, tea_start, tea_end), = intervals(team, "Tea")
    (sugar_robot, sugar_start, sugar_end), = intervals(team, "Sugar")
    assert tea_robot != sugar_robot
    assert tea_start < sugar_end and sugar_start < tea_end  # the intervals overlap
    (_, _, cup_end), = intervals(team, "Cup")
    assert min(tea_start, sugar_start) >= cup_end  # THEN: the cup first


def test_and_on_one_robot_still_completes_every_child():
    result, team, _ = run(("and", "A", "B", "C"), 1)
    assert result.success and sorted(ran(team)) == ["A", "B", "C"]


def test_or_completes_exactly_one_alternative():
    result, team, _ = run(find_recipe("sandwich"), 2)
    assert result.success
    fillings = [obj for obj in ran(team) if obj in ("Meat", "Lettuce")]
    assert len(fillings) == 1
    assert ran(team)[0] == "Bread1" and ran(team)[-1] == "Bread2"


@pytest.mark.parametrize("cheap", ["A", "B"])
def test_or_chooses_the_alternative_with_the_highest_potential(cheap):
    script = {"A": Scripted(cost_s=9.0), "B": Scripted(cost_s=9.0), cheap: Scripted(cost_s=1.0)}
    result, team, _ = run(("or", "A", "B"), 2, script)
    assert result.success and ran(team) == [cheap]


def test_or_skips_an_alternative_no_robot_can_do():
    result, team, events = run(("or", "A", "B"), 2, {"A": Scripted(cost_s=0.5, feasible_for=())})
    assert result.success and ran(team) == ["B"]


def test_or_falls_back_when_the_chosen_alternative_fails():
    result, team, events = run(find_recipe("sandwich"), 2, {"Meat": Scripted(success=False)})
    assert result.success
    assert ran(team) == ["Bread1", "Meat", "Lettuce", "Bread2"]
    fallbacks = [e for e in events if e.field == COMMITTED and e.new is None]
    assert [e.reason for e in fallbacks] == ["fallback"]


def test_or_falls_back_from_a_then_that_fails_half_way():
    result, team, _ = run(("or", ("then", "A", "B"), "C"), 1, {"A": Scripted(cost_s=0.1), "B": Scripted(success=False)})
    assert result.success
    assert ran(team) == ["A", "B", "C"]


def test_or_fails_when_every_alternative_fails():
    script = {"A": Scripted(success=False), "B": Scripted(success=False)}
    result, team, _ = run(("then", ("or", "A", "B"), "C"), 2, script)
    assert not result.success
    assert sorted(ran(team)) == ["A", "B"]


def test_then_fails_when_a_child_fails_and_stops_there():
    result, team, _ = run(("then", "A", "B", "C"), 2, {"B": Scripted(success=False, failure="unreachable")})
    assert not result.success
    assert ran(team) == ["A", "B"]
    assert "0.1" in result.reason and "unreachable" in result.reason


def test_and_fails_when_a_child_fails_but_lets_running_siblings_finish():
    script = {"A": Scripted(success=False, duration_s=1.0), "B": Scripted(duration_s=5.0), "C": Scripted()}
    result, team, _ = run(("and", "A", "B", "C"), 2, script)
    assert not result.success
    assert sorted(ran(team)) == ["A", "B"]  # C never starts once the AND failed
    assert result.time_s == 5.0  # B, already running, was waited for


def test_a_leaf_only_one_robot_can_do_runs_on_that_robot():
    result, team, _ = run(("and", "A", "B"), 2, {"A": Scripted(feasible_for=("right",))})
    assert result.success
    assert intervals(team, "A")[0][0] == "right"


def test_two_robots_never_run_the_same_node():
    result, team, events = run(("and", *(f"O{i}" for i in range(7))), 2)
    assert result.success
    nodes = [f.action.node_id for f in team.history]
    assert len(nodes) == len(set(nodes)) == 7
    claims = [e for e in events if e.field == CLAIMED]
    assert len(claims) == 7 and len({e.node for e in claims}) == 7
    assert {f.robot for f in team.history} == {"left", "right"}


def test_each_robot_keeps_its_own_copy_of_the_state():
    executor = Executor(find_recipe("tea"), FakeTeam(2))
    executor.tick()  # left claims the cup
    left, right = executor.spreader.copies["left"], executor.spreader.copies["right"]
    cup = executor.flat.index["0.0"]
    assert left.active[cup] and left.level[cup] == 1.0 and left.potential[cup] > 0
    assert not right.active[cup] and right.level[cup] == 0.0 and right.potential[cup] == 0.0
    assert executor.spreader.team.claimed[cup] == "left"


def test_skill_node_spreads_only_to_the_chosen_skill():
    forest = [find_recipe("tea"), find_recipe("sandwich")]
    executor = Executor(forest, FakeTeam(2), skill="sandwich")
    events = list(executor.events())
    assert executor.result.success
    assert executor.flat.skills == ("tea", "sandwich")
    assert {a.obj for a in executor.result.report.actions} <= {"Bread1", "Bread2", "Meat", "Lettuce"}
    first_levels = [e for e in events if e.field == LEVEL and e.tick == 1 and e.robot == "left"]
    assert [e.node for e in first_levels[:2]] == [SKILL_NODE, "0"]


def test_choosing_a_skill_is_required_and_checked():
    forest = [find_recipe("tea"), find_recipe("sandwich")]
    with pytest.raises(UsageError):
        Executor(forest, FakeTeam(1))
    with pytest.raises(UsageError, match="unknown skill"):
        Executor(forest, FakeTeam(1), skill="coffee")


def test_levels_below_the_threshold_activate_nothing():
    result, team, events = run(("then", "A"), 1, root_level=0.4)
    assert not result.success and result.reason == "no robot can continue"
    assert team.history == []
    assert not any(e.field == ACTIVE and e.new for e in events)


def test_the_tick_loop_is_bounded():
    result, team, _ = run(("then", "A", "B", "C"), 1, max_ticks=2)
    assert not result.success and "tick limit" in result.reason
    assert result.ticks == 2


def test_events_carry_only_known_fields_and_the_executor_prints_nothing(capsys):
    _, _, events = run(find_recipe("sandwich"), 2, {"Meat": Scripted(success=False)})
    assert capsys.readouterr() == ("", "")
    assert all(isinstance(e, Event) for e in events)
    known = set(STATE_FIELDS) | {"claimed", "status", "committed", "run"}
    assert {e.field for e in events} <= known
    times = [e.time for e in events]
    assert times == sorted(times)
    assert events[0].field == "run" and events[-1].field == "run" and events[-1].new == "succeeded"


def test_leaf_potential_prefers_lower_cost():
    assert leaf_potential(1.0) > leaf_potential(5.0) > 0.0
    assert leaf_potential(INFEASIBLE) == 0.0


def test_flat_tree_is_preorder_with_the_skill_node_first():
    flat = FlatTree.build(find_recipe("tea"))
    assert flat.keys == (SKILL_NODE, "0", "0.0", "0.1", "0.1.0", "0.1.1")
    assert all(flat.parents[i] < i for i in range(1, flat.size))


def test_log_consumer_reports_what_the_robots_did(caplog):
    import logging

    from htask.recipes.events import LogEvents

    with caplog.at_level(logging.INFO, logger="htask.executor"):
        Executor(find_recipe("tea"), FakeTeam(2)).run(LogEvents())
    messages = [r.getMessage() for r in caplog.records]
    assert any("0.1.1 right status: 'pending' -> 'running'" in m for m in messages)
    assert not any(" level:" in m for m in messages)  # per-robot state stays at DEBUG
