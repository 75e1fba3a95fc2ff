"""Property tests: random valid trees round-trip, and no input makes the validator crash."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from _tree_shapes import tree_shapes

from htask.core.sourcefile import SourceError, parse_yaml
from htask.recipes import registry as reg
from htask.recipes.compiler import compile_document
from htask.recipes.render import render_infix
from htask.recipes.validate import check_document

Shape = Any  # "leaf" or (kind, [Shape, ...])

shapes = tree_shapes(max_children=4, max_leaves=30)


def build(shape: Shape, names: list[str], draw_destination) -> dict[str, Any]:
    """The recipe node for ``shape``, giving each leaf the next fresh instance name."""
    if shape == "leaf":
        name = f"Item{len(names)}"
        destination, variant = draw_destination(names)
        names.append(name)
        body = {"object": name, "to": destination}
        if variant is not None:
            body["variant"] = variant
        return {"pick_and_place": body}
    kind, children = shape
    return {kind: [build(child, names, draw_destination) for child in children]}


def expected_infix(shape: Shape, names: iter) -> str:
    if shape == "leaf":
        return f"(PicknPlace {next(names)})"
    kind, children = shape
    parts = [expected_infix(child, names) for child in children]
    if len(parts) == 1:
        return f"({kind.upper()} {parts[0]})"
    return "(" + f" {kind.upper()} ".join(parts) + ")"


def parse_infix(text: str) -> Shape:
    """Read the paper's notation back into a shape (leaves become "leaf")."""
    tokens = re.findall(r"\(|\)|[A-Za-z0-9_]+", text)
    position = 0

    def group() -> Shape:
        nonlocal position
        assert tokens[position] == "("
        position += 1
        if tokens[position] == "PicknPlace":
            position += 3  # PicknPlace NAME )
            return "leaf"
        operator = None
        if tokens[position] in ("THEN", "AND", "OR"):
            operator = tokens[position]
            position += 1
        children = [group()]
        while tokens[position] != ")":
            assert operator in (None, tokens[position])
            operator = tokens[position]
            position += 1
            children.append(group())
        position += 1
        return (operator.lower(), children)

    shape = group()
    assert position == len(tokens)
    return shape


def depth(shape: Shape) -> int:
    return 1 if shape == "leaf" else 1 + max(depth(c) for c in shape[1])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(shape=shapes, data=st.data())
def test_random_valid_trees_round_trip(shape, data):
    def draw_destination(earlier: list[str]):
        choices = ["serving_area", "plate"] + earlier
        destination = data.draw(st.sampled_from(choices))
        variants = [None, "place"] + (["pour"] if destination in earlier else [])
        return destination, data.draw(st.sampled_from(variants))

    names: list[str] = []
    task = build(shape, names, draw_destination)
    document = {
        "htask_format": 1, "skill": "generated", "name": "Generated",
        "objects": [{"category": "thing", "instances": names}],
        "replies": {"accept": "I'll do {name}."}, "task": task,
    }
    doc = parse_yaml(yaml.safe_dump(document, sort_keys=False), "gen.yaml")
    problems = check_document(doc)
    if depth(shape) > reg.MAX_DEPTH:
        assert problems
        return
    assert problems == []
    tree = compile_document(doc)
    nodes = list(tree.root.walk())
    assert len(nodes) == len(names) + sum(1 for _ in _composites(shape))
    assert [leaf.action.obj for leaf in tree.root.leaves()] == names
    for node in nodes:
        assert [c.node_id for c in node.children] == [f"{node.node_id}.{i}" for i in range(len(node.children))]
    infix = render_infix(tree).strip()
    assert infix == expected_infix(shape, iter(names))
    assert parse_infix(infix) == _normal(shape)


def _composites(shape: Shape):
    if shape != "leaf":
        yield shape
        for child in shape[1]:
            yield from _composites(child)


def _normal(shape: Shape) -> Shape:
    return shape if shape == "leaf" else (shape[0], [_normal(c) for c in shape[1]])


KEYS = ["htask_format", "skill", "name", "objects", "replies", "task", "then", "and", "or", "pick_and_place",
        "object", "to", "variant", "category", "instances", "accept", "Cup", "thn"]
values = st.recursive(
    st.none() | st.booleans() | st.integers(-3, 3) | st.sampled_from(["Cup", "pour", "plate", "{x}", "", "{"]),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.sampled_from(KEYS), inner, max_size=5),
    max_leaves=25,
)


@settings(max_examples=150, deadline=None)
@given(data=st.dictionaries(st.sampled_from(KEYS), values, max_size=7))
def test_validator_never_crashes_and_accepts_only_what_compiles(data):
    text = yaml.safe_dump(data, sort_keys=False)
    try:
        doc = parse_yaml(text, "fuzz.yaml")
    except SourceError:
        return
    line_count = text.count("\n") + 1
    problems = check_document(doc)
    for problem in problems:
        assert 1 <= problem.position.line <= line_count
        assert "\n" not in problem.message
    if not problems:  # whatever the validator accepts, the compiler can build
        assert compile_document(doc).skill == data["skill"]


def _paths(value: Any, prefix: tuple = ()):
    yield prefix
    if isinstance(value, dict):
        for key, child in value.items():
            yield from _paths(child, prefix + (key,))
    elif isinstance(value, list):
        for index, child in enumerate(value):
            yield from _paths(child, prefix + (index,))


def _replace(value: Any, path: tuple, new: Any) -> Any:
    if not path:
        return new
    copy = dict(value) if isinstance(value, dict) else list(value)
    copy[path[0]] = _replace(copy[path[0]], path[1:], new)
    return copy


COFFEE = yaml.safe_load((Path(__file__).resolve().parents[1] / "recipes" / "coffee.yaml").read_text(encoding="utf-8"))


@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_mutated_recipes_are_either_reported_or_compile(data):
    path = data.draw(st.sampled_from(list(_paths(COFFEE))))
    mutated = _replace(COFFEE, path, data.draw(values))
    doc = parse_yaml(yaml.safe_dump(mutated, sort_keys=False), "mutant.yaml")
    problems = check_document(doc)
    if not problems:
        tree = compile_document(doc)
        assert all(leaf.action.obj in {n for o in tree.objects for n in o.instances} for leaf in tree.root.leaves())
