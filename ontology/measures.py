"""The similarity measures behind one protocol, so the scorer never asks which measure it holds.

A :class:`Measure` turns a row word and a column item into *profiles* (a set,
a weighted set, a walk: whatever it compares), compares two of them, may
merge several words heard together into one profile, and may know what chance
pairing predicts (the ``ppr`` background of the policy's lift).  The scorer
(:class:`htask.ontology.similarity.Scorer`) caches profiles and lays out
tables; everything that differs between measures is here.

* :class:`SetMeasure` - ``jaccard`` (the paper's equation 1) and
  ``weighted-jaccard`` (Ružička): the two terms' neighbourhoods
  (:mod:`htask.ontology.neighbours`), the same on both sides.
* :class:`WalkMeasure` - ``ppr``: personalized PageRank walks over the store
  graph (:mod:`htask.ontology.ppr`), a word and an item keeping different
  parts of theirs (:mod:`htask.ontology.ppr_profiles`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from htask.ontology import vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.background import Background
    from htask.ontology.store import SemanticMemory


# --------------------------------------------------------------------------- pure measures


def jaccard(a: set[str] | frozenset[str], b: set[str] | frozenset[str]) -> float:
    """|a ∩ b| / |a ∪ b|; 0 for two empty sets."""
    union = len(a | b)
    return len(a & b) / union if union else 0.0


def weighted_jaccard(a: Mapping[str, float], b: Mapping[str, float]) -> float:
    """Ružička similarity Σ min / Σ max over the union of keys (Jaccard when all weights are 1)."""
    keys = a.keys() | b.keys()
    top = sum(min(a.get(k, 0.0), b.get(k, 0.0)) for k in keys)
    bottom = sum(max(a.get(k, 0.0), b.get(k, 0.0)) for k in keys)
    return top / bottom if bottom > 0 else 0.0


def cosine(a: Any, b: Any) -> float:
    """Cosine of two numpy vectors; 0 when either is all zeros."""
    import numpy as np

    na, nb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if na == 0 or nb == 0:
        return 0.0
    return float(a @ b) / (na * nb)


# --------------------------------------------------------------------------- terms


@dataclass(frozen=True)
class Term:
    """What gets scored: a word, or an object category resolved to its concepts."""

    text: str
    synsets: tuple[str, ...] = ()  # NLTK names, when objects.ttl names the sense
    concepts: tuple[str, ...] = ()  # ConceptNet texts
    pos: str | None = None  # a word's part of speech in its sentence (n/v/a): only those senses are walked


def walk_seeds(memory: SemanticMemory, term: Term) -> dict[str, float]:
    """Where a term's walk restarts (IRI -> mass, summing to 1).

    An object category restarts at the synset and concept ``objects.ttl``
    names: the robot knows which sense its object is.  A word's sense is
    not known, so it restarts at all its synsets, each weighted by how often
    WordNet's sense-tagged corpora use it, plus one (Laplace smoothing, so
    an untagged sense keeps a share): "cold" is mostly the temperature, far
    less often the virus, hardly ever "lacking originality".  When the word
    is also a ConceptNet concept, that concept gets as much mass as all the
    synsets together: the two sources are trusted alike.

    With ``term.pos`` (the part of speech the sentence gives the word) only
    the senses of that part of speech restart the walk - unless WordNet has
    none of them, when the tagger is the likelier to be wrong and every
    sense counts - and the part-of-speech-less ConceptNet concept keeps the
    share of the word's tagged uses that part of speech has (see the
    comment below; docs/tagger.md).
    """
    from htask.ontology import ppr

    if term.synsets or term.concepts:
        seeds = {vocab.synset(s): 1.0 for s in term.synsets}
        seeds.update({vocab.concept(c): 1.0 for c in term.concepts})
    else:
        graph = ppr.load_graph(memory)  # it carries every word's senses and tag counts
        seeds = {}
        every = 0.0
        senses = graph.word_senses(vocab.word(term.text))
        pos = term.pos if any(_pos_letter(vocab.synset_parts(s)[1]) == term.pos for s, _ in senses) else None
        for synset, count in senses:
            every += count + 1.0
            if pos is not None and _pos_letter(vocab.synset_parts(synset)[1]) != pos:
                continue
            seeds[synset] = seeds.get(synset, 0.0) + count + 1.0
        if vocab.concept(term.text) in graph.index:
            # ConceptNet 4's concepts carry no part of speech.  The rule: a concept is the
            # word in its usual reading, so it is trusted in proportion to how often the
            # word is used in the sentence's part of speech (WordNet's tag counts, plus
            # one per sense): "jam" said as a verb brings the concept (mostly the fruit
            # spread) at the verb's share of the word's uses only.
            share = (sum(seeds.values()) / every) if (pos is not None and every) else 1.0
            seeds[vocab.concept(term.text)] = (sum(seeds.values()) or 1.0) * share if share else 0.0
            if not seeds[vocab.concept(term.text)]:
                del seeds[vocab.concept(term.text)]
    total = sum(seeds.values())
    return {iri: w / total for iri, w in seeds.items()} if total else {}


def _pos_letter(pos: str) -> str:
    """WordNet's satellite adjectives (``s``) are adjectives (``a``)."""
    return "a" if pos == "s" else pos


# --------------------------------------------------------------------------- the protocol


class Measure(Protocol):
    """What a similarity measure does; profiles are None for a term the store does not know."""

    name: str

    def row(self, term: Term) -> Any:
        """A row word's profile."""
        ...

    def columns(self, terms: Sequence[Term]) -> list[Any]:
        """Column items' profiles, computed together (a measure may batch them)."""
        ...

    def compare(self, row: Any, column: Any) -> float:
        """The measure between two known profiles."""
        ...

    def combine(self, rows: Sequence[tuple[float, Any]]) -> Any:
        """One profile for several words heard together (weight, profile), or None when the
        measure compares one word at a time (the paper's Algorithm 1)."""
        ...

    def background(self) -> Background | None:
        """What chance pairing predicts (the lift's margins), or None when the measure has none."""
        ...


class SetMeasure:
    """``jaccard`` / ``weighted-jaccard``: the same neighbourhood on both sides, as sets or weighted sets."""

    def __init__(self, memory: SemanticMemory, name: str, pairwise: Callable[[Any, Any], float]) -> None:
        self.memory = memory
        self.name = name
        self._pairwise = pairwise

    def row(self, term: Term) -> dict[str, float] | None:
        """N(term) as :mod:`htask.ontology.neighbours` defines it; object categories as nouns."""
        from htask.ontology import neighbours

        pos = "n" if (term.synsets or term.concepts) else None
        found = neighbours.neighbourhood(self.memory, term.text, pos)
        if not found.known:
            return None
        return dict(found.weights)

    def columns(self, terms: Sequence[Term]) -> list[Any]:
        return [self.row(term) for term in terms]

    def compare(self, row: Any, column: Any) -> float:
        return self._pairwise(row, column)

    def combine(self, rows: Sequence[tuple[float, Any]]) -> None:
        return None

    def background(self) -> None:
        return None


class WalkMeasure:
    """``ppr``: a word keeps its seeds and pushed walk, an item its field (:mod:`htask.ontology.ppr_profiles`)."""

    name = "ppr"

    def __init__(self, memory: SemanticMemory) -> None:
        self.memory = memory
        self._background: Background | None = None

    def row(self, term: Term) -> Any:
        from htask.ontology import ppr, ppr_profiles

        return ppr_profiles.word_walk(ppr.load_graph(self.memory), walk_seeds(self.memory, term))

    def columns(self, terms: Sequence[Term]) -> list[Any]:
        """The item walks as one matrix product; object categories' fields are kept on disk."""
        from htask.ontology import ppr, ppr_profiles

        graph = ppr.load_graph(self.memory)
        return ppr_profiles.item_walks(self.memory, graph, [walk_seeds(self.memory, t) for t in terms],
                                       persist=[bool(t.synsets or t.concepts) for t in terms])

    def compare(self, row: Any, column: Any) -> float:
        from htask.ontology import ppr_profiles

        return ppr_profiles.cosine(row, column)  # type: ignore[return-value]  (both known)

    def combine(self, rows: Sequence[tuple[float, Any]]) -> Any:
        from htask.ontology import ppr_profiles

        return ppr_profiles.combine(list(rows))

    def background(self) -> Background:
        """The store's :class:`~htask.ontology.background.Background` (cached on disk)."""
        if self._background is None:
            from htask.ontology import background, ppr

            self._background = background.load_background(
                self.memory, ppr.load_graph(self.memory), lambda word: walk_seeds(self.memory, Term(vocab.normalise_word(word))))
        return self._background


MEASURE_TYPES: dict[str, Callable[[SemanticMemory], Measure]] = {
    "jaccard": lambda memory: SetMeasure(memory, "jaccard", lambda a, b: jaccard(set(a), set(b))),
    "weighted-jaccard": lambda memory: SetMeasure(memory, "weighted-jaccard", weighted_jaccard),
    "ppr": WalkMeasure,
}
"""Measure name -> how to make it for a store (``--measure``)."""
