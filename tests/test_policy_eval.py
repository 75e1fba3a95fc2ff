"""The calibrated decision on a real store: pinned development outcomes, the null, the paper's statements.

* The development two thirds of ``bench/data/remarks.tsv`` are decided and
  each remark's outcome cell is compared with a golden file
  (tests/golden/policy/): a deterministic regression check, so any change of
  the front end, the scores or the model shows up remark by remark.  The
  held-out third is never scored here (only ``python -m bench.policy_eval``
  reports it).
* WordNet's example sentences (a seeded sample, real English written for no
  robot): a skill is started on at most :data:`MAX_NULL_STARTS` of them.
* The paper's six statements on its three tables, default policy: the
  paper's skill is started or at least offered, and never asked about.
"""

from __future__ import annotations

import pytest

from _approx_text import WALK
from bench.null import example_sentences
from bench.policy_eval import Evaluator, cell, confusion, statements
from bench.remarks import development
from htask.ontology.store import open_memory

MAX_NULL_STARTS = 0.03
"""Issue 11's bound on the WordNet example sentences (measured on 1,000: docs/decision.md)."""


def evaluator(request: pytest.FixtureRequest, kind: str) -> Evaluator:
    from _store_access import store_location

    return Evaluator(open_memory(store_location(request, kind), build_if_missing=False), "calibrated")


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["wordnet", "conceptnet"])
def test_development_outcomes_are_pinned(request, golden, kind: str) -> None:
    ev = evaluator(request, kind)
    assert ev.model is not None, "no calibrated decision model for this store: python -m bench.calibrate_decision"
    rows = [(r.scene, r.label, r.text) for r in development()]
    counts, lines = confusion(ev, rows)
    assert sum(counts.values()) == len(rows)
    golden(f"policy/development-{kind}.txt", "\n".join(lines) + "\n", measured=WALK)


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["wordnet", "conceptnet"])
def test_robot_rarely_starts_on_unrelated_sentences(request, kind: str) -> None:
    ev = evaluator(request, kind)
    sentences = example_sentences(300, seed=7)
    assert len(set(sentences)) == 300
    counts, lines = confusion(ev, [("table-1", "none", t) for t in sentences])
    started = [line for line in lines if line.startswith("act wrong")]
    assert counts["act wrong"] <= MAX_NULL_STARTS * len(sentences), started


@pytest.mark.slow
def test_the_papers_statements_are_at_least_offered_never_asked(request) -> None:
    got = statements(evaluator(request, "conceptnet"))
    assert len(got) == 3 and all(len(rows) == 6 for rows in got.values())
    bad = {(scene, text): c for scene, rows in got.items() for text, c in rows.items()
           if c not in ("act right", "offer right")}
    assert bad == {}


def test_cells_say_right_only_for_the_label() -> None:
    assert cell("act", "tea", "tea") == "act right" and cell("act", "tea", "none") == "act wrong"
    assert cell("offer", "sandwich", "tea") == "offer wrong" and cell("decline", None, "none") == "decline"
    assert cell("ask_low_score", "tea", "tea") == "ask" and cell("missing_objects", "coffee", "coffee") == "missing"
