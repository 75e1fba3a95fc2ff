"""``htask score`` and ``htask analyze``: golden tables on both stores, JSON shape, bad input."""

from __future__ import annotations

import json

import pytest

from _approx_text import WALK
from _store_access import store_location

ITEMS = ["bread", "cheese", "cup", "lettuce", "meat", "sugar", "tea", "teapot"]


@pytest.fixture(params=["wordnet", "conceptnet"])
def store(request: pytest.FixtureRequest) -> tuple[str, str]:
    return request.param, store_location(request, request.param)


@pytest.mark.slow
@pytest.mark.parametrize("measure", ["jaccard", "ppr"])
def test_score_table_golden(cli, golden, store, measure: str) -> None:
    kind, location = store
    text = cli("score", "--store", location, "--measure", measure)
    assert text.code == 0, text.stderr
    golden(f"score/{kind}-{measure}.txt", text.stdout, measured=WALK)
    doc = cli("score", "--store", location, "--measure", measure, "--json")
    assert doc.code == 0, doc.stderr
    golden(f"score/{kind}-{measure}.json", doc.stdout, measured=WALK)
    table = json.loads(doc.stdout)
    assert table["measure"] == measure and table["items"] == ITEMS
    assert [r["word"] for r in table["rows"]][:3] == ["hot", "hungry", "thirst"]
    for row in table["rows"]:
        scores = row["scores"]
        assert set(scores) == set(ITEMS)
        top = max(v for v in scores.values())
        assert row["best"] is None if top == 0 else scores[row["best"]] == top
        # the best item of each row is the one starred in the text table
        line = next(l for l in text.stdout.splitlines() if l.split() and l.split()[0] == row["word"])
        assert line.count("*") == (0 if row["best"] is None else 1)


def test_unknown_word_is_unknown_not_zero(cli, request) -> None:
    location = store_location(request, "wordnet")
    doc = cli("score", "--store", location, "--words", "tea,qwzxv", "--items", "cup,tea", "--json")
    assert doc.code == 0, doc.stderr
    rows = {r["word"]: r for r in json.loads(doc.stdout)["rows"]}
    assert rows["qwzxv"]["unknown"] is True and rows["qwzxv"]["scores"] == {"cup": None, "tea": None}
    assert rows["tea"]["scores"]["tea"] > 0 and "unknown" not in rows["tea"]


def test_scene_gives_the_columns(cli, request) -> None:
    location = store_location(request, "wordnet")
    doc = cli("score", "--store", location, "--scene", "table-2", "--words", "tea", "--json")
    assert doc.code == 0, doc.stderr
    assert json.loads(doc.stdout)["items"] == ITEMS  # every table setup holds all eight kinds


@pytest.mark.parametrize("args, message", [
    (["--measure", "cosmic"], "unknown measure"),
    (["--words", "tea,,cup"], "comma-separated"),
    (["--items", ""], "comma-separated"),
    (["--words", "te\x01a"], "control characters"),
    (["--scene", "no-such-scene"], "no scene"),
])
def test_bad_score_options_are_one_line_errors(cli, args: list[str], message: str) -> None:
    result = cli("score", *args, "--store", "/nonexistent/never-built")
    assert result.code in (1, 2)
    assert message in result.stderr
    assert "Traceback" not in result.stderr and result.stdout == ""


def test_analyze_json(cli) -> None:
    result = cli("analyze", "I am thirsty", "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert [w["lemma"] for w in doc["words"]] == ["thirsty"]
    assert "thirst" in doc["words"][0]["terms"]


@pytest.mark.parametrize("text", ["", "x" * 10_000, "\x00\x01\x02"])
def test_analyze_bad_utterances(cli, text: str) -> None:
    result = cli("analyze", text, "--json")
    assert result.code == 1
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("htask: error: ")
    assert json.loads(result.stdout)["error"] == result.stderr[len("htask: error: "):].strip()
