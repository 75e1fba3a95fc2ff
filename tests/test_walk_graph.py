"""The walk graph links a ConceptNet phrase concept to the words it is made of (htask.ontology.ppr)."""

from __future__ import annotations

import pyoxigraph as ox

from htask.ontology import ntriples, ppr, vocab
from htask.ontology.store import SemanticMemory


def _memory() -> SemanticMemory:
    t = ntriples.triple
    s_tea = vocab.sense("tea.n.01", "tea")
    s_iced = vocab.sense("iced_tea.n.01", "iced_tea")
    triples = [
        t(s_tea, vocab.P_WORD, vocab.word("tea")), t(s_tea, vocab.P_SYNSET, vocab.synset("tea.n.01")),
        t(s_iced, vocab.P_WORD, vocab.word("iced_tea")), t(s_iced, vocab.P_SYNSET, vocab.synset("iced_tea.n.01")),
        t(vocab.concept("hot"), vocab.P_WORD, vocab.word("hot")),
        t(vocab.concept("cold"), vocab.P_WORD, vocab.word("cold")),
    ]
    edge = vocab.edge("sip_hot_tea MotivatedByGoal cold")
    triples += [
        t(edge, vocab.P_EDGE_SUBJECT, vocab.concept("sip_hot_tea")), t(edge, vocab.P_EDGE_OBJECT, vocab.concept("cold")),
        t(edge, vocab.P_EDGE_RELATION, vocab.conceptnet_relation("MotivatedByGoal")),
        t(edge, vocab.P_WEIGHT, ntriples.literal("1.0", datatype=vocab.XSD_DOUBLE)),
    ]
    db = ox.Store()
    db.bulk_load("".join(triples).encode("utf-8"), ox.RdfFormat.N_TRIPLES)
    return SemanticMemory(location="memory", manifest={}, db=db)


def test_a_phrase_concept_reaches_its_words_and_they_share_one_edge() -> None:
    graph = ppr.build_graph(_memory())
    phrase = graph.index[vocab.concept("sip_hot_tea")]
    row = graph.spread.getrow(phrase).toarray().ravel()
    hot, tea = graph.index[vocab.word("hot")], graph.index[vocab.word("tea")]
    cold = graph.index[vocab.concept("cold")]
    # "sip" is no word this store knows, so the phrase's one edge of weight is split between hot and tea.
    assert vocab.word("sip") not in graph.index
    assert row[hot] == row[tea] > 0 and abs(row[hot] + row[tea] - row[cold]) < 1e-12
    # And from the word, the walk can now step into the phrase, and on to what ConceptNet says of it.
    assert graph.spread[tea, phrase] > 0


def test_a_one_word_concept_gets_no_phrase_links() -> None:
    graph = ppr.build_graph(_memory())
    cold = graph.index[vocab.concept("cold")]
    neighbours = set(graph.spread.getrow(cold).indices)
    assert neighbours == {graph.index[vocab.word("cold")], graph.index[vocab.concept("sip_hot_tea")]}


def test_a_wordnet_compound_reaches_its_words() -> None:
    graph = ppr.build_graph(_memory())
    compound, tea = graph.index[vocab.word("iced_tea")], graph.index[vocab.word("tea")]
    # "iced" is no word of this store: the compound's one phrase edge goes to "tea" alone, beside its sense.
    assert graph.spread[compound, tea] > 0 and graph.spread[tea, compound] > 0
    assert set(graph.spread.getrow(compound).indices) == {tea, graph.index[vocab.synset("iced_tea.n.01")]}
