"""Check a parsed recipe completely, collecting every problem before anything is built.

The BehaviorTree.CPP rule: a tree is either wholly valid or not loaded at all, and
the person who wrote it sees *all* the mistakes at once, each as one
``path:line:col: error: message`` line.  Every rule about shape comes from
:mod:`htask.recipes.registry`; the rules here that the registry cannot express
as data are the cross-references: declared objects, each instance moved once
per run, pour targets, depth.
"""

from __future__ import annotations

import difflib
import string
from dataclasses import replace
from typing import Any

from htask.core.sourcefile import Diagnostic, Pointer, SourceDocument, did_you_mean
from htask.recipes import registry as reg
from htask.recipes.registry import FieldSpec, ValueType

Moves = dict[str, Pointer]
"""Instances a subtree may move, each with the pointer of its first move."""


def describe(value: Any) -> str:
    """How a value reads in a message: 'a list', 'the number 3', 'nothing'."""
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        return f"the number {value}"
    if isinstance(value, str):
        return f"the string '{value}'"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


def shown(value: Any) -> str:
    """A scalar as written ('pur', 2, true); compound values as :func:`describe` says them."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (int, float)):
        return str(value)
    if isinstance(value, str):
        return f"'{value}'"
    return describe(value)


def _choices(names: Any) -> str:
    return ", ".join(f"'{n}'" for n in names)


class RecipeChecker:
    """One pass over a :class:`SourceDocument`; ``check()`` returns the sorted problems."""

    def __init__(self, doc: SourceDocument) -> None:
        self.doc = doc
        self.problems: list[Diagnostic] = []
        self.instances: dict[str, str] = {}  # instance -> category
        self.categories: dict[str, list[str]] = {}  # category -> instances
        self._too_deep = False
        self._objects_readable = True  # False: references cannot be checked, so are not

    def err(self, pointer: Pointer, message: str, *, key: bool = False) -> None:
        self.problems.append(self.doc.error(pointer, message, key=key))

    # -- generic field checks, driven by the registry -------------------------------

    def fields(self, value: dict, specs: tuple[FieldSpec, ...], pointer: Pointer, what: str) -> None:
        """Unknown and missing keys of a mapping, then each present scalar field's type."""
        names = [s.name for s in specs]
        for key in value:
            if key not in names:
                self.err(pointer + (key,), f"unknown key '{key}' in {what}{did_you_mean(str(key), names)}", key=True)
        for spec in specs:
            if spec.required and spec.name not in value:
                self.err(pointer, f"{what} is missing required key '{spec.name}'")

    def text(self, value: Any, pointer: Pointer, what: str) -> str | None:
        if not isinstance(value, str) or not value.strip():
            self.err(pointer, f"'{what}' must be a non-empty string, got {describe(value)}")
            return None
        return value

    def spelt(self, value: Any, vtype: ValueType, pointer: Pointer, what: str) -> str | None:
        """A string that follows the registry's spelling rule for ``vtype``."""
        if self.text(value, pointer, what) is None:
            return None
        if not reg.matches(reg.PATTERNS[vtype], value):
            self.err(pointer, f"'{what}' must be {reg.SPELLING_HINTS[vtype]}, got '{value}'")
            return None
        return value

    # -- the document ----------------------------------------------------------------

    def check(self) -> list[Diagnostic]:
        data = self.doc.data
        if not isinstance(data, dict):
            required = [s.name for s in reg.DOCUMENT_FIELDS if s.required]
            self.err((), f"a recipe must be a mapping with keys {_choices(required)}, got {describe(data)}")
            return self.problems
        self.fields(data, reg.DOCUMENT_FIELDS, (), "the recipe")
        if "htask_format" in data:
            self.format(data["htask_format"])
        if "skill" in data:
            self.spelt(data["skill"], ValueType.SKILL_ID, ("skill",), "skill")
        for key in ("name", "description"):
            if key in data:
                self.text(data[key], (key,), key)
        if "objects" in data:
            self.objects(data["objects"])
        else:
            self._objects_readable = False
        if "replies" in data:
            self.replies(data["replies"])
        if "verbs" in data:
            self.verbs(data["verbs"])
        if "task" in data:
            self.node(data["task"], ("task",), 1)
        self.problems.sort(key=lambda d: (d.position.line, d.position.col))
        return self.problems

    def verbs(self, value: Any) -> None:
        """A list of distinct lowercase verbs."""
        if not isinstance(value, list):
            self.err(("verbs",), f"'verbs' must be a list of verbs, got {describe(value)}")
            return
        seen: set[str] = set()
        for i, verb in enumerate(value):
            if self.spelt(verb, ValueType.VERB_LIST, ("verbs", i), "verbs") is None:
                continue
            if verb in seen:
                self.err(("verbs", i), f"verb '{verb}' is listed twice")
            seen.add(verb)

    def format(self, value: Any) -> None:
        if type(value) is not int or value != reg.FORMAT_VERSION:
            self.err(("htask_format",), f"unsupported htask_format {shown(value)}; this htask reads {reg.FORMAT_VERSION}")

    def objects(self, value: Any) -> None:
        pointer: Pointer = ("objects",)
        if not isinstance(value, list) or not value:
            self.err(pointer, f"'objects' must be a non-empty list of {{category, instances}}, got {describe(value)}")
            self._objects_readable = False
            return
        seen_instances: dict[str, Pointer] = {}
        seen_categories: dict[str, Pointer] = {}
        for index, raw in enumerate(value):
            ptr = pointer + (index,)
            if not isinstance(raw, dict):
                self.err(ptr, f"each object must be a mapping {{category, instances}}, got {describe(raw)}")
                continue
            self.fields(raw, reg.OBJECT_FIELDS, ptr, "an object")
            category = self.spelt(raw["category"], ValueType.CATEGORY, ptr + ("category",), "category") \
                if "category" in raw else None
            if category is not None:
                if category in seen_categories:
                    line = self.doc.where(seen_categories[category]).line
                    self.err(ptr + ("category",), f"duplicate category '{category}' (also at line {line})")
                else:
                    seen_categories[category] = ptr + ("category",)
                    self.categories[category] = []
            names = raw.get("instances", [])
            if not isinstance(names, list):
                self.err(ptr + ("instances",), f"'instances' must be a list of names, got {describe(names)}")
                continue
            for i, name in enumerate(names):
                iptr = ptr + ("instances", i)
                if self.spelt(name, ValueType.INSTANCE, iptr, "instance") is None:
                    continue
                if name in seen_instances:
                    line = self.doc.where(seen_instances[name]).line
                    self.err(iptr, f"duplicate instance '{name}' (also at line {line})")
                    continue
                seen_instances[name] = iptr
                self.instances[name] = category or "?"
                if category is not None:
                    self.categories[category].append(name)

    def replies(self, value: Any) -> None:
        pointer: Pointer = ("replies",)
        if not isinstance(value, dict):
            self.err(pointer, f"'replies' must be a mapping of template name to text, got {describe(value)}")
            return
        for name, text in value.items():
            ptr = pointer + (name,)
            if name not in reg.REPLY_BY_NAME:
                self.err(ptr, f"unknown reply template '{name}'{did_you_mean(str(name), reg.REPLY_BY_NAME)}"
                              f"; known: {_choices(reg.REPLY_BY_NAME)}", key=True)
                continue
            if self.text(text, ptr, f"replies.{name}") is not None:
                self.placeholders(text, ptr)
        for template in reg.REPLY_TEMPLATES:
            if template.required and template.name not in value:
                self.err(pointer, f"'replies' is missing required template '{template.name}'")

    def placeholders(self, text: str, pointer: Pointer) -> None:
        try:
            fields = [(f, spec, conv) for _, f, spec, conv in string.Formatter().parse(text) if f is not None]
        except ValueError as exc:
            self.err(pointer, f"malformed reply template: {exc} (write '{{{{' and '}}}}' for literal braces)")
            return
        for name, spec, conversion in fields:
            if name in reg.PLACEHOLDERS and (spec or conversion):
                self.err(pointer, f"placeholder '{{{name}}}' takes no format spec or conversion")
            elif name not in reg.PLACEHOLDERS:
                self.err(pointer, f"unknown placeholder '{{{name}}}'{did_you_mean(name, reg.PLACEHOLDERS)}"
                                  f"; known: {', '.join('{' + p + '}' for p in reg.PLACEHOLDERS)}")

    # -- the task tree ---------------------------------------------------------------

    def node(self, value: Any, pointer: Pointer, depth: int) -> Moves:
        if depth > reg.MAX_DEPTH:
            if not self._too_deep:
                self.err(pointer, f"task tree is deeper than {reg.MAX_DEPTH} levels")
                self._too_deep = True
            return {}
        kinds = _choices(reg.node_kinds())
        if not isinstance(value, dict) or not value:
            self.err(pointer, f"expected a node (a mapping with one key: {kinds}), got {describe(value)}")
            return {}
        keys = list(value)
        for extra in keys[1:]:
            self.err(pointer + (extra,), f"a node has exactly one kind, but '{extra}' follows '{keys[0]}'"
                                         " (wrap them in 'then', 'and' or 'or')", key=True)
        moves: Moves = {}
        for key in keys:
            ptr = pointer + (key,)
            if key in reg.COMPOSITE_BY_KIND:
                found = self.composite(reg.COMPOSITE_BY_KIND[key], value[key], ptr, depth)
            elif key in reg.ACTION_BY_KIND:
                found = self.action(reg.ACTION_BY_KIND[key], value[key], ptr)
            else:
                self.err(ptr, f"unknown node kind '{key}'{did_you_mean(str(key), reg.node_kinds())}; known: {kinds}",
                         key=True)
                found = self.unknown_body(str(key), value[key], ptr, depth)
            for name, where in found.items():
                moves.setdefault(name, where)
        return moves

    def unknown_body(self, key: str, value: Any, pointer: Pointer, depth: int) -> Moves:
        """Keep checking below a misspelt kind, so one typo does not hide the problems under it.

        The body is read as the kind the key most resembles; with no resemblance, a
        list is still read as a list of nodes.  Only the kind's own problems are
        reported for such a body, never a second complaint about the typo.
        """
        guess = difflib.get_close_matches(key, reg.node_kinds(), n=1, cutoff=0.6)
        if guess and guess[0] in reg.ACTION_BY_KIND and isinstance(value, dict):
            return self.action(reg.ACTION_BY_KIND[guess[0]], value, pointer)
        if isinstance(value, list):
            kind = guess[0] if guess and guess[0] in reg.COMPOSITE_BY_KIND else "and"
            spec = replace(reg.COMPOSITE_BY_KIND[kind], min_children=0)  # size was not the mistake
            return self.composite(spec, value, pointer, depth)
        return {}

    def composite(self, spec: reg.CompositeType, value: Any, pointer: Pointer, depth: int) -> Moves:
        kind = spec.kind.value
        if not isinstance(value, list):
            self.err(pointer, f"'{kind}' must be a list of nodes, got {describe(value)}")
            return {}
        if len(value) < spec.min_children:
            self.err(pointer, f"'{kind}' needs at least {spec.min_children} {spec.child_noun}, got {len(value)}")
        moves: Moves = {}
        for index, child in enumerate(value):
            found = self.node(child, pointer + (index,), depth + 1)
            for name, where in found.items():
                if name in moves and not spec.alternatives:
                    line = self.doc.where(moves[name]).line
                    self.err(where, f"instance '{name}' is moved twice (also at line {line}); an instance is moved"
                                    " at most once, unless the moves are alternatives of an 'or'")
                moves.setdefault(name, where)
        return moves

    def action(self, spec: reg.ActionType, value: Any, pointer: Pointer) -> Moves:
        kind = spec.kind.value
        if not isinstance(value, dict):
            self.err(pointer, f"'{kind}' must be a mapping with keys "
                              f"{_choices(f.name for f in spec.fields)}, got {describe(value)}")
            return {}
        self.fields(value, spec.fields, pointer, f"'{kind}'")
        obj = self.instance(value["object"], pointer + ("object",), "object") if "object" in value else None
        destination, to_instance = None, False
        if "to" in value:
            destination, to_instance = self.destination(value["to"], pointer + ("to",))
        variant = spec.variant(spec.default_variant)
        if "variant" in value:
            name = value["variant"]
            variant = spec.variant(name) if isinstance(name, str) else None
            if variant is None:
                names = [v.name for v in spec.variants]
                self.err(pointer + ("variant",), f"unknown variant {shown(name)} of '{kind}'"
                                                 f"{did_you_mean(str(name), names)}; known: {_choices(names)}")
        if obj is not None and destination == obj:
            self.err(pointer + ("to",), f"'{obj}' cannot be moved onto itself")
        if variant is not None and variant.instance_destination and destination is not None and not to_instance:
            self.err(pointer + ("to",), f"variant '{variant.name}' needs a declared instance to {variant.name} into;"
                                        f" '{destination}' is a place")
        return {obj: pointer + ("object",)} if obj is not None else {}

    def instance(self, value: Any, pointer: Pointer, what: str) -> str | None:
        """A reference to a declared instance, with a hint when a category was named instead."""
        if self.text(value, pointer, what) is None:
            return None
        if value in self.instances:
            return value
        if not self._objects_readable:
            return None
        if value in self.categories:
            names = self.categories[value]
            hint = f"name one of its instances: {_choices(names)}" if names else "it declares no instances"
            self.err(pointer, f"'{value}' is a category, not an instance; {hint}")
        else:
            self.err(pointer, f"undeclared object '{value}'{did_you_mean(value, self.instances)};"
                              " declare it under 'objects'")
        return None

    def destination(self, value: Any, pointer: Pointer) -> tuple[str | None, bool]:
        """``to``: a declared instance (capitalised) or a scene place (lowercase)."""
        if self.text(value, pointer, "to") is None:
            return None, False
        if reg.matches(reg.PATTERNS[ValueType.INSTANCE], value):
            return self.instance(value, pointer, "to"), True
        if not reg.matches(reg.PLACE_PATTERN, value):
            self.err(pointer, f"'to' must be a place such as 'serving_area' or a declared instance, got '{value}'")
            return None, False
        if value in self.categories:
            self.instance(value, pointer, "to")
            return None, False
        return value, False


def check_document(doc: SourceDocument) -> list[Diagnostic]:
    """Every problem in a parsed recipe, sorted by position; empty when it is valid."""
    return RecipeChecker(doc).check()
