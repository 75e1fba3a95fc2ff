"""Neighbourhoods for the Jaccard measures, until ``htask.ontology.neighbours`` provides them.

:mod:`htask.ontology.similarity` asks ``htask.ontology.neighbours`` (the store
helper's module, the project's one definition of N(term)) first; this module
is used only while that one is absent, and follows the same rules as far as
they are known:

* the seeds of a word are all its WordNet synsets (through its senses) and its
  ConceptNet concept; the seeds of an object category are the synset and
  concept ``objects.ttl`` names;
* N(term) = the seeds plus every node one relation away from a seed, over the
  relations the relation table marks ``neighbourhood=True`` (WordNet's lexical
  pointers between senses are lifted to their synsets; ConceptNet's negated
  relations never count);
* each member's weight is the number of (seed, relation) paths reaching it,
  which only ``weighted-jaccard`` uses.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from typing import TYPE_CHECKING

from htask.ontology import relations, vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory


@lru_cache(maxsize=1)
def _predicates() -> tuple[frozenset[str], frozenset[str], frozenset[str]]:
    synset_level = frozenset(r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "synset")
    sense_level = frozenset(r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "sense")
    conceptnet = frozenset(r.predicate for r in relations.CONCEPTNET_RELATIONS if r.neighbourhood and not r.negated)
    return synset_level, sense_level, conceptnet


def _objects(db, subject: str, predicate: str) -> list[str]:  # noqa: ANN001 - pyoxigraph.Store
    import pyoxigraph as ox

    return [q.object.value for q in db.quads_for_pattern(ox.NamedNode(subject), ox.NamedNode(predicate), None, None)]


def _subjects(db, predicate: str, obj: str) -> list[str]:  # noqa: ANN001
    import pyoxigraph as ox

    return [q.subject.value for q in db.quads_for_pattern(None, ox.NamedNode(predicate), ox.NamedNode(obj), None)]


def of_word(memory: SemanticMemory, word: str) -> dict[str, float] | None:
    """N(word), or None when the store knows neither a WordNet lemma nor a ConceptNet concept for it."""
    db = memory.db
    if db is None:
        raise NotImplementedError("endpoint neighbourhoods come with htask.ontology.neighbours")
    senses = _subjects(db, vocab.P_WORD, vocab.word(word))
    synsets = [s for sense in senses for s in _objects(db, sense, vocab.P_SYNSET)]
    concept = vocab.concept(word)
    concepts = [concept] if _has_edges(db, concept) else []
    if not synsets and not concepts:
        return None
    return of_concepts(memory, synsets, concepts, senses=senses)


def _has_edges(db, concept: str) -> bool:  # noqa: ANN001
    import pyoxigraph as ox

    node = ox.NamedNode(concept)
    for _ in db.quads_for_pattern(None, ox.NamedNode(vocab.P_EDGE_SUBJECT), node, None):
        return True
    for _ in db.quads_for_pattern(None, ox.NamedNode(vocab.P_EDGE_OBJECT), node, None):
        return True
    return False


def of_concepts(memory: SemanticMemory, synsets: Iterable[str], concepts: Iterable[str],
                senses: Iterable[str] | None = None) -> dict[str, float]:
    """N of given synset and concept IRIs (their senses are looked up when not given)."""
    import pyoxigraph as ox

    db = memory.db
    assert db is not None
    synset_level, sense_level, conceptnet = _predicates()
    found: dict[str, float] = {}

    def add(node: str) -> None:
        found[node] = found.get(node, 0.0) + 1.0

    synsets = list(dict.fromkeys(synsets))
    for s in synsets:
        add(s)
        for q in db.quads_for_pattern(ox.NamedNode(s), None, None, None):
            if q.predicate.value in synset_level:
                add(q.object.value)
        own_senses = _subjects(db, vocab.P_SYNSET, s)
        for sense in own_senses:
            for q in db.quads_for_pattern(ox.NamedNode(sense), None, None, None):
                if q.predicate.value in sense_level:
                    for target in _objects(db, q.object.value, vocab.P_SYNSET):
                        add(target)
    for c in dict.fromkeys(concepts):
        add(c)
        node = ox.NamedNode(c)
        for role, other in ((vocab.P_EDGE_SUBJECT, vocab.P_EDGE_OBJECT), (vocab.P_EDGE_OBJECT, vocab.P_EDGE_SUBJECT)):
            for q in db.quads_for_pattern(None, ox.NamedNode(role), node, None):
                edge = q.subject.value
                rel = _objects(db, edge, vocab.P_EDGE_RELATION)
                if rel and rel[0] in conceptnet:
                    for target in _objects(db, edge, other):
                        add(target)
    return found
