"""The JSON Schema is generated from the registry, committed, current, and agrees with the validator."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
import yaml

from htask.recipes import registry as reg
from htask.recipes.loader import builtin_recipe_paths, validate_recipe_file
from htask.recipes.schema_gen import build_schema, schema_text

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "recipes" / "schema" / "recipe.schema.json"
BROKEN = Path(__file__).resolve().parent / "broken_recipes"

# Broken recipes whose fault a JSON Schema can express (the rest are cross-references,
# depth, YAML-level faults or placeholders inside text).
SCHEMA_VISIBLE = [
    "unknown_node_kind", "unknown_top_key", "unknown_action_key", "missing_required", "wrong_format",
    "wrong_types", "empty_then", "or_one_alternative", "unknown_variant", "two_kinds_in_node",
    "pour_into_place", "unknown_placeholder", "unknown_reply", "bad_names", "node_not_mapping",
    "bad_destination", "malformed_template", "not_a_mapping",
]


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    schema = json.loads(COMMITTED.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_committed_schema_is_current():
    assert COMMITTED.read_text(encoding="utf-8") == schema_text(), (
        "recipes/schema/recipe.schema.json is stale: run `htask schema -o recipes/schema/recipe.schema.json`")


def test_schema_command_prints_the_generated_schema(cli, tmp_path):
    result = cli("schema")
    assert result.code == 0 and json.loads(result.stdout) == build_schema()
    target = tmp_path / "s.json"
    assert cli("schema", "--output", target).code == 0
    assert target.read_text(encoding="utf-8") == result.stdout


def test_schema_follows_the_registry():
    schema = build_schema()
    defs = schema["$defs"]
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert [ref["$ref"].rsplit("/", 1)[1] for ref in defs["node"]["oneOf"]] == list(reg.node_kinds())
    for composite in reg.composites():
        assert defs[composite.kind.value]["properties"][composite.kind.value]["minItems"] == composite.min_children
    for action in reg.ACTIONS:
        fields = defs[f"{action.kind.value}_fields"]
        assert list(fields["properties"]) == [f.name for f in action.fields]
        assert fields["properties"]["variant"]["enum"] == [v.name for v in action.variants]
    assert list(schema["properties"]) == [f.name for f in reg.DOCUMENT_FIELDS]
    assert list(defs["replies"]["properties"]) == [t.name for t in reg.REPLY_TEMPLATES]


@pytest.mark.parametrize("path", builtin_recipe_paths(), ids=lambda p: p.stem)
def test_shipped_recipes_satisfy_the_schema(validator, path):
    errors = [e.message for e in validator.iter_errors(yaml.safe_load(path.read_text(encoding="utf-8")))]
    assert errors == []


@pytest.mark.parametrize("name", SCHEMA_VISIBLE)
def test_schema_rejects_what_the_validator_rejects(validator, name):
    path = BROKEN / f"{name}.yaml"
    assert validate_recipe_file(path), "the validator must reject it"
    assert not validator.is_valid(yaml.safe_load(path.read_text(encoding="utf-8")))
