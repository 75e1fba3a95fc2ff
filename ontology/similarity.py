"""Similarity of words to object categories: the paper's Jaccard index and better-founded measures.

Measures (``--measure``):

``jaccard`` (default, the paper's equation (1))
    S(W, I) = |N(W) ∩ N(I)| / |N(W) ∪ N(I)|, with N the neighbourhood that
    :mod:`htask.ontology.neighbours` defines (and ``docs/semantic-memory.md``
    documents).  An object category ``objects.ttl`` lists is looked up as a
    noun (its senses of other parts of speech are not the object); any other
    word given with ``--items`` is looked up like a row word.

``weighted-jaccard``
    The same neighbourhoods with each member's weight from
    :mod:`htask.ontology.neighbours` (1 for WordNet, the ConceptNet edge
    weight otherwise): S = Σ min(wW, wI) / Σ max(wW, wI) (Ružička).

``ppr``
    Personalized PageRank (Agirre et al. 2009): the cosine of the two terms'
    walk distributions over the whole store graph, glosses included
    (:mod:`htask.ontology.ppr`).  It sees relatedness beyond the overlap of
    two small neighbourhoods.

A word the store does not know has no neighbourhood: its score is ``None``
("unknown"), never 0, so that "unknown" and "unrelated" stay different.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from htask.core.errors import UsageError, check_choice
from htask.ontology import vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory

MEASURES = ("jaccard", "weighted-jaccard", "ppr")
DEFAULT_MEASURE = "ppr"
MEASURE_HELP = "ppr (default: personalized PageRank), jaccard (the paper's equation 1) or weighted-jaccard."


def check_measure(measure: str) -> None:
    """The one-line error for a measure that is not one of :data:`MEASURES`."""
    check_choice("measure", measure, MEASURES)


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


# --------------------------------------------------------------------------- tables


@dataclass(frozen=True)
class ScoreRow:
    """One word's scores against every item (None for all when the word is unknown)."""

    word: str
    scores: dict[str, float | None]
    best: str | None
    unknown: bool = False

    def to_json(self, digits: int = 6) -> dict[str, Any]:
        doc: dict[str, Any] = {
            "word": self.word,
            "scores": {k: (None if v is None else round(v, digits)) for k, v in self.scores.items()},
            "best": self.best,
        }
        if self.unknown:
            doc["unknown"] = True
        return doc


@dataclass(frozen=True)
class ScoreTable:
    """The paper's Table 1 layout: rows are words, columns are item categories."""

    measure: str
    items: tuple[str, ...]
    rows: tuple[ScoreRow, ...]
    unknown_items: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"measure": self.measure, "items": list(self.items),
                               "rows": [r.to_json() for r in self.rows]}
        if self.unknown_items:
            doc["unknown_items"] = list(self.unknown_items)
        return doc


def best_item(scores: Mapping[str, float | None]) -> str | None:
    """The highest-scoring item (first of equals, in column order); None when nothing scores above 0."""
    best, top = None, 0.0
    for item, s in scores.items():
        if s is not None and s > top:
            best, top = item, s
    return best


# --------------------------------------------------------------------------- the scorer


@dataclass(frozen=True)
class Term:
    """What gets scored: a word, or an object category resolved to its concepts."""

    text: str
    synsets: tuple[str, ...] = ()  # NLTK names, when objects.ttl names the sense
    concepts: tuple[str, ...] = ()  # ConceptNet texts
    pos: str | None = None  # a word's part of speech in its sentence (n/v/a): only those senses are walked


class Scorer:
    """Scores words against items with one measure over one open store.

    Item neighbourhoods (or walks) are computed once per scorer and kept, since
    a scene's items are scored against every word of every utterance.
    """

    def __init__(self, memory: SemanticMemory, measure: str = DEFAULT_MEASURE) -> None:
        check_measure(measure)
        self.memory = memory
        self.measure = measure
        self._profiles: dict[tuple[str, Term], Any] = {}
        self._background: Any = None

    # -- terms

    def item_term(self, category: str) -> Term:
        from htask.ontology.objects import load_object_concepts

        concept = load_object_concepts().get(category)
        if concept is None:
            return Term(vocab.normalise_word(category))
        return Term(category, (concept.synset,) if concept.synset else (),
                    (concept.concept,) if concept.concept else ())

    @staticmethod
    def word_term(word: str, pos: str | None = None) -> Term:
        """A word to score; with ``pos`` (the part of speech its sentence gives) only those senses count."""
        return Term(vocab.normalise_word(word), pos=pos)

    # -- profiles: whatever a measure compares (a set, a weighted set, a walk)
    #
    # The set measures compare the same neighbourhood on both sides.  ``ppr``
    # keeps different things of a row (word) and a column (item) walk - see
    # :mod:`htask.ontology.walk_scoring` - so profiles are asked for by role.

    def row_profile(self, term: Term) -> Any:
        """What a row word contributes; None when the store does not know it."""
        key = ("row", term)
        if key not in self._profiles:
            if self.measure == "ppr":
                from htask.ontology import ppr, walk_scoring

                self._profiles[key] = walk_scoring.word_walk(ppr.load_graph(self.memory), self.seeds(term))
            else:
                self._profiles[key] = self._neighbourhood(term)
        return self._profiles[key]

    def forget_row(self, term: Term) -> None:
        """Drop a row word's kept profile: a caller scoring thousands of words once each keeps memory flat."""
        self._profiles.pop(("row", term), None)

    def column_profile(self, term: Term) -> Any:
        """What a column item contributes; None when the store does not know it."""
        if self.measure != "ppr":
            return self.row_profile(term)
        key = ("column", term)
        if key not in self._profiles:
            self.preload(columns=[term])
        return self._profiles[key]

    def seeds(self, term: Term) -> dict[str, float]:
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
            graph = ppr.load_graph(self.memory)  # it carries every word's senses and tag counts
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

    def _neighbourhood(self, term: Term) -> dict[str, float] | None:
        """N(term) as :mod:`htask.ontology.neighbours` defines it; object categories as nouns."""
        from htask.ontology import neighbours

        pos = "n" if (term.synsets or term.concepts) else None
        found = neighbours.neighbourhood(self.memory, term.text, pos)
        if not found.known:
            return None
        return dict(found.weights)

    def compare(self, row: Any, column: Any) -> float | None:
        """The measure between a row profile and a column profile; None when either is unknown."""
        if row is None or column is None:
            return None
        if self.measure == "ppr":
            from htask.ontology import walk_scoring

            return walk_scoring.cosine(row, column)
        if self.measure == "weighted-jaccard":
            return weighted_jaccard(row, column)
        return jaccard(set(row), set(column))

    def preload(self, rows: Sequence[Term] = (), columns: Sequence[Term] = ()) -> None:
        """Compute many profiles at once (``ppr`` runs the item walks as one matrix product)."""
        for term in rows:
            self.row_profile(term)
        if self.measure != "ppr":
            for term in columns:
                self.row_profile(term)
            return
        todo = [t for t in dict.fromkeys(columns) if ("column", t) not in self._profiles]
        if not todo:
            return
        from htask.ontology import ppr, walk_scoring

        graph = ppr.load_graph(self.memory)
        walks = walk_scoring.item_walks(self.memory, graph, [self.seeds(t) for t in todo],
                                        persist=[bool(t.synsets or t.concepts) for t in todo])
        for term, walk in zip(todo, walks):
            self._profiles[("column", term)] = walk

    def context_walk(self, words: Mapping[str | Term, float]) -> Any:
        """``ppr`` only: the walk from several words (text or :class:`Term`) at once, each with a seed weight;
        None when none is known."""
        from htask.ontology import walk_scoring

        return walk_scoring.combine([(weight, self.row_profile(w if isinstance(w, Term) else self.word_term(w)))
                                     for w, weight in words.items()])

    def scores(self, row: Any, items: Sequence[Term]) -> dict[str, float | None]:
        """The measure between one row profile (a word's, or a whole remark's walk) and each item."""
        return {item.text: self.compare(row, self.column_profile(item)) for item in items}

    def lifts(self, row: Any, items: Sequence[Term],
              cosines: Mapping[str, float | None] | None = None) -> dict[str, float | None]:
        """``ppr`` only: each item's cosine with ``row`` over what chance pairing predicts.

        See :mod:`htask.ontology.background`: 1 is an unrelated pair; the
        policy compares the chosen object's lift with random remarks'.
        ``cosines`` (item text -> cosine) are :meth:`scores` of ``row`` when
        the caller has them already.
        """
        if self.measure != "ppr":
            raise UsageError(f"lifts need the ppr measure, not {self.measure}")
        if row is None:
            return {item.text: None for item in items}
        cosines = self.scores(row, items) if cosines is None else cosines
        background = self.background()
        word_base = background.word_baseline(row)
        bases = self.item_baselines(items)
        return {item.text: None if bases[item.text] is None else
                background.lift(cosines[item.text], word_base, bases[item.text])  # type: ignore[arg-type]
                for item in items}

    def item_baselines(self, items: Sequence[Term]) -> dict[str, float | None]:
        """``ppr`` only: each item's mean cosine with a random word, the item's margin of the lift (kept).

        Work per scene, not per remark: a session computes it once per item,
        as it computes the item walks once.
        """
        background = self.background()
        out: dict[str, float | None] = {}
        for item in items:
            key = ("baseline", item)
            if key not in self._profiles:
                column = self.column_profile(item)
                self._profiles[key] = None if column is None else background.item_baseline(column)
            out[item.text] = self._profiles[key]
        return out

    def background(self) -> Any:
        """``ppr`` only: the store's :class:`~htask.ontology.background.Background` (cached on disk)."""
        if self._background is None:
            from htask.ontology import background, ppr

            graph = ppr.load_graph(self.memory)
            self._background = background.load_background(self.memory, graph,
                                                          lambda word: self.seeds(self.word_term(word)))
        return self._background

    # -- the table

    def score_terms(self, word: Term, items: Sequence[Term]) -> dict[str, float | None]:
        return self.scores(self.row_profile(word), items)

    def table(self, words: Sequence[str], items: Sequence[str]) -> ScoreTable:
        """Score every word against every item (the paper's Table 1 layout)."""
        item_terms = [self.item_term(i) for i in items]
        word_terms = [self.word_term(w) for w in words]
        self.preload(rows=word_terms, columns=item_terms)
        unknown_items = tuple(i for i, t in zip(items, item_terms) if self.column_profile(t) is None)
        rows = []
        for word, term in zip(words, word_terms):
            profile = self.row_profile(term)
            if profile is None:
                rows.append(ScoreRow(word, {i: None for i in items}, None, unknown=True))
                continue
            scores = {col: self.compare(profile, self.column_profile(t)) for col, t in zip(items, item_terms)}
            scores = {k: (None if v is None else _clean(v)) for k, v in scores.items()}
            rows.append(ScoreRow(word, scores, best_item(scores)))
        return ScoreTable(self.measure, tuple(items), tuple(rows), unknown_items)


def _pos_letter(pos: str) -> str:
    """WordNet's satellite adjectives (``s``) are adjectives (``a``)."""
    return "a" if pos == "s" else pos


def _clean(value: float) -> float:
    """Guard against NaN/inf from degenerate vectors; scores are in [0, 1]."""
    if not math.isfinite(value):
        return 0.0
    return min(max(value, 0.0), 1.0)
