"""The scripted fake robot team: names, clock, scripts, random policy, protocol."""

from __future__ import annotations

import pytest

from htask.robot.fake import BASE_S, VARIANT_S, FakeTeam, RandomPolicy, Scripted, model_duration
from htask.robot.team_names import robot_names
from htask.recipes.team import INFEASIBLE, PickAndPlace, RobotTeam


def act(node_id="0.0", obj="Cup", variant="place"):
    return PickAndPlace(node_id, obj, obj.lower(), "serving_area", variant)


def test_robot_names_follow_baxters_arms():
    assert robot_names(1) == ("baxter",)  # the whole robot, as in the sim
    assert robot_names(2) == ("left", "right")
    assert robot_names(3) == ("left", "right", "robot3")
    with pytest.raises(ValueError):
        robot_names(0)


def test_it_is_a_robot_team():
    assert isinstance(FakeTeam(2), RobotTeam)


def test_duration_model_is_a_base_plus_a_variant_constant():
    assert model_duration(act(variant="place")) == BASE_S + VARIANT_S["place"]
    assert model_duration(act(variant="pour")) == BASE_S + VARIANT_S["pour"]
    assert model_duration(act(variant="pour")) > model_duration(act(variant="place"))
    team = FakeTeam(1)
    assert team.estimate_cost("baxter", act(variant="pour")) == model_duration(act(variant="pour"))


def test_clock_jumps_to_the_earliest_end_and_reports_what_ended():
    team = FakeTeam(2, script={"A": Scripted(duration_s=2.0), "B": Scripted(duration_s=5.0, success=False)})
    team.begin("left", act("0.0", "A"))
    team.begin("right", act("0.1", "B"))
    assert team.busy("left") and team.busy("right")
    first = team.advance()
    assert team.now_s == 2.0 and [(f.robot, f.action.obj, f.outcome.success) for f in first] == [("left", "A", True)]
    assert not team.busy("left") and team.busy("right")
    second = team.advance()
    assert team.now_s == 5.0 and second[0].outcome.failure == "scripted_failure"
    assert (second[0].start_s, second[0].end_s) == (0.0, 5.0)
    assert team.advance() == []


def test_simultaneous_ends_come_back_together_in_robot_order():
    team = FakeTeam(2)
    team.begin("right", act("0.1", "B"))
    team.begin("left", act("0.0", "A"))
    assert [f.robot for f in team.advance()] == ["left", "right"]


def test_a_busy_or_unknown_robot_is_refused():
    team = FakeTeam(1)
    team.begin("baxter", act())
    with pytest.raises(ValueError, match="busy"):
        team.begin("baxter", act("0.1", "Tea"))
    with pytest.raises(ValueError, match="unknown robot"):
        team.estimate_cost("right", act())


def test_script_by_node_id_wins_over_instance_name_and_lists_are_per_attempt():
    team = FakeTeam(1, script={"Cup": Scripted(duration_s=9.0), "0.0": [Scripted(success=False), Scripted()]})
    team.begin("baxter", act("0.0", "Cup"))
    (first,) = team.advance()
    team.begin("baxter", act("0.0", "Cup"))
    (second,) = team.advance()
    assert (first.outcome.success, second.outcome.success) == (False, True)
    assert team.estimate_cost("baxter", act("0.7", "Cup")) == 9.0


def test_feasible_for_makes_other_robots_estimate_infeasible():
    team = FakeTeam(2, script={"Cup": Scripted(feasible_for=("right",), cost_s=1.5)})
    assert team.estimate_cost("left", act()) == INFEASIBLE
    assert team.estimate_cost("right", act()) == 1.5
    team.begin("left", act())  # the executor would not, but the world still says no
    (done,) = team.advance()
    assert not done.outcome.success and done.outcome.failure == "unreachable"


def _outcomes(policy: RandomPolicy, n: int = 40):
    team = FakeTeam(1, policy=policy)
    results = []
    for i in range(n):
        team.begin("baxter", act(f"0.{i}", f"O{i}"))
        (f,) = team.advance()
        results.append((f.outcome.success, f.end_s - f.start_s))
    return results


def test_random_policy_is_deterministic_per_seed():
    assert _outcomes(RandomPolicy(seed=3)) == _outcomes(RandomPolicy(seed=3))
    assert _outcomes(RandomPolicy(seed=3)) != _outcomes(RandomPolicy(seed=4))


def test_random_policy_respects_its_rates_and_duration_range():
    assert all(ok for ok, _ in _outcomes(RandomPolicy(failure_rate=0.0)))
    assert not any(ok for ok, _ in _outcomes(RandomPolicy(failure_rate=1.0)))
    mixed = [ok for ok, _ in _outcomes(RandomPolicy(seed=1, failure_rate=0.5), 200)]
    assert 50 < sum(mixed) < 150
    assert all(1.0 <= d <= 6.0 for _, d in _outcomes(RandomPolicy(seed=2)))
    team = FakeTeam(2, policy=RandomPolicy(infeasible_rate=1.0))
    assert team.estimate_cost("left", act()) == INFEASIBLE
