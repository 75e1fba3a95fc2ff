"""The compiled form of a recipe: an immutable tree of THEN / AND / OR over actions.

This is the data the whole system shares: the recipe compiler produces it, the
renderers display it, the activation-spreading executor runs it.  It holds no
execution state; per-robot state lives in the executor (one copy per robot).

Node ids are the path of child indexes from the root, ``"0"`` for the root,
``"0.1"`` for its second child, ``"0.1.0"`` for that node's first child.  They
are stable for a given recipe file, so traces and golden outputs can name nodes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, Iterator

from htask.recipes.team import PickAndPlace


class NodeKind(str):
    """A node kind's name (``then``, ``or``, ``pick_and_place``).

    What a kind *means* - how it spreads and gathers, how many children it
    needs, how it is validated - is its entry in :mod:`htask.recipes.registry`,
    so a new kind is one registration there and no edit here.  Names are
    interned: ``NodeKind("or") is NodeKind.OR``.
    """

    _interned: ClassVar[dict[str, "NodeKind"]] = {}
    THEN: ClassVar["NodeKind"]
    AND: ClassVar["NodeKind"]
    OR: ClassVar["NodeKind"]
    ACTION: ClassVar["NodeKind"]

    def __new__(cls, name: str) -> "NodeKind":
        kind = cls._interned.get(name)
        if kind is None:
            kind = cls._interned[name] = super().__new__(cls, name)
        return kind

    @property
    def value(self) -> str:
        return str.__str__(self)

    @property
    def name(self) -> str:
        """The paper's label of a composite: ``THEN``, ``AND``, ``OR``."""
        return self.value.upper() if self is not NodeKind.ACTION else "ACTION"

    def __repr__(self) -> str:
        return f"NodeKind({self.value!r})"


NodeKind.THEN = NodeKind("then")  # children strictly in order
NodeKind.AND = NodeKind("and")  # all children, any order, concurrently when robots are free
NodeKind.OR = NodeKind("or")  # exactly one child: the one with the highest potential; fall back on failure
NodeKind.ACTION = NodeKind("pick_and_place")  # a leaf


@dataclass(frozen=True)
class TaskNode:
    node_id: str
    kind: NodeKind
    children: tuple["TaskNode", ...] = ()
    action: PickAndPlace | None = None

    @property
    def is_leaf(self) -> bool:
        return self.kind is NodeKind.ACTION

    @property
    def label(self) -> str:
        """The paper's name for the node: ``PicknPlace Cup``, ``THEN``, ``AND``, ``OR``."""
        if self.action is not None:
            return f"PicknPlace {self.action.obj}"
        return self.kind.name

    def walk(self) -> Iterator["TaskNode"]:
        """This node and every descendant, depth first, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()

    def leaves(self) -> list["TaskNode"]:
        return [n for n in self.walk() if n.is_leaf]


@dataclass(frozen=True)
class ObjectUse:
    """A category of object a skill uses, and the instance names the recipe gives it."""

    category: str
    instances: tuple[str, ...]


@dataclass(frozen=True)
class SkillTree:
    """A compiled recipe: what the skill is, which objects it uses, and its task tree."""

    skill: str
    name: str
    description: str
    objects: tuple[ObjectUse, ...]
    replies: dict[str, str]
    root: TaskNode
    source: str = "<memory>"
    verbs: tuple[str, ...] = ()  # verbs a request for the skill may use ("make", "brew"); see the recipe format
    extra: dict[str, object] = field(default_factory=dict)

    @property
    def categories(self) -> list[str]:
        return [o.category for o in self.objects]

    def category_of(self, instance: str) -> str | None:
        for use in self.objects:
            if instance in use.instances:
                return use.category
        return None

    def node(self, node_id: str) -> TaskNode:
        for n in self.root.walk():
            if n.node_id == node_id:
                return n
        raise KeyError(node_id)
