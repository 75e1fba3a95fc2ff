"""Knowing when not to act, on a real store: the robot rarely acts on remarks nobody meant for it.

The remarks are a seeded sample of WordNet 3.0's example sentences
(``bench/policy_eval.py``): real English chosen by nobody here.  Some are
about food or drink, so acting on a few is right; the bound below is what
the calibrated lift rule must keep to.  The raw-score rule it replaced acted
on about half of them on WordNet + ConceptNet, so a regression to anything
like it fails here.
"""

from __future__ import annotations

import pytest

from bench.policy_eval import example_sentences, evaluate
from htask.ontology.store import open_memory
from htask.recipes.scene import resolve_scene

MAX_ACT_RATE = 0.15
"""At most this share of random example sentences may make the robot act (measured: 2-10%, docs/similarity-eval.md)."""


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["wordnet", "conceptnet"])
def test_robot_rarely_acts_on_unrelated_remarks(request, kind: str) -> None:
    from _store_access import store_location

    memory = open_memory(store_location(request, kind), build_if_missing=False)
    sentences = example_sentences(150, seed=7)
    assert len(set(sentences)) == 150
    report = evaluate(memory, resolve_scene("table-1"), sentences)
    assert report["act_rate"]["lift"] <= MAX_ACT_RATE, report["acted"]["lift"]
    # the committed lift rule acts no more often than the raw-score rule it replaced
    assert report["act_rate"]["lift"] <= report["act_rate"]["raw"]
