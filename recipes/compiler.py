"""Turn a recipe document that passed validation into a :class:`SkillTree`.

Compilation never reports problems: :mod:`htask.recipes.validate` has already
checked everything, so this module only maps shapes, reading defaults and kinds
from :mod:`htask.recipes.registry`.  Node ids are child-index paths ("0",
"0.1", "0.1.0"), so they stay stable while the file does.
"""

from __future__ import annotations

from typing import Any

from htask.core.sourcefile import SourceDocument
from htask.recipes import registry as reg
from htask.recipes.tree import NodeKind, ObjectUse, SkillTree, TaskNode
from htask.recipes.team import PickAndPlace

ROOT_ID = "0"


def compile_node(value: dict[str, Any], node_id: str, category_of: dict[str, str]) -> TaskNode:
    """Compile one validated node (a one-key mapping) and its subtree."""
    (kind, body), = value.items()
    if kind in reg.COMPOSITE_BY_KIND:
        children = tuple(
            compile_node(child, f"{node_id}.{index}", category_of) for index, child in enumerate(body)
        )
        return TaskNode(node_id, NodeKind(kind), children)
    spec = reg.ACTION_BY_KIND[kind]
    action = PickAndPlace(
        node_id=node_id,
        obj=body["object"],
        category=category_of[body["object"]],
        destination=body["to"],
        variant=body.get("variant", spec.default_variant),
    )
    return TaskNode(node_id, spec.kind, action=action)


def compile_document(doc: SourceDocument) -> SkillTree:
    """Build the skill tree of a document for which ``check_document`` found no problems."""
    data = doc.data
    objects = tuple(
        ObjectUse(entry["category"], tuple(entry.get("instances", ()))) for entry in data["objects"]
    )
    category_of = {name: use.category for use in objects for name in use.instances}
    return SkillTree(
        skill=data["skill"],
        name=data["name"],
        description=data.get("description", ""),
        objects=objects,
        replies=dict(data["replies"]),
        verbs=tuple(data.get("verbs", ())),
        root=compile_node(data["task"], ROOT_ID, category_of),
        source=doc.path,
    )
