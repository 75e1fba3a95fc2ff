"""Knowing when not to act: a skill is started only when the evidence for it is clear.

This is the ``lift`` policy; the default decision is the calibrated one of
:mod:`htask.agent.decision` (docs/decision.md), which reads the ``min_lift``
bars below as one of its features.

Algorithm 1 always names a skill when any object scores above zero.  A robot
that acts on every faint overlap would make tea for "The car backed up and
hit the tree".
So the choice passes three checks before anything moves:

1. **Strong enough.**  With ``ppr``: the *lift* of the chosen skill's best
   object - its cosine with the remark over what chance pairing predicts
   (:mod:`htask.ontology.background`) - must reach ``min_lift`` for the number
   of candidate objects on the table.  With the set measures: the chosen
   skill's best score must reach ``min_score``.
2. **Clear enough.**  The best score of any *other* skill, divided by the
   chosen skill's, must not exceed ``max_ratio``: when two skills are nearly
   as well supported, the robot asks instead of guessing.
3. **Possible.**  Every recipe instance the chosen skill's tree cannot do
   without must be on the table (an ``or`` needs only one alternative); if not,
   the robot says which are missing and does not start.

When check 1 or 2 fails the robot asks a question naming the candidate skills,
and the decision's ``skill`` is None.

**Where the thresholds come from.**  Not from the test sentences.  They are
percentiles of *null distributions*, made by ``python -m bench.calibrate_policy``
from a fixed, seeded sample of random WordNet lemmas (nouns, verbs and
adjectives; single words), each walked from its senses of one part of speech
as a remark's content words are (``Scorer.seeds``):

* ``min_lift`` (``ppr``): the lemmas, as remarks, against random objects
  (nouns made into objects as ``objects.ttl`` makes them).  For a table of
  ``k`` candidates, it is the ``MIN_SCORE_PERCENTILE``-th percentile of the
  best lift on random tables of ``k`` such objects: an unrelated remark
  reaches it one time in twenty.  Why not raw scores against the scene's own
  items: random lemmas are mostly rare words with narrow walks, while people
  speak in common words whose walks overlap a little with everything, so a
  raw-score bar set from them let most everyday sentences through; and some
  random lemmas really are about food and drink, which lifts a null over the
  scene's items into the range of genuine requests.  The lift divides out the
  remark's breadth and the object's centrality, and independent draws of
  remark and object keep the null unrelated.
* ``min_score`` (set measures): the ``MIN_SCORE_PERCENTILE``-th percentile of
  the lemmas' best scores against the scene's items.
* ``max_ratio``: the ``MARGIN_PERCENTILE``-th percentile of the
  second-skill/best-skill ratio among the lemmas that relate to at least one
  skill: the robot asks when the runner-up comes at least that close.  (With
  fewer than ``MIN_RATIO_SAMPLES`` such lemmas the margin is not set and that
  check is off.)

The calibration is written to ``ontology/data/policy.json`` with its
provenance (sample sizes, seeds, the store's manifest, the items); this module
only reads that file.  A calibration is chosen by measure and by the store's
sources (WordNet only, or WordNet + ConceptNet); when none matches, checks 1
and 2 are off and the decision says so in ``notes``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.core.errors import InvalidInput

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree, TaskNode

POLICY_FORMAT = 2
MIN_SCORE_PERCENTILE = 95.0
MARGIN_PERCENTILE = 95.0
MIN_RATIO_SAMPLES = 20
"""Fewer random lemmas than this relating to two skills: too little data to set a margin; it stays off."""

ACT = "act"
OFFER = "offer"  # one yes/no question about the single likely skill
DECLINE = "decline"  # the remark asks for an action no skill does
ASK_LOW = "ask_low_score"
ASK_CLOSE = "ask_too_close"
ASK_NOTHING = "ask_no_choice"
MISSING = "missing_objects"


@dataclass(frozen=True)
class Thresholds:
    """One calibration's numbers; ``None`` thresholds mean "no check" (uncalibrated).

    ``min_lift`` (``ppr``) maps a number of candidate objects on the table to
    the lift that random remarks reach one time in twenty with that many
    objects to pick the best of; it replaces ``min_score`` when present.
    """

    min_score: float | None
    max_ratio: float | None
    measure: str
    store: str
    provenance: dict[str, Any] = field(default_factory=dict)
    min_lift: Mapping[int, float] | None = None

    @property
    def calibrated(self) -> bool:
        return self.min_score is not None or bool(self.min_lift)

    def min_lift_for(self, objects: int) -> float | None:
        """The lift threshold for a table with ``objects`` candidates (clamped to the calibrated range)."""
        if not self.min_lift:
            return None
        sizes = sorted(self.min_lift)
        size = min(max(objects, sizes[0]), sizes[-1])
        return self.min_lift[max(k for k in sizes if k <= size)]


@dataclass(frozen=True)
class Decision:
    """Whether to act, on which skill, and otherwise what to ask or say."""

    kind: str  # ACT, OFFER, ASK_LOW, ASK_CLOSE, ASK_NOTHING, DECLINE or MISSING
    skill: str | None  # the skill to start; None unless kind == ACT
    proposed: str | None  # what Algorithm 1 chose (even when not acting)
    candidates: tuple[str, ...]  # skill ids to name in a question, best first
    skill_scores: dict[str, float]  # each skill's best score in this scene
    ratio: float | None  # second skill's best / proposed skill's best
    missing: tuple[tuple[str, str], ...] = ()  # (instance, category) the proposed skill lacks
    reason: str = ""
    notes: tuple[str, ...] = ()
    lift: float | None = None  # ppr: the proposed skill's best lift
    min_lift: float | None = None  # ppr: the threshold it was held to
    probability: float | None = None  # the calibrated model's P(the proposed skill is wanted)
    evidence: dict[str, Any] | None = None  # the model's inputs (htask.agent.evidence)
    policy: str = "lift"  # which policy decided: lift (this module), calibrated or paper (htask.agent.decision)

    @property
    def act(self) -> bool:
        return self.kind == ACT

    @property
    def asks(self) -> bool:
        return self.kind in (ASK_LOW, ASK_CLOSE, ASK_NOTHING)

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "skill": self.skill,
            "proposed": self.proposed,
            "candidates": list(self.candidates),
            "skill_scores": {k: round(v, 6) for k, v in self.skill_scores.items()},
            "ratio": None if self.ratio is None else round(self.ratio, 4),
            "missing": [{"instance": i, "category": c} for i, c in self.missing],
            "reason": self.reason,
            "notes": list(self.notes),
            "lift": None if self.lift is None else round(self.lift, 4),
            "min_lift": None if self.min_lift is None else round(self.min_lift, 4),
            "probability": None if self.probability is None else round(self.probability, 4),
            "policy": self.policy,
            **({"evidence": self.evidence} if self.evidence is not None else {}),
        }


# --------------------------------------------------------------------------- the policy file


def policy_path() -> Path:
    return Path(str(resources.files("htask.ontology").joinpath("data", "policy.json")))


def store_key(manifest: Mapping[str, Any] | None) -> str:
    """``wordnet`` or ``wordnet+conceptnet``: which sources a store was built from."""
    kinds = [str(s.get("kind")) for s in (manifest or {}).get("sources", []) if s.get("kind")]
    return "+".join(sorted(dict.fromkeys(kinds), key=lambda k: (k != "wordnet", k))) or "unknown"


@lru_cache(maxsize=4)
def _read(path: str) -> dict[str, Any]:
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InvalidInput(f"{path}: cannot read the policy calibration: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != POLICY_FORMAT or not isinstance(doc.get("calibrations"), list):
        raise InvalidInput(f"{path}: not a policy calibration file (format {POLICY_FORMAT})")
    return doc


def thresholds_of(entry: Mapping[str, Any]) -> Thresholds:
    """One calibration entry of ``policy.json`` (as ``bench.calibrate_policy`` writes it) as thresholds."""
    score, ratio, lifts = entry.get("min_score"), entry.get("max_ratio"), entry.get("min_lift")
    return Thresholds(None if score is None else float(score), None if ratio is None else float(ratio),
                      str(entry["measure"]), str(entry["store"]), dict(entry),
                      None if lifts is None else {int(k): float(v) for k, v in lifts.items()})


def load_thresholds(measure: str, manifest: Mapping[str, Any] | None, path: Path | None = None) -> Thresholds:
    """The calibration for this measure and store; uncalibrated thresholds when there is none."""
    source = path or policy_path()
    key = store_key(manifest)
    if not source.exists():
        return Thresholds(None, None, measure, key, {"note": f"no calibration file {source.name}"})
    doc = _read(str(source))
    for entry in doc["calibrations"]:
        if entry.get("measure") == measure and entry.get("store") == key:
            return thresholds_of(entry)
    return Thresholds(None, None, measure, key,
                      {"note": f"no calibration for measure '{measure}' on a {key} store in {source.name}"})


# --------------------------------------------------------------------------- calibration (pure)


def percentile(values: Sequence[float], q: float) -> float:
    """Linear-interpolation percentile (numpy's default), without importing numpy."""
    if not values:
        raise ValueError("percentile of an empty sample")
    ordered = sorted(values)
    rank = (len(ordered) - 1) * q / 100.0
    low = int(rank)
    high = min(low + 1, len(ordered) - 1)
    return ordered[low] + (ordered[high] - ordered[low]) * (rank - low)


def skill_bests(row: Mapping[str, float | None], uses: Mapping[str, Sequence[str]]) -> dict[str, float]:
    """Each skill's best score over the items of ``row`` it uses (skills with no such item are left out)."""
    bests: dict[str, float] = {}
    for skill in sorted(uses):
        scores = [row[c] for c in uses[skill] if c in row and row[c] is not None]
        if scores:
            bests[skill] = max(scores)  # type: ignore[type-var]
    return bests


def ratio_of(bests: Mapping[str, float], skill: str) -> float | None:
    """The strongest other skill's best divided by ``skill``'s (None when nothing to compare)."""
    top = bests.get(skill, 0.0)
    others = [v for k, v in bests.items() if k != skill]
    if top <= 0 or not others:
        return None
    return max(others) / top


@dataclass(frozen=True)
class NullSample:
    """Per random lemma: its best skill score, and the second/best ratio when it relates to a skill."""

    best: tuple[float, ...]
    ratios: tuple[float, ...]
    unknown: int


def null_statistics(rows: Sequence[Mapping[str, float | None] | None], uses: Mapping[str, Sequence[str]]) -> NullSample:
    """Reduce scored random lemmas (None for a lemma the store lacks) to the null sample."""
    best: list[float] = []
    ratios: list[float] = []
    unknown = 0
    for row in rows:
        if row is None or all(v is None for v in row.values()):
            unknown += 1
            continue
        bests = skill_bests(row, uses)
        if not bests:
            continue
        winner = max(sorted(bests), key=lambda k: bests[k])
        best.append(bests[winner])
        r = ratio_of(bests, winner)
        if r is not None:
            ratios.append(r)
    return NullSample(tuple(best), tuple(ratios), unknown)


def lift_thresholds(null_lifts: Any, sizes: Sequence[int], draws: int, seed: int) -> dict[int, float]:
    """``min_lift`` per table size from a null matrix (rows: random remarks, columns: random objects).

    For each size ``k`` every remark is shown ``draws`` random tables of ``k``
    distinct objects; the best lift on each table is one null observation, and
    the threshold is their ``MIN_SCORE_PERCENTILE``-th percentile.  Remarks
    and objects are drawn independently, so nearly every pair is unrelated:
    unlike a null over the scene's own items, it is not contaminated by the
    random words that happen to be about food and drink.  A larger table
    never gets a lower bar than a smaller one (a running maximum over ``k``
    removes the sampling noise that could say otherwise).
    """
    import numpy as np

    lifts = np.asarray(null_lifts, dtype=float)
    rng = np.random.default_rng(seed)
    rows = np.repeat(lifts, draws, axis=0)
    out: dict[int, float] = {}
    for k in sizes:
        if not 1 <= k <= lifts.shape[1]:
            continue
        picks = np.argpartition(rng.random(rows.shape), k - 1, axis=1)[:, :k]
        best = np.take_along_axis(rows, picks, axis=1).max(axis=1)
        out[k] = max(float(np.percentile(best, MIN_SCORE_PERCENTILE)), max(out.values(), default=0.0))
    return out


def thresholds_from_null(sample: NullSample) -> tuple[float, float | None]:
    """(min_score, max_ratio) from a null sample, by the documented percentiles."""
    min_score = percentile(sample.best, MIN_SCORE_PERCENTILE)
    if len(sample.ratios) < MIN_RATIO_SAMPLES:
        return min_score, None
    return min_score, percentile(sample.ratios, MARGIN_PERCENTILE)


# --------------------------------------------------------------------------- objects on the table


def missing_instances(tree: SkillTree, scene: Scene) -> list[tuple[str, str]]:
    """Recipe instances the tree cannot do without that the scene lacks, as (instance, category).

    The robot finds objects by the recipe's instance names (``Bread1``), so an
    instance is present when the scene has an object of that name and
    category.  A ``then``/``and`` needs all its children; an ``or`` needs one
    alternative: the one missing the fewest objects is reported.
    """
    present = {(o.instance, o.category) for o in scene.objects}
    places = set(scene.places)

    def needs(node: TaskNode) -> list[tuple[str, str]]:
        if node.action is not None:
            out = []
            if (node.action.obj, node.action.category) not in present:
                out.append((node.action.obj, node.action.category))
            dest = node.action.destination
            dest_cat = tree.category_of(dest)
            if dest_cat is not None and (dest, dest_cat) not in present:
                out.append((dest, dest_cat))
            elif dest_cat is None and dest not in places:
                out.append((dest, "place"))
            return out
        parts = [needs(child) for child in node.children]
        if node.kind.value == "or":
            return min(parts, key=len)
        return [m for part in parts for m in part]

    return list(dict.fromkeys(needs(tree.root)))


# --------------------------------------------------------------------------- the decision


def decide(
    understanding: Understanding,
    scene: Scene,
    recipes: Mapping[str, SkillTree],
    thresholds: Thresholds,
) -> Decision:
    """Apply the three checks of the module docstring to Algorithm 1's choice."""
    from htask.ontology.pipeline import CONTEXT_WORD

    uses = {skill: tuple(dict.fromkeys(t.categories)) for skill, t in recipes.items()}
    row: dict[str, float | None] = {}
    # The pairs Algorithm 1 chose over: with ``ppr`` that is the walk from the whole utterance.
    pairs = [p for p in understanding.pairs if p.word == CONTEXT_WORD] or list(understanding.pairs)
    for pair in pairs:
        if pair.score is not None and (row.get(pair.item) is None or pair.score > row[pair.item]):  # type: ignore[operator]
            row[pair.item] = pair.score
    bests = skill_bests(row, uses)
    # Only skills whose tree could run here are worth offering: those the words
    # relate to, best first, or every one of them when the words relate to none.
    possible = [s for s in sorted(recipes) if not missing_instances(recipes[s], scene)]
    ranked = sorted(possible, key=lambda s: (-bests.get(s, 0.0), s))
    positive = [s for s in ranked if bests.get(s, 0.0) > 0] or ranked
    notes: tuple[str, ...] = ()
    if not thresholds.calibrated:
        notes = (f"uncalibrated: {thresholds.provenance.get('note', 'no thresholds')}; acting on Algorithm 1 alone",)

    proposed = understanding.choice.skill
    if proposed is None:
        return Decision(ASK_NOTHING, None, None, tuple(positive), bests, None,
                        reason=understanding.choice.reason or "no skill was chosen", notes=notes)
    top = bests.get(proposed, understanding.choice.score or 0.0)
    ratio = ratio_of(bests, proposed)
    # ppr: the lift of the proposed skill's best object, held to the bar for this many candidates.
    lifts = understanding.lifts
    candidates = [i for i in lifts if lifts[i] is not None and any(i in c for c in uses.values())]
    lift = skill_bests(lifts, uses).get(proposed) if candidates else None
    bar = thresholds.min_lift_for(len(candidates)) if candidates else None
    if bar is not None and (lift is None or lift < bar):
        return Decision(ASK_LOW, None, proposed, tuple(positive), bests, ratio, lift=lift, min_lift=bar,
                        reason=f"the remark is {lift or 0:.2f} times as related to the {proposed} skill's objects "
                               f"as chance predicts; random remarks reach {bar:.2f} one time in "
                               f"{100 / (100 - MIN_SCORE_PERCENTILE):.0f} with {len(candidates)} objects to choose from",
                        notes=notes)
    if bar is None and thresholds.min_score is not None and top < thresholds.min_score:
        return Decision(ASK_LOW, None, proposed, tuple(positive), bests, ratio,
                        reason=f"the best score {top:.4f} is below the minimum {thresholds.min_score:.4f} "
                               f"(the {MIN_SCORE_PERCENTILE:g}th percentile of random words)", notes=notes)
    if thresholds.max_ratio is not None and ratio is not None and ratio >= thresholds.max_ratio:
        close = [proposed] + [s for s in positive if s != proposed and bests.get(s, 0.0) >= thresholds.max_ratio * top]
        return Decision(ASK_CLOSE, None, proposed, tuple(dict.fromkeys(close)), bests, ratio, lift=lift, min_lift=bar,
                        reason=f"the runner-up skill scores {ratio:.2f} of the best, at or above the limit "
                               f"{thresholds.max_ratio:.2f}", notes=notes)
    missing = missing_instances(recipes[proposed], scene)
    if missing:
        names = ", ".join(f"{i} ({c})" for i, c in missing)
        return Decision(MISSING, None, proposed, (), bests, ratio, tuple(missing),
                        reason=f"the scene has no {names} for the {proposed} skill", notes=notes,
                        lift=lift, min_lift=bar)
    return Decision(ACT, proposed, proposed, (proposed,), bests, ratio,
                    reason=understanding.choice.reason, notes=notes, lift=lift, min_lift=bar)


def decide_skill(skill: str, scene: Scene, recipes: Mapping[str, SkillTree]) -> Decision:
    """The decision when the person named the skill themselves (an answer to a question)."""
    missing = missing_instances(recipes[skill], scene)
    if missing:
        names = ", ".join(f"{i} ({c})" for i, c in missing)
        return Decision(MISSING, None, skill, (), {}, None, tuple(missing),
                        reason=f"the scene has no {names} for the {skill} skill")
    return Decision(ACT, skill, skill, (skill,), {}, None, reason="the person asked for it")
