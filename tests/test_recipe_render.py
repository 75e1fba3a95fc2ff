"""``htask tree`` in every format: golden outputs for the shipped recipes, and the paper's notation."""

from __future__ import annotations

import json

import pytest

from htask.core.sourcefile import parse_yaml
from htask.recipes.compiler import compile_document
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.render import RENDERERS, render_infix, tree_to_dict
from htask.recipes.validate import check_document

SKILLS = ("tea", "sandwich", "coffee")


@pytest.mark.parametrize("fmt", sorted(RENDERERS))
@pytest.mark.parametrize("skill", SKILLS)
def test_tree_golden(cli, golden, skill, fmt):
    result = cli("tree", skill, "--format", fmt)
    assert result.code == 0, result.stderr
    assert result.stderr == ""
    golden(f"tree/{skill}.{fmt}", result.stdout)


def test_paper_notation_is_exact(cli):
    assert cli("tree", "tea", "--format", "infix").stdout == (
        "((PicknPlace Cup) THEN ((PicknPlace Tea) AND (PicknPlace Sugar)))\n")
    assert cli("tree", "sandwich", "--format", "infix").stdout == (
        "((PicknPlace Bread1) THEN ((PicknPlace Meat) OR (PicknPlace Lettuce)) THEN (PicknPlace Bread2))\n")


@pytest.mark.parametrize("skill", SKILLS)
def test_json_mirrors_the_tree(cli, skill):
    tree = load_builtin_recipes()[skill]
    document = json.loads(cli("tree", skill, "--json").stdout)
    assert document == tree_to_dict(tree)

    def ids(node):
        yield node["node_id"]
        for child in node["children"]:
            yield from ids(child)

    assert list(ids(document["root"])) == [n.node_id for n in tree.root.walk()]


@pytest.mark.parametrize("skill", SKILLS)
def test_dot_and_mermaid_have_every_node_and_edge(skill):
    tree = load_builtin_recipes()[skill]
    dot, mermaid = RENDERERS["dot"](tree), RENDERERS["mermaid"](tree)
    for node in tree.root.walk():
        assert f'"{node.node_id}" [label=' in dot
        for child in node.children:
            assert f'"{node.node_id}" -> "{child.node_id}";' in dot
            assert f"n{node.node_id.replace('.', '_')} --> n{child.node_id.replace('.', '_')}" in mermaid
    assert dot.count(" -> ") == sum(len(n.children) for n in tree.root.walk())


def test_single_child_composite_keeps_its_operator():
    text = """htask_format: 1
skill: toast
name: Make toast
objects: [{category: bread, instances: [Bread1]}]
replies: {accept: "Toast."}
task: {then: [{and: [{pick_and_place: {object: Bread1, to: plate}}]}]}
"""
    doc = parse_yaml(text, "toast.yaml")
    assert check_document(doc) == []
    assert render_infix(compile_document(doc)) == "(THEN (AND (PicknPlace Bread1)))\n"


def test_text_render_does_not_depend_on_terminal_width(cli, monkeypatch):
    narrow = cli("tree", "coffee").stdout
    monkeypatch.setenv("COLUMNS", "20")
    assert cli("tree", "coffee").stdout == narrow
