"""Similarity measures on small hand-made graphs: the paper's Jaccard, Ružička, and the PageRank walk."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given
from hypothesis import strategies as st

from htask.ontology.ppr import WalkGraph, _gloss_words
from htask.ontology.similarity import best_item, cosine, jaccard, weighted_jaccard

names = st.sets(st.sampled_from(list("abcdefghij")), max_size=8)


def test_jaccard_is_the_papers_equation() -> None:
    assert jaccard({"a", "b", "c"}, {"b", "c", "d"}) == 2 / 4
    assert jaccard(set(), set()) == 0.0
    assert jaccard({"a"}, {"b"}) == 0.0


@given(names, names)
def test_jaccard_bounds_and_symmetry(a: set[str], b: set[str]) -> None:
    s = jaccard(a, b)
    assert 0.0 <= s <= 1.0
    assert s == jaccard(b, a)
    if a and a == b:
        assert s == 1.0


@given(names, names)
def test_weighted_jaccard_with_unit_weights_is_jaccard(a: set[str], b: set[str]) -> None:
    assert weighted_jaccard(dict.fromkeys(a, 1.0), dict.fromkeys(b, 1.0)) == pytest.approx(jaccard(a, b))


def test_weighted_jaccard_counts_weights() -> None:
    assert weighted_jaccard({"x": 2.0, "y": 1.0}, {"x": 1.0}) == pytest.approx(1 / 3)


def test_best_item_needs_a_positive_score_and_skips_unknown() -> None:
    assert best_item({"cup": 0.0, "tea": 0.0}) is None
    assert best_item({"cup": None, "tea": 0.1, "bread": 0.1}) == "tea"


def _chain(n: int) -> WalkGraph:
    """An undirected path 0 - 1 - ... - n-1 as a walk graph."""
    rows = [i for i in range(n - 1)] + [i + 1 for i in range(n - 1)]
    cols = [i + 1 for i in range(n - 1)] + [i for i in range(n - 1)]
    adj = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    deg = np.asarray(adj.sum(axis=1)).ravel()
    return WalkGraph({str(i): i for i in range(n)}, (sp.diags(1 / deg) @ adj).T.tocsr())


def test_walk_is_a_distribution_that_decays_with_distance() -> None:
    g = _chain(6)
    x = g.personalized({"0": 1.0})
    assert x is not None
    assert x.sum() == pytest.approx(1.0)
    assert x[0] > x[2] > x[4]  # same parity, further away, less mass
    near, far = g.personalized({"1": 1.0}), g.personalized({"5": 1.0})
    assert cosine(x, near) > cosine(x, far)


def test_walk_of_unknown_seeds_is_none_and_batch_agrees() -> None:
    g = _chain(5)
    assert g.personalized({"nowhere": 1.0}) is None
    batch = g.personalized_many([{"0": 1.0}, {"3": 1.0}, {"nowhere": 1.0}])
    assert np.allclose(batch[:, 0], g.personalized({"0": 1.0}))
    assert np.allclose(batch[:, 2], 0.0)


def test_gloss_words_drop_function_words_and_reduce_forms() -> None:
    forms = {"drinks": ["drink"], "leaves": ["leaf", "leave"], "tea": ["tea"], "made": ["make"]}

    def morphy(token: str, pos: str) -> list[str]:
        return forms.get(token, []) if pos == "n" else []

    got = _gloss_words("a beverage made by steeping tea leaves", morphy, {"tea", "leaf", "drink"})
    assert got == {"tea", "leaf"}  # 'a', 'by' dropped; 'made' not a known word here
