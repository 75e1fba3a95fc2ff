"""Similarity of words to object categories: the paper's Jaccard index and better-founded measures.

Measures (``--measure``; each implements :class:`htask.ontology.measures.Measure`):

``ppr`` (default)
    Personalized PageRank (Agirre et al. 2009): the cosine of the two terms'
    walk distributions over the whole store graph, glosses included
    (:mod:`htask.ontology.ppr`).  It sees relatedness beyond the overlap of
    two small neighbourhoods.

``jaccard`` (the paper's equation (1))
    S(W, I) = |N(W) ∩ N(I)| / |N(W) ∪ N(I)|, with N the neighbourhood that
    :mod:`htask.ontology.neighbours` defines (and ``docs/semantic-memory.md``
    documents).  An object category ``objects.ttl`` lists is looked up as a
    noun (its senses of other parts of speech are not the object); any other
    word given with ``--items`` is looked up like a row word.

``weighted-jaccard``
    The same neighbourhoods with each member's weight from
    :mod:`htask.ontology.neighbours` (1 for WordNet, the ConceptNet edge
    weight otherwise): S = Σ min(wW, wI) / Σ max(wW, wI) (Ružička).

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
from htask.ontology.measures import MEASURE_TYPES, Measure, Term, cosine, jaccard, walk_seeds, weighted_jaccard

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.background import Background
    from htask.ontology.store import SemanticMemory

__all__ = ["DEFAULT_MEASURE", "MEASURES", "ScoreRow", "ScoreTable", "Scorer", "Term", "best_item", "check_measure",
           "cosine", "jaccard", "weighted_jaccard"]  # the pure measures and Term live in htask.ontology.measures

MEASURES = tuple(MEASURE_TYPES)
DEFAULT_MEASURE = "ppr"
MEASURE_HELP = "ppr (default: personalized PageRank), jaccard (the paper's equation 1) or weighted-jaccard."


def check_measure(measure: str) -> None:
    """The one-line error for a measure that is not one of :data:`MEASURES`."""
    check_choice("measure", measure, MEASURES)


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


class Scorer:
    """Scores words against items with one measure over one open store.

    Item profiles are computed once per scorer and kept, since a scene's items
    are scored against every word of every utterance.  What a profile is and
    how two compare is the measure's (:mod:`htask.ontology.measures`): a row
    (word) and a column (item) may keep different things, so profiles are
    asked for by role.
    """

    def __init__(self, memory: SemanticMemory, measure: str = DEFAULT_MEASURE) -> None:
        check_measure(measure)
        self.memory = memory
        self.measure = measure
        self._measure: Measure = MEASURE_TYPES[measure](memory)
        self._profiles: dict[tuple[str, Term], Any] = {}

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

    def seeds(self, term: Term) -> dict[str, float]:
        """Where a term's walk restarts (:func:`htask.ontology.measures.walk_seeds`)."""
        return walk_seeds(self.memory, term)

    # -- profiles: whatever the measure compares (a set, a weighted set, a walk)

    def row_profile(self, term: Term) -> Any:
        """What a row word contributes; None when the store does not know it."""
        key = ("row", term)
        if key not in self._profiles:
            self._profiles[key] = self._measure.row(term)
        return self._profiles[key]

    def forget_row(self, term: Term) -> None:
        """Drop a row word's kept profile: a caller scoring thousands of words once each keeps memory flat."""
        self._profiles.pop(("row", term), None)

    def column_profile(self, term: Term) -> Any:
        """What a column item contributes; None when the store does not know it."""
        key = ("column", term)
        if key not in self._profiles:
            self.preload(columns=[term])
        return self._profiles[key]

    def compare(self, row: Any, column: Any) -> float | None:
        """The measure between a row profile and a column profile; None when either is unknown."""
        if row is None or column is None:
            return None
        return self._measure.compare(row, column)

    def preload(self, rows: Sequence[Term] = (), columns: Sequence[Term] = ()) -> None:
        """Compute many profiles at once (``ppr`` runs the item walks as one matrix product)."""
        for term in rows:
            self.row_profile(term)
        todo = [t for t in dict.fromkeys(columns) if ("column", t) not in self._profiles]
        if todo:
            for term, profile in zip(todo, self._measure.columns(todo)):
                self._profiles[("column", term)] = profile

    def context_walk(self, words: Mapping[str | Term, float]) -> Any:
        """One profile for several words (text or :class:`Term`) heard together, each with a seed weight;
        None when none is known or the measure compares one word at a time (the set measures)."""
        return self._measure.combine([(weight, self.row_profile(w if isinstance(w, Term) else self.word_term(w)))
                                      for w, weight in words.items()])

    def scores(self, row: Any, items: Sequence[Term]) -> dict[str, float | None]:
        """The measure between one row profile (a word's, or a whole remark's walk) and each item."""
        return {item.text: self.compare(row, self.column_profile(item)) for item in items}

    def lifts(self, row: Any, items: Sequence[Term],
              cosines: Mapping[str, float | None] | None = None) -> dict[str, float | None]:
        """Each item's cosine with ``row`` over what chance pairing predicts (``ppr``: the measure with a background).

        See :mod:`htask.ontology.background`: 1 is an unrelated pair; the
        policy compares the chosen object's lift with random remarks'.
        ``cosines`` (item text -> cosine) are :meth:`scores` of ``row`` when
        the caller has them already.
        """
        background = self.background()
        if row is None:
            return {item.text: None for item in items}
        cosines = self.scores(row, items) if cosines is None else cosines
        word_base = background.word_baseline(row)
        bases = self.item_baselines(items)
        return {item.text: None if bases[item.text] is None else
                background.lift(cosines[item.text], word_base, bases[item.text])  # type: ignore[arg-type]
                for item in items}

    def item_baselines(self, items: Sequence[Term]) -> dict[str, float | None]:
        """Each item's mean cosine with a random word, the item's margin of the lift (kept).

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

    def background(self) -> Background:
        """The measure's :class:`~htask.ontology.background.Background`; a UsageError for a measure without one."""
        found = self._measure.background()
        if found is None:
            raise UsageError(f"lifts need the ppr measure, not {self.measure}")
        return found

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


def _clean(value: float) -> float:
    """Guard against NaN/inf from degenerate vectors; scores are in [0, 1]."""
    if not math.isfinite(value):
        return 0.0
    return min(max(value, 0.0), 1.0)
