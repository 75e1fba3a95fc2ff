"""The corpus of broken recipes: each file states the exact problem lines it must produce.

Every ``tests/broken_recipes/*.yaml`` starts with one or more ``# expect: LINE:COL:
error: message`` comments; the validator must report exactly those lines (in
that order, positions included), no more and no fewer.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from htask.recipes.loader import load_recipe, validate_recipe_file
from htask.core.errors import InvalidInput

CORPUS = Path(__file__).resolve().parent / "broken_recipes"
FILES = sorted(CORPUS.glob("*.yaml"))
PREFIX = "# expect: "


def expected_lines(path: Path) -> list[str]:
    lines = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith(PREFIX):
            break
        lines.append(line[len(PREFIX):])
    return lines


def test_corpus_is_large_enough():
    assert len(FILES) >= 20
    assert all(expected_lines(path) for path in FILES), "every broken recipe states what it expects"


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_broken_recipe_reports_expected_lines(path: Path):
    problems = validate_recipe_file(path)
    assert all(p.path == str(path) for p in problems)
    shown = [str(p)[len(str(path)) + 1:] for p in problems]
    assert shown == expected_lines(path)


@pytest.mark.parametrize("path", FILES[:3], ids=[p.stem for p in FILES[:3]])
def test_load_recipe_raises_with_the_same_lines(path: Path):
    with pytest.raises(InvalidInput) as info:
        load_recipe(path)
    assert info.value.diagnostics == [f"{path}:{line}" for line in expected_lines(path)]
