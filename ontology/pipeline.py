"""The understanding pipeline as one library call: analysis -> scores -> choice.

``htask say`` calls :func:`understand`; so does the end-to-end path that hands
the chosen skill to the robot.  Nothing here prints.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from htask.core.errors import UsageError
from htask.ontology.analysis import Analysis, analyze
from htask.ontology.choice import Choice, ScoredPair, choose, shares
from htask.ontology.similarity import DEFAULT_MEASURE, Scorer

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory
    from htask.recipes.scene import Scene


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
    choice: Choice
    unknown_words: tuple[str, ...]
    lifts: dict[str, float | None] = field(default_factory=dict)  # ppr: item -> lift of the utterance walk
    word_lifts: dict[str, dict[str, float]] = field(default_factory=dict)  # ppr: lemma -> item -> its own walk's best lift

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


def understand(
    utterance: str,
    scene: Scene,
    memory: SemanticMemory,
    *,
    measure: str = DEFAULT_MEASURE,
    scorer: Scorer | None = None,
    uses: Mapping[str, Sequence[str]] | None = None,
) -> Understanding:
    """Analyse ``utterance``, score its content words against ``scene``'s items, choose a skill.

    A content word with several terms (``thirsty`` and ``thirst``) is scored by
    each term and keeps, per item, the best; the term that gave the word's top
    score is reported in ``terms``.  ``uses`` (skill -> categories,
    :func:`htask.ontology.objects.skill_uses` of the recipes) is required for a
    choice: the ontology does not load recipes itself.  With ``ppr`` the choice uses one walk seeded by
    all content words together (reported as the word ``(utterance)``); the
    set measures choose over the per-word pairs, as the paper's Algorithm 1.
    """
    if uses is None:
        raise UsageError("understand() needs uses: skill_uses(recipes) of the recipes the robot knows")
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
    choice_pairs = pairs
    lifts: dict[str, float | None] = {}
    if scorer.measure == "ppr" and chosen_terms:
        # A walk can start from the whole remark at once (UKB's context
        # personalisation): each content word's terms share one word's mass, so
        # a generic verb ("make") cannot outvote the word that carries the need.
        seeds: dict[Any, float] = {}
        for word in analysis.words:
            for text in word.terms:
                term = word_terms[text]
                seeds[term] = seeds.get(term, 0.0) + 1.0 / (len(word.terms) * len(analysis.words))
        walk = scorer.context_walk(seeds)
        row = scorer.scores(walk, item_terms)
        choice_pairs = [ScoredPair(CONTEXT_WORD, name, row[term.text]) for name, term in zip(items, item_terms)]
        pairs.extend(choice_pairs)
        # How much more related than chance: what the policy weighs (htask.ontology.background).
        by_term = scorer.lifts(walk, item_terms, cosines=row)
        lifts = {name: by_term[term.text] for name, term in zip(items, item_terms)}
    choice = choose(choice_pairs, uses)
    return Understanding(analysis, items, scorer.measure, tuple(pairs), chosen_terms, choice, tuple(unknown), lifts,
                         word_lifts)
