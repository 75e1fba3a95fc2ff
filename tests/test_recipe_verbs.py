"""The recipes' optional ``verbs`` field: which verbs a request for the skill may use (issue 11)."""

from __future__ import annotations

from htask.core.sourcefile import parse_yaml
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.validate import check_document

RECIPE = """htask_format: 1
skill: toast
name: Make toast
objects:
  - {category: bread, instances: [Bread1]}
replies: {accept: "Toast."}
task: {pick_and_place: {object: Bread1, to: serving_area}}
"""


def problems(extra: str) -> list[str]:
    return [d.message for d in check_document(parse_yaml(RECIPE + extra, "t.yaml"))]


def test_verbs_are_optional_and_compiled() -> None:
    assert problems("") == []
    assert problems("verbs: [make, toast]\n") == []
    recipes = load_builtin_recipes()
    assert "brew" in recipes["tea"].verbs and "make" in recipes["sandwich"].verbs


def test_bad_verbs_are_reported() -> None:
    assert any("list of verbs" in p for p in problems("verbs: make\n"))
    assert any("lowercase English verb" in p for p in problems("verbs: [Make]\n"))
    assert any("listed twice" in p for p in problems("verbs: [make, make]\n"))
