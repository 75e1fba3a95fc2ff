"""Skill choice: the paper's Algorithm 1.

Given the scores of the utterance's words against the objects on the table,
the best-scoring object picks the skill whose recipe uses it.  Objects that no
skill uses (the paper's teapot) are skipped and the next best object is
tried.  Ties are broken by the order the scores were given in, so the choice
is deterministic.

The paper reports each item's score as its share of the row ("Tea 30.64%"):
:func:`shares` gives those, and the choice's ``confidence`` is the chosen
object's share of its word's row.  A score of ``None`` means the word is not
in the semantic memory; it never takes part in a choice.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field


@dataclass(frozen=True)
class ScoredPair:
    """The similarity of one utterance word (or term) to one object category."""

    word: str
    item: str
    score: float | None


@dataclass(frozen=True)
class Choice:
    """What Algorithm 1 decided, and why."""

    chosen_object: str | None
    skill: str | None
    confidence: float
    word: str | None = None
    score: float | None = None
    skipped: tuple[str, ...] = field(default=())
    reason: str = ""


def shares(row: Mapping[str, float | None]) -> dict[str, float]:
    """Each known item's share of the row's total score (0..1); all 0 when the row sums to 0."""
    known = {item: s for item, s in row.items() if s is not None}
    total = sum(known.values())
    return {item: (s / total if total > 0 else 0.0) for item, s in known.items()}


def skill_of(uses: Mapping[str, Sequence[str]]) -> dict[str, str]:
    """Object category -> the (first, by skill id) skill whose recipe uses it."""
    owner: dict[str, str] = {}
    for skill in sorted(uses):
        for category in uses[skill]:
            owner.setdefault(category, skill)
    return owner


def choose(pairs: Sequence[ScoredPair], uses: Mapping[str, Sequence[str]]) -> Choice:
    """Algorithm 1 over ``pairs``: best pair first, skipping objects no skill uses."""
    owner = skill_of(uses)
    ranked = sorted(
        (p for p in pairs if p.score is not None),
        key=lambda p: -p.score,  # type: ignore[operator]
    )  # sorted is stable: equal scores keep their given order
    if not ranked:
        return Choice(None, None, 0.0, reason="no word of the utterance is in the semantic memory")
    skipped: list[str] = []
    for pair in ranked:
        if pair.score is None or pair.score <= 0:
            break
        skill = owner.get(pair.item)
        if skill is None:
            if pair.item not in skipped:
                skipped.append(pair.item)
            continue
        row = {p.item: p.score for p in pairs if p.word == pair.word}
        confidence = shares(row).get(pair.item, 0.0)
        return Choice(pair.item, skill, confidence, pair.word, pair.score, tuple(skipped),
                      reason=f"'{pair.word}' is closest to {pair.item}, which the {skill} skill uses")
    if skipped:
        return Choice(None, None, 0.0, skipped=tuple(skipped),
                      reason="the related objects are used by no skill: " + ", ".join(skipped))
    return Choice(None, None, 0.0, reason="no object on the table is related to the utterance")
