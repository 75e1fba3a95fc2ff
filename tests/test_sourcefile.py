"""Source positions and the safety limits of the YAML reader."""

from __future__ import annotations

import pytest

from htask.core.sourcefile import SourceError, did_you_mean, parse_yaml


def test_positions_of_keys_and_values():
    doc = parse_yaml("a: 1\nb:\n  - x\n  - {c: 3}\n", "t.yaml")
    assert doc.data == {"a": 1, "b": ["x", {"c": 3}]}
    assert (doc.where(("b", 1, "c")).line, doc.where(("b", 1, "c")).col) == (4, 9)
    assert doc.where(("b", 1, "c"), key=True).col == 6


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("a: &x [1]\nb: *x\n", "anchors"),
        ("a: [1\n", "YAML syntax"),
        ("a: 1\na: 2\n", "duplicate key 'a'"),
        ("a: !!python/object:os.system x\n", "YAML tag"),
    ],
)
def test_bad_yaml_is_one_diagnostic(text, fragment):
    with pytest.raises(SourceError) as info:
        parse_yaml(text, "t.yaml")
    line = str(info.value)
    assert line.startswith("t.yaml:") and ": error: " in line and fragment in line
    assert "\n" not in line


def test_did_you_mean():
    assert did_you_mean("thn", ["then", "and", "or"]) == " (did you mean 'then'?)"
    assert did_you_mean("zzzz", ["then"]) == ""
