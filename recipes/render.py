"""Ways of showing a skill tree: pure functions from :class:`SkillTree` to text.

No renderer prints, reads the terminal width or depends on anything but the
tree, so ``htask tree`` output is byte-for-byte stable and golden-testable.
``infix`` is the paper's notation, e.g.
``((PicknPlace Cup) THEN ((PicknPlace Tea) AND (PicknPlace Sugar)))``.
"""

from __future__ import annotations

import json
from typing import Any, Callable

from htask.recipes.registry import PATTERNS, ValueType, matches
from htask.recipes.tree import SkillTree, TaskNode


def action_phrase(node: TaskNode) -> str:
    """What a leaf does, in words: 'place at serving_area', 'pour into Cup'."""
    action = node.action
    assert action is not None
    if action.variant == "pour":
        return f"pour into {action.destination}"
    if matches(PATTERNS[ValueType.INSTANCE], action.destination):
        return f"{action.variant} on {action.destination}"
    return f"{action.variant} at {action.destination}"


def infix(node: TaskNode) -> str:
    """The paper's notation for ``node``: leaves ``(PicknPlace X)``, composites ``(a OP b OP c)``.

    A composite with a single child has no operator to show between children, so
    it is written with the operator in front: ``(THEN (PicknPlace X))``.
    """
    if node.is_leaf:
        return f"({node.label})"
    parts = [infix(child) for child in node.children]
    if len(parts) == 1:
        return f"({node.label} {parts[0]})"
    return "(" + f" {node.label} ".join(parts) + ")"


def render_infix(tree: SkillTree) -> str:
    return infix(tree.root) + "\n"


def render_text(tree: SkillTree) -> str:
    """An indented tree with node ids, drawn with box characters."""
    lines = [f"{tree.skill}: {tree.name}"]

    def visit(node: TaskNode, prefix: str, last: bool) -> None:
        what = f"{node.label}: {action_phrase(node)}" if node.is_leaf else node.label
        lines.append(f"{prefix}{'└── ' if last else '├── '}{node.node_id} {what}")
        inner = prefix + ("    " if last else "│   ")
        for index, child in enumerate(node.children):
            visit(child, inner, index == len(node.children) - 1)

    visit(tree.root, "", True)
    return "\n".join(lines) + "\n"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def render_dot(tree: SkillTree) -> str:
    """Graphviz: composites are boxes, actions are rounded boxes; edges in child order."""
    lines = [f"digraph {_quote(tree.skill)} {{", "  rankdir=TB;", '  node [fontname="Helvetica"];',
             f"  label={_quote(tree.name)};", "  labelloc=t;"]
    for node in tree.root.walk():
        if node.is_leaf:
            label = f"{node.label}\\n{action_phrase(node)}"
            lines.append(f'  {_quote(node.node_id)} [label="{label}", shape=box, style=rounded];')
        else:
            lines.append(f"  {_quote(node.node_id)} [label={_quote(node.label)}, shape=box];")
    for node in tree.root.walk():
        for child in node.children:
            lines.append(f"  {_quote(node.node_id)} -> {_quote(child.node_id)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _mermaid_id(node: TaskNode) -> str:
    return "n" + node.node_id.replace(".", "_")


def render_mermaid(tree: SkillTree) -> str:
    """A Mermaid flowchart: composites as rectangles, actions as stadiums."""
    lines = ["flowchart TD"]
    for node in tree.root.walk():
        if node.is_leaf:
            lines.append(f'  {_mermaid_id(node)}(["{node.label}<br/>{action_phrase(node)}"])')
        else:
            lines.append(f'  {_mermaid_id(node)}["{node.label}"]')
    for node in tree.root.walk():
        for child in node.children:
            lines.append(f"  {_mermaid_id(node)} --> {_mermaid_id(child)}")
    return "\n".join(lines) + "\n"


def node_to_dict(node: TaskNode) -> dict[str, Any]:
    """A node as plain data: id, kind, label, the action's fields for leaves, children."""
    result: dict[str, Any] = {"node_id": node.node_id, "kind": node.kind.value, "label": node.label}
    if node.action is not None:
        result.update(object=node.action.obj, category=node.action.category,
                      to=node.action.destination, variant=node.action.variant)
    result["children"] = [node_to_dict(child) for child in node.children]
    return result


def tree_to_dict(tree: SkillTree) -> dict[str, Any]:
    return {
        "skill": tree.skill,
        "name": tree.name,
        "description": tree.description,
        "objects": [{"category": o.category, "instances": list(o.instances)} for o in tree.objects],
        "root": node_to_dict(tree.root),
    }


def render_json(tree: SkillTree) -> str:
    return json.dumps(tree_to_dict(tree), indent=2, ensure_ascii=False) + "\n"


RENDERERS: dict[str, Callable[[SkillTree], str]] = {
    "text": render_text,
    "infix": render_infix,
    "dot": render_dot,
    "mermaid": render_mermaid,
    "json": render_json,
}
"""Format name -> renderer; ``htask tree --format`` offers exactly these."""
