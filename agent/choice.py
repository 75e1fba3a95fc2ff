"""Skill choice: the paper's Algorithm 1, and the understanding it completes.

Given the scores of the utterance's words against the objects on the table,
the best-scoring object picks the skill whose recipe uses it.  Objects that no
skill uses (the paper's teapot) are skipped and the next best object is
tried.  Ties are broken by the order the scores were given in, so the choice
is deterministic.

The paper reports each item's score as its share of the row ("Tea 30.64%"):
:func:`shares` gives those, and the choice's ``confidence`` is the chosen
object's share of its word's row.  A score of ``None`` means the word is not
in the semantic memory; it never takes part in a choice.

:func:`understand` is the whole understanding of a remark: the lingual
perception and scores of :func:`htask.ontology.pipeline.perceive`, then this
choice (the ontology scores, the agent chooses).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from htask.core.errors import UsageError
from htask.agent.contrast import contrast_start
from htask.ontology.pipeline import CONTEXT_WORD, ScoredPair, Understanding, perceive, shares
from htask.ontology.properties import properties_of
from htask.ontology.similarity import DEFAULT_MEASURE

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.similarity import Scorer
    from htask.ontology.store import SemanticMemory
    from htask.recipes.scene import Scene

__all__ = ["Choice", "ScoredPair", "choose", "shares", "skill_of", "understand"]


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


def understand(
    utterance: str,
    scene: Scene,
    memory: SemanticMemory,
    *,
    measure: str = DEFAULT_MEASURE,
    scorer: Scorer | None = None,
    uses: Mapping[str, Sequence[str]] | None = None,
) -> Understanding:
    """Perceive and score ``utterance`` on ``scene`` (:func:`htask.ontology.pipeline.perceive`), then choose.

    ``uses`` (skill -> categories, :func:`htask.ontology.objects.skill_uses` of
    the recipes) is required: the ontology does not load recipes itself.  With
    ``ppr`` Algorithm 1 chooses over the walk from the whole utterance (the
    word ``(utterance)``), with the set measures over the per-word pairs, as
    the paper's.  The content words' and the skills' ConceptNet properties
    (:mod:`htask.ontology.properties`) come with it, for the decision.
    """
    if uses is None:
        raise UsageError("understand() needs uses: skill_uses(recipes) of the recipes the robot knows")
    perceived = perceive(utterance, scene, memory, measure=measure, scorer=scorer, focus=contrast_start)
    pairs = [p for p in perceived.pairs if p.word == CONTEXT_WORD] or list(perceived.pairs)
    words = [w.lemma for w in perceived.analysis.words] + sorted(uses)
    return replace(perceived, choice=choose(pairs, uses), properties=properties_of(memory, words))
