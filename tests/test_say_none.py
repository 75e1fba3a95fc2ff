"""``htask say --robot none``: the six statements (golden JSON), the paper's quality checks, bad input."""

from __future__ import annotations

import json

import pytest

from _approx_text import WALK
from _store_access import store_location

STATEMENTS = {
    "I am thirsty": "tea",
    "It is cold outside": "tea",
    "I need something to drink": "tea",
    "I am hungry": "sandwich",
    "I want to make a sandwich": "sandwich",
    "I need some food": "sandwich",
}
SKILL_OF = {"cup": "tea", "tea": "tea", "sugar": "tea", "bread": "sandwich", "meat": "sandwich",
            "lettuce": "sandwich", "cheese": "sandwich", "teapot": None}
PAPER_ROWS = {"hot": "tea", "hungry": "sandwich", "thirst": "tea", "sandwich": "sandwich", "drink": "tea",
              "food": "sandwich", "burger": "sandwich", "coffee": "tea", "cold": "tea"}

# Measured misses, kept visible (strict: a fix turns them into failures to update).
# See docs/similarity-eval.md: the paper's set Jaccard ties "cold" closest to
# meat on both stores (WordNet's cold cuts, ConceptNet's cold meat), and on
# WordNet alone finds no overlap at all for the feelings (hot, hungry, thirst,
# cold); the default ppr measure has no miss on either store.
KNOWN_MISSES = {
    ("wordnet", "jaccard"): {"hot", "hungry", "thirst", "coffee", "cold",
                             "I am thirsty", "It is cold outside", "I am hungry"},
    ("wordnet", "ppr"): set(),
    ("conceptnet", "jaccard"): {"cold", "I am thirsty", "It is cold outside"},
    ("conceptnet", "ppr"): set(),
}


def _slug(text: str) -> str:
    return "-".join(text.lower().split())


@pytest.mark.slow
@pytest.mark.parametrize("statement", list(STATEMENTS))
def test_say_none_golden(cli, golden, request, statement: str) -> None:
    location = store_location(request, "wordnet")
    result = cli("say", statement, "--robot", "none", "--store", location, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert {"utterance", "words", "scores", "chosen_object", "skill", "confidence"} <= set(doc)
    assert doc["utterance"] == statement
    assert doc["skill"] in (None, "tea", "sandwich", "coffee")
    if doc["skill"] is not None:
        assert SKILL_OF[doc["chosen_object"]] == doc["skill"]
        assert 0 < doc["confidence"] <= 1
    golden(f"say/{_slug(statement)}.json", result.stdout, measured=WALK)
    # asking or offering for want of evidence on a WordNet-only store says where more evidence comes from (stderr only)
    hinted = "ontology build --conceptnet" in result.stderr
    assert hinted == (doc["decision"]["kind"] in ("ask_low_score", "offer")), result.stderr


def _check(kind: str, measure: str, name: str, ok: bool) -> None:
    if name in KNOWN_MISSES.get((kind, measure), set()):
        if ok:
            pytest.fail(f"{name!r} now passes on {kind}/{measure}: remove it from KNOWN_MISSES")
        pytest.xfail(f"known miss on {kind}/{measure}")
    assert ok, f"{name!r} chose the wrong skill on {kind}/{measure}"


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["wordnet", "conceptnet"])
@pytest.mark.parametrize("measure", ["jaccard", "ppr"])
@pytest.mark.parametrize("statement", list(STATEMENTS))
def test_statement_chooses_the_papers_skill(request, kind: str, measure: str, statement: str) -> None:
    from htask.agent.choice import understand
    from htask.ontology.store import open_memory
    from htask.recipes.scene import resolve_scene

    memory = open_memory(store_location(request, kind), build_if_missing=False)
    from htask.ontology.objects import skill_uses
    from htask.recipes.loader import load_builtin_recipes

    u = understand(statement, resolve_scene("table-1"), memory, measure=measure,
                   uses=skill_uses(load_builtin_recipes()))
    _check(kind, measure, statement, u.skill == STATEMENTS[statement])


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["wordnet", "conceptnet"])
@pytest.mark.parametrize("measure", ["jaccard", "ppr"])
def test_table_rows_pick_the_papers_skill(request, kind: str, measure: str) -> None:
    from htask.ontology.similarity import Scorer
    from htask.ontology.store import open_memory

    memory = open_memory(store_location(request, kind), build_if_missing=False)
    table = Scorer(memory, measure).table(list(PAPER_ROWS), list(SKILL_OF))
    misses = {r.word for r in table.rows if SKILL_OF.get(r.best) != PAPER_ROWS[r.word]}
    expected = {w for w in KNOWN_MISSES.get((kind, measure), set()) if w in PAPER_ROWS}
    assert misses == expected, f"rows missing the paper's skill on {kind}/{measure}: {sorted(misses)}"


@pytest.mark.parametrize("text", ["", "   ", "x" * 10_000, "\x00\x07\x1b"])
def test_bad_utterances_are_one_line_errors(cli, text: str) -> None:
    result = cli("say", text, "--robot", "none", "--store", "/nonexistent/never-built", "--json")
    assert result.code == 1
    assert result.stderr.startswith("htask: error: ") and result.stderr.count("\n") == 1
    # Under --json the error is a JSON document on stdout too, with the same message.
    assert json.loads(result.stdout) == {"error": result.stderr[len("htask: error: "):].strip(), "exit_code": 1,
                                         "diagnostics": []}


def test_unknown_robot_is_a_usage_error(cli) -> None:
    assert cli("say", "I am thirsty", "--robot", "r2d2").code == 2


@pytest.mark.slow
@pytest.mark.parametrize("text", ["Ich habe Durst", "我渴了"])
def test_foreign_text_gets_a_clear_answer(cli, request, text: str) -> None:
    location = store_location(request, "wordnet")
    result = cli("say", text, "--robot", "none", "--store", location, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["skill"] is None and doc["reason"]
