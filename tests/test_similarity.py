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
    return WalkGraph({str(i): i for i in range(n)}, (sp.diags(1 / deg) @ adj).tocsr())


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


def _random_graph(n: int, p: float, seed: int) -> WalkGraph:
    """A random undirected weighted graph (a ring keeps it connected) as a walk graph."""
    rng = np.random.default_rng(seed)
    upper = np.triu((rng.random((n, n)) < p) * rng.uniform(0.5, 2.0, (n, n)), 1)
    for i in range(n):
        upper[i, (i + 1) % n] = upper[(i + 1) % n, i] = 1.0
    adj = np.maximum(upper, upper.T)
    spread = sp.csr_matrix(adj / adj.sum(axis=1, keepdims=True))
    return WalkGraph({str(i): i for i in range(n)}, spread)


@given(st.integers(0, 10_000), st.dictionaries(st.integers(0, 39), st.floats(0.1, 5.0), min_size=1, max_size=5))
def test_an_items_field_gives_the_exact_overlap_with_any_walk(seed: int, word: dict[int, float]) -> None:
    """walk(s) · p == s · (Lᵀ p): what lets a word be scored from its seeds alone."""
    g = _random_graph(40, 0.08, seed)
    item = g.personalized({"7": 1.0, "21": 2.0})
    field = g.fields(item[:, None])[:, 0]
    seeds = {str(k): v for k, v in word.items()}
    walk = g.personalized(seeds)
    restart = g.restart_vector(seeds)
    assert walk @ item == pytest.approx(restart @ field, rel=1e-5)  # fields are single precision


@given(st.integers(0, 10_000), st.sampled_from([1e-2, 1e-3, 1e-4]))
def test_push_under_estimates_the_walk_and_converges_to_its_norm(seed: int, epsilon: float) -> None:
    g = _random_graph(60, 0.05, seed)
    seeds = {"3": 1.0, "30": 0.5}
    exact = g.personalized(seeds, iterations=200)
    nodes, mass = g.push(seeds, epsilon=epsilon)
    estimate = np.zeros(g.size)
    estimate[nodes] = mass
    assert np.all(estimate <= exact + 1e-12)
    loose_nodes, loose = g.push(seeds, epsilon=epsilon * 10)
    assert np.linalg.norm(loose) <= np.linalg.norm(mass) + 1e-12 <= np.linalg.norm(exact) + 1e-12
    assert np.linalg.norm(g.push(seeds, epsilon=1e-7)[1]) == pytest.approx(np.linalg.norm(exact), rel=1e-3)
    # The push leaves its scratch buffers clean: a second push gives the same answer.
    again = g.push(seeds, epsilon=epsilon)
    assert np.array_equal(again[0], nodes) and np.allclose(again[1], mass)


def test_word_walk_cosine_matches_the_full_walks() -> None:
    from htask.ontology import ppr_profiles

    g = _random_graph(80, 0.05, 1)
    word_seeds, item_seeds = {"2": 3.0, "9": 1.0}, {"40": 1.0}
    [item] = ppr_profiles.item_walks(None, g, [item_seeds], persist=[False])  # type: ignore[arg-type]
    word = ppr_profiles.word_walk(g, word_seeds)
    exact = cosine(g.personalized(word_seeds), g.personalized(item_seeds))
    assert ppr_profiles.cosine(word, item) == pytest.approx(exact, rel=0.02)  # only the word's norm is pushed
    both = ppr_profiles.combine([(1.0, word), (1.0, ppr_profiles.word_walk(g, {"50": 1.0}))])
    joint = ppr_profiles.word_walk(g, {"2": 0.375, "9": 0.125, "50": 0.5})
    assert np.allclose(both.mass, joint.mass) and set(both.nodes.tolist()) == set(joint.nodes.tolist())
    assert ppr_profiles.cosine(both, item) == pytest.approx(ppr_profiles.cosine(joint, item), rel=0.02)
    assert ppr_profiles.word_walk(g, {"nowhere": 1.0}) is None and ppr_profiles.cosine(None, item) is None


@pytest.mark.slow
def test_ppr_scores_are_the_cosines_of_full_walks_on_wordnet(wordnet_store) -> None:  # noqa: ANN001
    """The fast path (item fields, pushed word norm) against plain walks on the real store."""
    from htask.ontology import ppr
    from htask.ontology.similarity import Scorer
    from htask.ontology.store import open_local

    memory = open_local(wordnet_store)
    scorer = Scorer(memory, "ppr")
    graph = ppr.load_graph(memory)
    items = [scorer.item_term(i) for i in ("bread", "cup", "meat", "tea")]
    item_walks = {t.text: graph.personalized(scorer.seeds(t)) for t in items}
    for word in ("thirst", "cold"):
        term = scorer.word_term(word)
        fast = scorer.score_terms(term, items)
        walk = graph.personalized(scorer.seeds(term))
        exact = {name: cosine(walk, p) for name, p in item_walks.items()}
        assert fast == pytest.approx(exact, rel=0.03)
        assert max(fast, key=fast.get) == max(exact, key=exact.get)


def test_background_margins_are_the_mean_cosines_of_their_samples() -> None:
    """The lift's margins need no walk per sample: they equal the averages they stand for (linearity)."""
    from htask.ontology import background, ppr_profiles

    g = _random_graph(90, 0.05, 4)
    objects = [{str(n): 1.0} for n in (3, 17, 30, 44, 61)] + [{"70": 0.5, "71": 0.5}]
    words = [{str(n): 1.0} for n in (5, 12, 50)] + [{"80": 2.0, "81": 1.0}]
    bg = background.margins(g, objects, words)
    assert (bg.objects, bg.words) == (6, 4)
    object_walks = ppr_profiles.item_walks(None, g, objects, persist=[False] * len(objects))  # type: ignore[arg-type]
    word_walks = [ppr_profiles.word_walk(g, w) for w in words]
    probe = ppr_profiles.word_walk(g, {"9": 1.0, "33": 1.0})
    # a remark's margin: its mean cosine with the objects (the objects' norms are pushed there, exact here)
    mean_cos = np.mean([ppr_profiles.cosine(probe, o) * o.norm / ppr_profiles.word_walk(g, s).norm
                        for o, s in zip(object_walks, objects)])
    assert bg.word_baseline(probe) == pytest.approx(mean_cos, rel=1e-4)
    # an object's margin: its mean cosine with the words
    item = object_walks[0]
    assert bg.item_baseline(item) == pytest.approx(np.mean([ppr_profiles.cosine(w, item) for w in word_walks]), rel=1e-4)
    # the grand mean is the words' mean margin
    assert bg.grand == pytest.approx(np.mean([bg.word_baseline(w) for w in word_walks]), rel=1e-4)
    # a pair exactly as related as its margins predict has lift 1
    assert bg.lift(bg.word_baseline(probe) * bg.item_baseline(item) / bg.grand,
                   bg.word_baseline(probe), bg.item_baseline(item)) == pytest.approx(1.0)
    assert bg.lift(None, 1.0, 1.0) is None and bg.lift(0.1, 0.0, 1.0) is None
