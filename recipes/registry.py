"""The one registry of what a recipe file may contain, and what each node kind means.

Every rule about the *shape* of a recipe lives here as data: the top-level keys,
the reply templates and their placeholders, the node kinds (``then``, ``and``,
``or``) and the action kinds (``pick_and_place``) with their fields and
variants.  Each node kind also carries its *meaning*: its gather and spread
behaviours (:mod:`htask.recipes.behaviours`), how many children must succeed
(``needs``: all, or a count), whether its children are alternatives and whether
it commits to one, and its validation rules.  The validator
(:mod:`htask.recipes.validate`), the compiler (:mod:`htask.recipes.compiler`),
the JSON Schema generator (:mod:`htask.recipes.schema_gen`), the executor
(:mod:`htask.recipes.spreading`) and the physics precheck all read these
tables, so adding a node kind is one :func:`register` call and they stay in
agreement (tests/test_node_kinds.py registers one in a test module and runs it).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from htask.recipes import behaviours as bh
from htask.recipes.tree import NodeKind

FORMAT_VERSION = 1
MAX_DEPTH = 24
"""Deepest task tree accepted (the root is depth 1).

Chosen below what :mod:`htask.core.sourcefile` can represent (64 nested YAML
levels, two per tree level), so a too-deep tree gets this validator's message
instead of a generic nesting error.  No real skill comes close.
"""


class ValueType(str, Enum):
    """The kinds of scalar and compound values a recipe field can hold."""

    FORMAT = "format"  # the integer FORMAT_VERSION
    SKILL_ID = "skill_id"  # lowercase identifier: tea, sandwich
    TEXT = "text"  # a non-empty string
    CATEGORY = "category"  # lowercase identifier: bread, cup
    INSTANCE = "instance"  # a declared instance name: Cup, Bread1
    INSTANCE_LIST = "instance_list"  # list of instance names (may be empty)
    DESTINATION = "destination"  # a place name (serving_area) or a declared instance
    VARIANT = "variant"  # one of an action's variants
    OBJECTS = "objects"  # the list of object uses
    REPLIES = "replies"  # mapping of reply template name to text
    VERB_LIST = "verb_list"  # list of lowercase English verbs (base forms)
    NODE = "node"  # a task-tree node


PATTERNS: dict[ValueType, str] = {
    ValueType.SKILL_ID: "[a-z][a-z0-9_]*",
    ValueType.CATEGORY: "[a-z][a-z0-9_]*",
    ValueType.INSTANCE: "[A-Z][A-Za-z0-9_]*",
    ValueType.VERB_LIST: "[a-z]+",
}
"""Spelling rules (unanchored; the schema anchors them).  Instances start with a
capital, places and categories do not, so ``to: Cupp`` is caught as an
undeclared instance rather than silently read as a place."""

PLACE_PATTERN = "[a-z][a-z0-9_]*"

SPELLING_HINTS: dict[ValueType, str] = {
    ValueType.SKILL_ID: "a lowercase identifier such as 'tea' or 'make_toast'",
    ValueType.CATEGORY: "a lowercase identifier such as 'bread' or 'ice_cream'",
    ValueType.INSTANCE: "an identifier starting with a capital letter, such as 'Cup' or 'Bread1'",
    ValueType.VERB_LIST: "a lowercase English verb in its base form, such as 'make' or 'brew'",
}


def matches(pattern: str, value: str) -> bool:
    """Whether ``value`` is spelt as ``pattern`` demands (whole string)."""
    return re.fullmatch(pattern, value) is not None


@dataclass(frozen=True)
class FieldSpec:
    """One key of a mapping: its value type, whether it must be there, what it means."""

    name: str
    type: ValueType
    required: bool
    description: str
    default: object = None


@dataclass(frozen=True)
class Variant:
    """A way of doing an action; ``instance_destination`` means ``to`` must be an object."""

    name: str
    description: str
    instance_destination: bool = False


@dataclass(frozen=True)
class CompositeType:
    """A node whose value is a list of child nodes, and what it does with them.

    ``needs`` is how many children must succeed (None: all of them); a node
    that needs fewer than all survives a child's failure.  ``alternatives``:
    only some children run, so the same instance may be moved in several (the
    validator allows it).  ``commits``: when a robot claims a leaf below it,
    the node commits to the child holding it (an OR's choice, a team fact).
    """

    kind: NodeKind
    min_children: int
    description: str
    gather: bh.Gather
    spread: bh.Spread
    needs: int | None = None
    alternatives: bool = False
    commits: bool = False

    def required(self, children: int) -> int:
        """How many of ``children`` must succeed."""
        return children if self.needs is None else min(self.needs, children)

    @property
    def child_noun(self) -> str:
        """What the validator calls its children."""
        return "alternatives" if self.alternatives else "child" if self.min_children == 1 else "children"


@dataclass(frozen=True)
class ActionType:
    """A leaf node whose value is a mapping of fields."""

    kind: NodeKind
    description: str
    fields: tuple[FieldSpec, ...]
    variants: tuple[Variant, ...]
    default_variant: str
    gather: bh.Gather = bh.gather_leaf
    spread: bh.Spread = bh.spread_leaf
    needs: int | None = None
    alternatives: bool = False
    commits: bool = False

    def field(self, name: str) -> FieldSpec:
        return next(f for f in self.fields if f.name == name)

    def variant(self, name: str) -> Variant | None:
        return next((v for v in self.variants if v.name == name), None)


@dataclass(frozen=True)
class ReplyTemplate:
    name: str
    required: bool
    description: str


DOCUMENT_FIELDS: tuple[FieldSpec, ...] = (
    FieldSpec("htask_format", ValueType.FORMAT, True, f"Version of the recipe format; always {FORMAT_VERSION}."),
    FieldSpec("skill", ValueType.SKILL_ID, True, "The skill's id, unique among all recipes (e.g. 'tea')."),
    FieldSpec("name", ValueType.TEXT, True, "A human name for the skill (e.g. 'Make tea')."),
    FieldSpec("description", ValueType.TEXT, False, "What the skill does, in a sentence.", ""),
    FieldSpec("objects", ValueType.OBJECTS, True, "The object categories the skill uses and their instance names."),
    FieldSpec("replies", ValueType.REPLIES, True, "What the robot says when it takes on, finishes or fails the skill."),
    FieldSpec("verbs", ValueType.VERB_LIST, False,
              "The verbs a request for this skill may use (e.g. [make, brew]): a request whose verb no skill lists "
              "is declined.", ()),
    FieldSpec("task", ValueType.NODE, True, "The task tree: one node."),
)

OBJECT_FIELDS: tuple[FieldSpec, ...] = (
    FieldSpec("category", ValueType.CATEGORY, True, "The kind of item, as the semantic memory names it (e.g. 'bread')."),
    FieldSpec("instances", ValueType.INSTANCE_LIST, False,
              "Names of the concrete items the tree moves (e.g. [Bread1, Bread2]); may be empty.", ()),
)

REPLY_TEMPLATES: tuple[ReplyTemplate, ...] = (
    ReplyTemplate("accept", True, "Said when the robot takes the skill on."),
    ReplyTemplate("accept_feeling", False, "Said instead of 'accept' when the utterance named a feeling."),
    ReplyTemplate("done", False, "Said when the skill completed."),
    ReplyTemplate("failed", False, "Said when the skill could not be completed."),
    ReplyTemplate("ask", False, "Asked when the robot is unsure this skill is wanted."),
)

PLACEHOLDERS: dict[str, str] = {
    "feeling": "the feeling word the person used (e.g. 'thirsty')",
    "skill": "the skill id",
    "name": "the skill's human name",
    "object": "the object that decided the skill",
}

BUILTIN_COMPOSITES: tuple[CompositeType, ...] = (
    CompositeType(NodeKind.THEN, 1, "Run the children strictly in order.", bh.gather_then, bh.spread_then),
    CompositeType(NodeKind.AND, 1, "Run all children, in any order, several at once when robots are free.",
                  bh.gather_and, bh.spread_and),
    CompositeType(NodeKind.OR, 2, "Complete exactly one child: the most promising, falling back on failure.",
                  bh.gather_or, bh.spread_or, needs=1, alternatives=True, commits=True),
)

ACTIONS: tuple[ActionType, ...] = (
    ActionType(
        NodeKind.ACTION,
        "Pick an object up and put it somewhere.",
        fields=(
            FieldSpec("object", ValueType.INSTANCE, True, "The instance to move; declared under 'objects'."),
            FieldSpec("to", ValueType.DESTINATION, True,
                      "A place in the scene (lowercase, e.g. 'serving_area') or a declared instance to put it on or pour into."),
            FieldSpec("variant", ValueType.VARIANT, False, "How to move it.", "place"),
        ),
        variants=(
            Variant("place", "Set the object down at the destination."),
            Variant("pour", "Tip the object's contents into the destination instance.", instance_destination=True),
        ),
        default_variant="place",
    ),
)

COMPOSITE_BY_KIND: dict[str, CompositeType] = {c.kind.value: c for c in BUILTIN_COMPOSITES}
"""Every composite kind, built-in and registered (:func:`register`), by name."""
ACTION_BY_KIND: dict[str, ActionType] = {a.kind.value: a for a in ACTIONS}
REPLY_BY_NAME: dict[str, ReplyTemplate] = {r.name: r for r in REPLY_TEMPLATES}

NodeType = CompositeType | ActionType


def composites() -> tuple[CompositeType, ...]:
    """The composite kinds in registration order (built-ins first)."""
    return tuple(COMPOSITE_BY_KIND.values())


def node_kinds() -> tuple[str, ...]:
    """Every node kind's name: composites, then actions."""
    return tuple(COMPOSITE_BY_KIND) + tuple(ACTION_BY_KIND)


def node_type(kind: str) -> NodeType:
    """The registry entry of ``kind`` (a composite or an action)."""
    return COMPOSITE_BY_KIND.get(kind) or ACTION_BY_KIND[kind]


def register(spec: CompositeType) -> None:
    """Add a composite node kind: recipes may use it, the executor runs it."""
    if spec.kind.value in COMPOSITE_BY_KIND or spec.kind.value in ACTION_BY_KIND:
        raise ValueError(f"node kind {spec.kind.value!r} is registered already")
    COMPOSITE_BY_KIND[spec.kind.value] = spec


def unregister(kind: str) -> None:
    """Remove a composite kind :func:`register` added (the built-ins stay)."""
    if any(c.kind.value == kind for c in BUILTIN_COMPOSITES):
        raise ValueError(f"node kind {kind!r} is built in")
    COMPOSITE_BY_KIND.pop(kind, None)
