"""Task trees built in code rather than from recipe files: for tests and benchmarks.

A *spec* is a nested tuple: ``("then", "Cup", ("and", "Tea", "Sugar"))``; a
string is a pick-and-place leaf of that object.  :func:`random_tree` grows
trees of an exact node count, so the spreading benchmark can measure 1,000 and
10,000 node trees without any recipe file that large.
"""

from __future__ import annotations

import random
from typing import Union

from htask.recipes import registry as reg
from htask.recipes.tree import NodeKind, ObjectUse, SkillTree, TaskNode
from htask.recipes.team import PickAndPlace

Spec = Union[str, tuple]

def node_from_spec(spec: Spec, node_id: str = "0") -> TaskNode:
    if isinstance(spec, str):
        obj, _, variant = spec.partition(":")
        action = PickAndPlace(node_id, obj, obj.lower(), "serving_area", variant or "place")
        return TaskNode(node_id, NodeKind.ACTION, action=action)
    kind, *children = spec
    return TaskNode(
        node_id,
        reg.COMPOSITE_BY_KIND[kind].kind,
        tuple(node_from_spec(child, f"{node_id}.{k}") for k, child in enumerate(children)),
    )


def tree_from_spec(spec: Spec, skill: str = "test") -> SkillTree:
    """A SkillTree whose leaves move the named objects; ``"Tea:pour"`` picks the variant."""
    root = node_from_spec(spec)
    objects = tuple(ObjectUse(leaf.action.category, (leaf.action.obj,)) for leaf in root.leaves() if leaf.action)
    return SkillTree(skill, skill, f"synthetic tree {skill}", objects, {}, root)


def random_spec(size: int, rng: random.Random, max_children: int = 5) -> Spec:
    """A random spec of exactly ``size`` nodes; leaves are named ``O0``, ``O1``..."""
    counter = [0]

    def grow(n: int) -> Spec:
        if n == 1:
            counter[0] += 1
            return f"O{counter[0] - 1}"
        # An inner node plus children sharing n - 1 nodes; OR needs two children.
        rest = n - 1
        if rest == 1:
            return ("then", grow(1))
        k = rng.randint(2, min(max_children, rest))
        cuts = sorted(rng.sample(range(1, rest), k - 1))
        sizes = [b - a for a, b in zip([0, *cuts], [*cuts, rest])]
        kind = rng.choice(("then", "and", "or"))
        return (kind, *(grow(s) for s in sizes))

    return grow(size)


def random_tree(size: int, seed: int = 0, max_children: int = 5) -> SkillTree:
    return tree_from_spec(random_spec(size, random.Random(seed), max_children), skill=f"random{size}")
