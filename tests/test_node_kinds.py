"""A new node kind is one registration (issue 12, part 3).

``two_of`` - run every child at once, done when two succeeded - is registered
here, in the test module only: the validator, the compiler, the JSON Schema and
the executor take it from the registry with no edit anywhere else.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from htask.recipes import registry as reg
from htask.recipes.behaviours import Gathered
from htask.recipes.loader import load_recipe, read_recipe
from htask.recipes.schema_gen import build_schema
from htask.recipes.spreading import Executor, RobotCopy, Spreader
from htask.recipes.tree import NodeKind
from htask.robot.fake import FakeTeam, Scripted

NEEDED = 2


def gather_two_of(sp: Spreader, copy: RobotCopy, i: int, time: float, cycle: int, out: list) -> Gathered:
    kids = sp.flat.children[i]
    done = sum(1 for c in kids if copy.done[c])
    failed = sum(1 for c in kids if copy.failed[c])
    if done >= NEEDED:
        return True, False, 0.0
    if len(kids) - failed < NEEDED:
        return False, True, 0.0
    return False, False, max(copy.potential[c] for c in kids if not (copy.done[c] or copy.failed[c]))


def spread_two_of(sp: Spreader, copy: RobotCopy, i: int, level: list[float]) -> None:
    for c in sp.flat.children[i]:
        if not (copy.done[c] or copy.failed[c] or sp.inhibited(copy, c)):
            level[c] = level[i]


TWO_OF = reg.CompositeType(NodeKind("two_of"), 2, "Run all children at once; done when two succeeded.",
                           gather_two_of, spread_two_of, needs=NEEDED)

RECIPE = """\
htask_format: 1
skill: snack
name: Bring two snacks
objects:
  - category: apple
    instances: [Apple]
  - category: pear
    instances: [Pear]
  - category: plum
    instances: [Plum]
replies:
  accept: "I'll bring you two snacks."
task:
  then:
    - two_of:
        - pick_and_place: {object: Apple, to: serving_area}
        - pick_and_place: {object: Pear, to: serving_area}
        - pick_and_place: {object: Plum, to: serving_area}
"""


@pytest.fixture
def two_of(tmp_path: Path):
    reg.register(TWO_OF)
    path = tmp_path / "snack.yaml"
    path.write_text(RECIPE, encoding="utf-8")
    try:
        yield path
    finally:
        reg.unregister("two_of")


def test_an_unregistered_kind_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "snack.yaml"
    path.write_text(RECIPE, encoding="utf-8")
    tree, problems = read_recipe(path)
    assert tree is None and any("unknown node kind 'two_of'" in p.message for p in problems)


def test_a_registered_kind_validates_compiles_and_runs(two_of: Path) -> None:
    tree = load_recipe(two_of)
    assert tree.root.children[0].kind is NodeKind("two_of")
    assert "two_of" in build_schema()["$defs"]
    events: list = []
    result = Executor(tree, FakeTeam(1)).run(events.append)
    assert result.success
    assert [a.obj for a in result.report.actions] == ["Apple", "Pear"]  # two are enough: Plum never starts


def test_its_needs_rule_survives_one_failure_and_not_two(two_of: Path) -> None:
    tree = load_recipe(two_of)
    one = Executor(tree, FakeTeam(2, script={"Apple": Scripted(success=False)})).run()
    assert one.success and {a.obj for a in one.report.actions if a.success} == {"Pear", "Plum"}
    two = Executor(tree, FakeTeam(2, script={"Apple": Scripted(success=False),
                                             "Pear": Scripted(success=False)})).run()
    assert not two.success


def test_its_validation_rules_come_from_the_registry(two_of: Path) -> None:
    two_of.write_text(RECIPE.replace("        - pick_and_place: {object: Pear, to: serving_area}\n"
                                     "        - pick_and_place: {object: Plum, to: serving_area}\n", ""),
                      encoding="utf-8")
    _, problems = read_recipe(two_of)
    assert any("'two_of' needs at least 2 children, got 1" in p.message for p in problems)
