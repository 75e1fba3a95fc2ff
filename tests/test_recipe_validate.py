"""Validation and compilation of recipes, the built-in set, and looking recipes up."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from htask.core.errors import InvalidInput
from htask.core.sourcefile import MAX_FILE_BYTES, parse_yaml
from htask.recipes.loader import (builtin_recipe_paths, find_recipe, load_builtin_recipes, load_recipe,
                                  load_recipes, validate_recipe_file)
from htask.recipes.tree import NodeKind
from htask.recipes.validate import check_document
from htask.recipes.team import PickAndPlace

HEAD = """htask_format: 1
skill: toast
name: Make toast
objects:
  - {category: bread, instances: [Bread1, Bread2]}
  - {category: jam, instances: [Jam]}
replies: {accept: "Toast for {feeling} people."}
"""


def problems(task: str, head: str = HEAD) -> list[str]:
    return [d.message for d in check_document(parse_yaml(head + task, "t.yaml"))]


def test_builtin_recipes_are_the_three_skills():
    assert [p.name for p in builtin_recipe_paths()] == ["coffee.yaml", "sandwich.yaml", "tea.yaml"]
    assert sorted(load_builtin_recipes()) == ["coffee", "sandwich", "tea"]
    for path in builtin_recipe_paths():
        assert validate_recipe_file(path) == []


def test_tea_compiles_to_the_papers_tree():
    tea = load_builtin_recipes()["tea"]
    root = tea.root
    assert (root.node_id, root.kind) == ("0", NodeKind.THEN)
    cup, both = root.children
    assert cup.action == PickAndPlace("0.0", "Cup", "cup", "serving_area", "place")
    assert both.kind is NodeKind.AND and [c.node_id for c in both.children] == ["0.1.0", "0.1.1"]
    assert [c.action.obj for c in both.children] == ["Tea", "Sugar"]
    assert {c.action.variant for c in both.children} == {"pour"}
    assert tea.category_of("Sugar") == "sugar" and tea.replies["accept"].startswith("I'll")


def test_sandwich_keeps_a_category_without_instances():
    sandwich = load_builtin_recipes()["sandwich"]
    assert ("cheese", ()) in [(o.category, o.instances) for o in sandwich.objects]
    assert [n.label for n in sandwich.root.walk()] == [
        "THEN", "PicknPlace Bread1", "OR", "PicknPlace Meat", "PicknPlace Lettuce", "PicknPlace Bread2"]


def test_variant_defaults_to_place_and_or_alternatives_may_move_the_same_instance():
    task = """task:
  then:
    - or:
        - pick_and_place: {object: Bread1, to: plate}
        - pick_and_place: {object: Bread1, to: serving_area}
    - pick_and_place: {object: Jam, to: Bread1, variant: pour}
"""
    assert problems(task) == []


def test_every_problem_is_reported_at_once():
    task = """task:
  then:
    - thn: []
    - pick_and_place: {object: Toast, to: plate, variant: drop}
    - or: [{pick_and_place: {object: Jam, to: Bread1}}]
    - and: []
"""
    found = problems(task, HEAD.replace("{feeling}", "{mood}"))
    assert len(found) == 6, found
    assert any("unknown placeholder '{mood}'" in m for m in found)


def test_a_billion_laughs_file_fails_at_once_with_one_line(tmp_path):
    levels = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    levels += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 30)]
    path = tmp_path / "bomb.yaml"
    path.write_text("\n".join(levels) + "\n", encoding="utf-8")
    found = validate_recipe_file(path)  # 10**30 strings if expanded: this only returns because nothing is
    assert [str(d) for d in found] == [f"{path}:1:5: error: YAML anchors ('&name') are not allowed in htask files"]


def test_oversized_and_missing_files_are_problems_not_crashes(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text("# " + "x" * MAX_FILE_BYTES + "\n", encoding="utf-8")
    assert [d.message for d in validate_recipe_file(big)] == [f"file is larger than {MAX_FILE_BYTES} bytes"]
    [missing] = validate_recipe_file(tmp_path / "absent.yaml")
    assert "cannot read file" in missing.message and missing.position.line == 1


def test_load_recipe_raises_invalid_input_with_every_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(HEAD + "task: {and: [], or: []}\n", encoding="utf-8")
    with pytest.raises(InvalidInput) as info:
        load_recipe(path)
    assert len(info.value.diagnostics) == 3
    assert all(line.startswith(f"{path}:8:") for line in info.value.diagnostics)


def test_duplicate_skill_ids_in_one_set_are_an_error(tmp_path):
    copy = tmp_path / "my-tea.yaml"
    shutil.copy(builtin_recipe_paths()[2], copy)
    with pytest.raises(InvalidInput) as info:
        load_recipes(builtin_recipe_paths() + [copy])
    [line] = info.value.diagnostics
    assert line.startswith(f"{copy}:3:8: error: duplicate skill id 'tea' (also in ")


def test_find_recipe_by_id_or_path(tmp_path):
    assert find_recipe("sandwich").skill == "sandwich"
    copy = tmp_path / "mine.yaml"
    copy.write_text(builtin_recipe_paths()[0].read_text(encoding="utf-8").replace("skill: coffee", "skill: latte"),
                    encoding="utf-8")
    assert find_recipe(str(copy)).skill == "latte"
    with pytest.raises(InvalidInput, match=r"did you mean 'coffee'\?"):
        find_recipe("cofee")
    with pytest.raises(InvalidInput):
        find_recipe(str(Path(tmp_path) / "nope.yaml"))
