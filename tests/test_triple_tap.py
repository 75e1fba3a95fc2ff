"""A build's tap keeps what the store would answer, so the walk graph made from it is the store's graph."""

from __future__ import annotations

import pyoxigraph as ox

from htask.ontology import ntriples, ppr, vocab
from htask.ontology.store import SemanticMemory
from htask.ontology.triple_tap import PredicateTap


def _chunks() -> list[str]:
    """WordNet- and ConceptNet-shaped N-Triples, with what a real build has: repeats, escapes, rival weights."""
    t = ntriples.triple
    tea, drink = vocab.synset("tea.n.01"), vocab.synset("beverage.n.01")
    s_tea, s_drink = vocab.sense("tea.n.01", "tea"), vocab.sense("beverage.n.01", "beverage")
    gloss = 'a "beverage" made by steeping\ntea leaves \\ in water\u2028(hot)'
    wordnet = [
        t(s_tea, vocab.P_WORD, vocab.word("tea")) + t(s_tea, vocab.P_SYNSET, tea)
        + t(s_tea, vocab.P_COUNT, ntriples.literal("7", datatype=vocab.XSD_INTEGER)),
        t(s_drink, vocab.P_WORD, vocab.word("beverage")) + t(s_drink, vocab.P_SYNSET, drink),
        t(tea, vocab.wordnet_relation("hypernym"), drink),
        t(tea, vocab.SKOS_DEFINITION, ntriples.literal(gloss, language="en")),
        t(tea, vocab.wordnet_relation("hypernym"), drink),  # given twice: a store keeps it once
    ]
    edge = vocab.edge("tea IsA drink")
    a, b = vocab.concept("tea"), vocab.concept("drink")
    conceptnet = [
        t(a, vocab.P_WORD, vocab.word("tea")) + t(b, vocab.P_WORD, vocab.word("drink")),
        t(edge, vocab.P_EDGE_SUBJECT, a) + t(edge, vocab.P_EDGE_OBJECT, b)
        + t(edge, vocab.P_EDGE_RELATION, vocab.conceptnet_relation("IsA"))
        + t(edge, vocab.P_WEIGHT, ntriples.literal("3.5", datatype=vocab.XSD_DOUBLE)),
        t(edge, vocab.P_WEIGHT, ntriples.literal("1.0", datatype=vocab.XSD_DOUBLE)),  # a second source's weight
    ]
    return conceptnet + wordnet


def test_the_tap_keeps_each_triple_once_with_literals_unescaped():
    tap = PredicateTap(ppr.graph_predicates())
    for chunk in _chunks():
        tap(chunk)
    tea = vocab.synset("tea.n.01")
    assert list(tap.pairs(vocab.wordnet_relation("hypernym"))) == [(tea, vocab.synset("beverage.n.01"))]
    [(subject, gloss)] = tap.pairs(vocab.SKOS_DEFINITION)
    assert subject == tea and gloss == 'a "beverage" made by steeping\ntea leaves \\ in water\u2028(hot)'
    assert sorted(w for _, w in tap.pairs(vocab.P_WEIGHT)) == ["1.0", "3.5"]


def test_the_graph_from_the_tap_is_the_graph_from_the_store():
    chunks = _chunks()
    db = ox.Store()
    db.bulk_load("".join(chunks).encode("utf-8"), ox.RdfFormat.N_TRIPLES)
    memory = SemanticMemory(location="memory", manifest={}, db=db)
    tap = PredicateTap(ppr.graph_predicates())
    for chunk in chunks:
        tap(chunk)
    from_store, from_tap = ppr.build_graph(memory), ppr.build_graph(memory, tap.pairs)
    # The same nodes with the same numbers - in IRI order, whatever order the triples came in -
    # and the same matrix, entry for entry.
    names = sorted(from_store.index, key=from_store.index.__getitem__)
    assert names == sorted(from_tap.index, key=from_tap.index.__getitem__) == sorted(names)
    assert abs(from_tap.spread - from_store.spread).max() == 0.0
    assert from_store.spread.nnz > 6  # senses, the hypernym, gloss words and the weighted edge all linked
    assert from_tap.word_senses(vocab.word("tea")) == from_store.word_senses(vocab.word("tea")) != []
