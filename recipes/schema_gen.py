"""Generate the recipe JSON Schema (draft 2020-12) from the registry.

The schema is for editors and other tools (YAML language servers complete keys
from it); htask's own validator gives better messages and checks what a schema
cannot (declared objects, moves, depth).  Both read the same registry, and
``recipes/schema/recipe.schema.json`` is this module's output, committed, with a
test that it is current.
"""

from __future__ import annotations

import json
import re
from typing import Any

from htask.recipes import registry as reg
from htask.recipes.registry import FieldSpec, ValueType

SCHEMA_ID = "urn:htask:recipe-format:1"
DIALECT = "https://json-schema.org/draft/2020-12/schema"


def _anchored(pattern: str) -> str:
    return f"^{pattern}$"


def _reply_pattern() -> str:
    """Text whose braces are only ``{{``, ``}}`` or a known placeholder."""
    names = "|".join(re.escape(p) for p in reg.PLACEHOLDERS)
    return rf"^([^{{}}]|\{{\{{|\}}\}}|\{{({names})\}})*$"


def _ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/$defs/{name}"}


def value_schema(vtype: ValueType) -> dict[str, Any]:
    """The schema of one value type (shared definitions are referenced, not repeated)."""
    table: dict[ValueType, dict[str, Any]] = {
        ValueType.FORMAT: {"const": reg.FORMAT_VERSION},
        ValueType.SKILL_ID: {"type": "string", "pattern": _anchored(reg.PATTERNS[ValueType.SKILL_ID])},
        ValueType.TEXT: _ref("text"),
        ValueType.CATEGORY: {"type": "string", "pattern": _anchored(reg.PATTERNS[ValueType.CATEGORY])},
        ValueType.INSTANCE: _ref("instance"),
        ValueType.INSTANCE_LIST: {"type": "array", "items": _ref("instance"), "uniqueItems": True},
        ValueType.DESTINATION: {"anyOf": [_ref("instance"), _ref("place")]},
        ValueType.OBJECTS: {"type": "array", "minItems": 1, "items": _ref("object_use")},
        ValueType.REPLIES: _ref("replies"),
        ValueType.VERB_LIST: {"type": "array", "uniqueItems": True,
                              "items": {"type": "string", "pattern": _anchored(reg.PATTERNS[ValueType.VERB_LIST])}},
        ValueType.NODE: _ref("node"),
    }
    return dict(table[vtype])


def mapping_schema(specs: tuple[FieldSpec, ...], description: str, **overrides: dict[str, Any]) -> dict[str, Any]:
    """A closed object with one property per field; ``overrides`` replace a field's value schema."""
    properties = {}
    for spec in specs:
        prop = overrides.get(spec.name) or value_schema(spec.type)
        prop = {"description": spec.description, **prop}
        if spec.default not in (None, ()):
            prop["default"] = spec.default
        properties[spec.name] = prop
    return {
        "type": "object",
        "description": description,
        "properties": properties,
        "required": [s.name for s in specs if s.required],
        "additionalProperties": False,
    }


def _action_defs(action: reg.ActionType) -> dict[str, Any]:
    kind = action.kind.value
    variant_schema = {"enum": [v.name for v in action.variants]}
    body = mapping_schema(action.fields, action.description, variant=variant_schema)
    body["properties"]["variant"]["default"] = action.default_variant
    needs_instance = [v.name for v in action.variants if v.instance_destination]
    if needs_instance:
        body["allOf"] = [{
            "if": {"properties": {"variant": {"enum": needs_instance}}, "required": ["variant"]},
            "then": {"properties": {"to": _ref("instance")}},
        }]
    return {f"{kind}_fields": body, kind: _single_key(kind, action.description, _ref(f"{kind}_fields"))}


def _single_key(kind: str, description: str, value: dict[str, Any]) -> dict[str, Any]:
    return {
        "type": "object",
        "description": description,
        "properties": {kind: value},
        "required": [kind],
        "additionalProperties": False,
    }


def build_schema() -> dict[str, Any]:
    """The whole recipe schema as a JSON-ready dict (deterministic order)."""
    defs: dict[str, Any] = {
        "node": {"description": "One task-tree node: a mapping with exactly one kind key.",
                 "oneOf": [_ref(kind) for kind in reg.node_kinds()]},
    }
    for composite in reg.composites():
        kind = composite.kind.value
        children = {"type": "array", "items": _ref("node"), "minItems": composite.min_children}
        defs[kind] = _single_key(kind, composite.description, children)
    for action in reg.ACTIONS:
        defs.update(_action_defs(action))
    defs["text"] = {"type": "string", "pattern": r"\S"}
    defs["instance"] = {"type": "string", "pattern": _anchored(reg.PATTERNS[ValueType.INSTANCE]),
                        "description": reg.SPELLING_HINTS[ValueType.INSTANCE]}
    defs["place"] = {"type": "string", "pattern": _anchored(reg.PLACE_PATTERN),
                     "description": "a place in the scene, lowercase, e.g. 'serving_area'"}
    defs["object_use"] = mapping_schema(reg.OBJECT_FIELDS, "A category the skill uses and its instances.")
    reply_text = {"type": "string", "pattern": _reply_pattern(), "minLength": 1}
    defs["replies"] = {
        "type": "object",
        "description": "Reply templates; placeholders: " + ", ".join(f"{{{p}}} = {d}" for p, d in reg.PLACEHOLDERS.items()),
        "properties": {t.name: {"description": t.description, **reply_text} for t in reg.REPLY_TEMPLATES},
        "required": [t.name for t in reg.REPLY_TEMPLATES if t.required],
        "additionalProperties": False,
    }
    document = mapping_schema(reg.DOCUMENT_FIELDS, "A skill taught to htask: its objects, replies and task tree.")
    return {"$schema": DIALECT, "$id": SCHEMA_ID, "title": "htask recipe", **document, "$defs": defs}


def schema_text() -> str:
    """The schema as the committed file holds it (two-space indent, trailing newline)."""
    return json.dumps(build_schema(), indent=2, ensure_ascii=False) + "\n"
