"""Perception as one library call: analysis -> scores (and, with ``ppr``, lifts).

The skill choice (the paper's Algorithm 1) is the agent's:
:func:`htask.agent.choice.understand` calls :func:`perceive` and fills in the
:class:`Understanding`'s ``choice``.  Nothing here prints.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from htask.ontology.analysis import Analysis, analyze
from htask.ontology.similarity import DEFAULT_MEASURE, Scorer

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory


class Scene(Protocol):
    """What the understanding reads of a scene: its item categories.

    A protocol, not ``htask.recipes.scene.Scene``, because ``ontology`` depends on
    ``core`` alone; a recipes scene satisfies it.
    """

    @property
    def categories(self) -> list[str]: ...


@dataclass(frozen=True)
class ScoredPair:
    """The similarity of one utterance word (or term) to one object category."""

    word: str
    item: str
    score: float | None


def shares(row: Mapping[str, float | None]) -> dict[str, float]:
    """Each known item's share of the row's total score (0..1); all 0 when the row sums to 0."""
    known = {item: s for item, s in row.items() if s is not None}
    total = sum(known.values())
    return {item: (s / total if total > 0 else 0.0) for item, s in known.items()}


CONTEXT_WORD = "(utterance)"
"""The ``word`` of the scores a walk from the whole utterance gives (``ppr`` only)."""


@dataclass(frozen=True)
class Understanding:
    """Everything the robot's decision rests on, in the order it was worked out."""

    analysis: Analysis
    items: tuple[str, ...]
    measure: str
    pairs: tuple[ScoredPair, ...]  # one per (content word, item); the word's best term's score
    terms: dict[str, str]  # content word lemma -> the term that scored it
    choice: Any  # htask.agent.choice.Choice: Algorithm 1's, once the agent has chosen (None from perceive)
    unknown_words: tuple[str, ...]
    lifts: dict[str, float | None] = field(default_factory=dict)  # ppr: item -> lift of the utterance walk
    word_lifts: dict[str, dict[str, float]] = field(default_factory=dict)  # ppr: lemma -> item -> its own walk's best lift
    properties: dict[str, frozenset[str]] = field(default_factory=dict)  # word -> ConceptNet's HasProperty objects

    @property
    def skill(self) -> str | None:
        return self.choice.skill

    def percentages(self) -> dict[str, dict[str, float]]:
        """The paper's normalised form: each word's row as percentages of its total."""
        rows: dict[str, dict[str, float | None]] = {}
        for p in self.pairs:
            rows.setdefault(p.word, {})[p.item] = p.score
        return {w: {i: round(100 * s, 2) for i, s in shares(row).items()} for w, row in rows.items()}

    def to_json(self) -> dict[str, Any]:
        return {
            "utterance": self.analysis.utterance,
            "words": [{"text": w.text, "lemma": w.lemma, "pos": w.pos} for w in self.analysis.words],
            "scores": [{"word": p.word, "item": p.item, "score": None if p.score is None else round(p.score, 6)}
                       for p in self.pairs],
            "chosen_object": self.choice.chosen_object,
            "skill": self.choice.skill,
            "confidence": round(self.choice.confidence, 4),
            "measure": self.measure,
            "terms": self.terms,
            "unknown_words": list(self.unknown_words),
            "reason": self.choice.reason,
            "lifts": {item: None if v is None else round(v, 4) for item, v in self.lifts.items()},
        }


def perceive(
    utterance: str,
    scene: Scene,
    memory: SemanticMemory,
    *,
    measure: str = DEFAULT_MEASURE,
    scorer: Scorer | None = None,
    focus: Callable[[Analysis], int] | None = None,
) -> Understanding:
    """Analyse ``utterance`` and score its content words against ``scene``'s items (``choice`` is None).

    A content word with several terms (``thirsty`` and ``thirst``) is scored by
    each term and keeps, per item, the best; the term that gave the word's top
    score is reported in ``terms``.  With ``ppr`` one more walk is seeded by
    all content words together (reported as the word ``(utterance)``), with
    its lifts, and each word's own walk gives its lifts (``word_lifts``).
    ``focus(analysis)``, when given, is the token index where the remark's point
    begins: only the content words from there on seed that walk ("I'm not
    peckish at all, just chilled to the bone" is about the chill).  The grammar
    of a point is the caller's; every word is still scored on its own.
    The choice is :func:`htask.agent.choice.understand`'s.
    """
    analysis = analyze(utterance)
    scorer = scorer or Scorer(memory, measure)
    items = tuple(scene.categories)
    item_terms = [scorer.item_term(i) for i in items]
    word_terms = {t: scorer.word_term(t, w.pos_of(t)) for w in analysis.words for t in w.terms}
    scorer.preload(rows=list(word_terms.values()), columns=item_terms)
    pairs: list[ScoredPair] = []
    chosen_terms: dict[str, str] = {}
    unknown: list[str] = []
    seen: set[str] = set()
    word_lifts: dict[str, dict[str, float]] = {}
    for word in analysis.words:
        if word.lemma in seen:
            continue
        seen.add(word.lemma)
        best_row: dict[str, float | None] = {i: None for i in items}
        best_term, best_top = None, -1.0
        for text in word.terms:
            row = scorer.score_terms(word_terms[text], item_terms)
            for item, s in row.items():
                if s is not None and (best_row[item] is None or s > best_row[item]):  # type: ignore[operator]
                    best_row[item] = s
            if scorer.measure == "ppr":
                # Each word's own lift (its walk alone), so one telling word is seen even when others dilute the remark's.
                own = scorer.lifts(scorer.row_profile(word_terms[text]), item_terms, cosines=row)
                mine = word_lifts.setdefault(word.lemma, {})
                for name, term in zip(items, item_terms):
                    v = own[term.text]
                    if v is not None and v > mine.get(name, float("-inf")):
                        mine[name] = v
            top = max((s for s in row.values() if s is not None), default=-1.0)
            if top > best_top:
                best_term, best_top = text, top
        if best_term is None:
            unknown.append(word.lemma)
        else:
            chosen_terms[word.lemma] = best_term
        pairs.extend(ScoredPair(word.lemma, item, best_row[item]) for item in items)
    lifts: dict[str, float | None] = {}
    # A walk can start from the whole remark at once (UKB's context personalisation):
    # each content word's terms share one word's mass, so a generic verb ("make")
    # cannot outvote the word that carries the need.  The set measures have no such
    # profile (context_walk gives None) and choose over the per-word pairs.
    start = focus(analysis) if focus is not None else 0
    seeding = [w for w, at in zip(analysis.words, analysis.word_positions()) if at is None or at >= start] \
        or list(analysis.words)
    seeds: dict[Any, float] = {}
    for word in seeding:
        for text in word.terms:
            term = word_terms[text]
            seeds[term] = seeds.get(term, 0.0) + 1.0 / (len(word.terms) * len(seeding))
    walk = scorer.context_walk(seeds) if chosen_terms else None
    if walk is not None:
        row = scorer.scores(walk, item_terms)
        pairs.extend(ScoredPair(CONTEXT_WORD, name, row[term.text]) for name, term in zip(items, item_terms))
        # How much more related than chance: what the policy weighs (htask.ontology.background).
        by_term = scorer.lifts(walk, item_terms, cosines=row)
        lifts = {name: by_term[term.text] for name, term in zip(items, item_terms)}
    return Understanding(analysis, items, scorer.measure, tuple(pairs), chosen_terms, None, tuple(unknown), lifts,
                         word_lifts)
