"""Five outcomes, one decision: act, offer, ask, decline, or say what is missing.

Policies (``--policy``):

``calibrated`` (default)
    In this order:

    1. **missing** - the remark names a skill, or an object of a skill, that
       this table cannot serve, and names no skill it can ("a latte, please"
       with no coffee here) or only skills it refuses ("proper coffee, not
       tea"): the robot says what it lacks and what it can do;
    2. **decline** - the remark is a request whose verb no recipe lists
       ("water the plants"), names no skill's object, speaks of nothing
       eaten or drunk, does not change or feed the speaker ("warm me up") and
       handles no vessel for liquids ("put the kettle on"): it says so, and
       what it can do;
    3. **ask (denied)** - a feeling, desire or request whose head is negated
       ("I'm not hungry", "I don't want tea", "Don't make tea"), or a refusal
       ("No, thanks"), denies the need (:mod:`htask.agent.denial`; "I'm so
       hungry I can't think" does not): the robot asks, it never starts or
       offers;
    4. otherwise Algorithm 1 proposes a skill - the one the remark names when
       it names exactly one that this table can serve and is not denied; when
       it names none, and its words are about eating or drinking alone
       (:mod:`htask.agent.consumption`: "I missed lunch"), the best skill that
       serves that if Algorithm 1's does not - and
       the calibrated model (:mod:`htask.agent.model`, over the evidence of
       :mod:`htask.agent.evidence`) gives the probability that it is wanted:
       **act** from ``act_at``, **offer** from ``offer_at``, **ask** below;
    5. a skill to act on whose objects are not all on the table is
       **missing**, as before.

    ``act_at``, ``offer_at`` and the model (boosted trees or a logistic
    regression, whichever cross-validates better) come from
    ``agent/data/decision.json``, written by ``python -m bench.calibrate_decision``
    (docs/decision.md): cross-validated on the development remarks, the
    thresholds minimise the documented per-outcome costs.

``paper``
    Algorithm 1 exactly as published: act on the skill of the best object.
    (A skill whose objects are not on the table still is not started: the run
    could not happen.)

``lift``
    The previous policy (:func:`htask.agent.policy.decide`): a lift bar
    and a runner-up ratio, act or ask.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.agent.consumption import remark_kinds, serving_skill
from htask.agent.denial import DENIABLE
from htask.agent.evidence import (FEATURES, Evidence, gather, named_skills, product_skills, refused_skills,
                                  vessel_named_skills)
from htask.agent.model import BOOSTED_TREES, KINDS, LOGISTIC, BoostedTrees, Logistic, crossing
from htask.agent.lack import filling_skill
from htask.agent.remedy import remedying_skill
from htask.core.errors import InvalidInput, check_choice
from htask.agent import policy as lift_policy
from htask.agent.policy import (ACT, ASK_LOW, ASK_NOTHING, DECLINE, MISSING, OFFER, Decision, Thresholds,
                                   missing_instances)

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree

CALIBRATED = "calibrated"
PAPER = "paper"
LIFT = "lift"
POLICIES = (CALIBRATED, PAPER, LIFT)
DEFAULT_POLICY = CALIBRATED
MODEL_FORMAT = 2  # 2: an entry has a kind, and boosted trees; 1: logistic weights only


@dataclass(frozen=True)
class DecisionModel:
    """The fitted model (either family of :mod:`htask.agent.model`) and its two thresholds, for one store kind
    and measure."""

    estimator: Logistic | BoostedTrees
    act_at: float
    offer_at: float
    store: str
    measure: str
    provenance: dict[str, Any] = field(default_factory=dict)

    def probability(self, x: Sequence[float]) -> float:
        """P(the proposed skill is wanted) for the evidence's base vector ``x``."""
        return self.estimator.probability(x)

    def to_json(self) -> dict[str, Any]:
        fitted = self.estimator.to_json()
        return {"store": self.store, "measure": self.measure, "kind": self.estimator.kind,
                "features": list(self.estimator.features),
                **({"weights": fitted} if self.estimator.kind == LOGISTIC else {"trees": fitted}),
                "act_at": round(self.act_at, 6), "offer_at": round(self.offer_at, 6), **self.provenance}


def model_path() -> Path:
    return Path(str(resources.files("htask.agent").joinpath("data", "decision.json")))


@lru_cache(maxsize=4)
def _read(path: str) -> dict[str, Any]:
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InvalidInput(f"{path}: cannot read the decision model: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != MODEL_FORMAT or not isinstance(doc.get("models"), list):
        raise InvalidInput(f"{path}: not a decision model file (format {MODEL_FORMAT})")
    return doc


def model_of(entry: Mapping[str, Any]) -> DecisionModel:
    """The model of one entry of the decision file; InvalidInput when it is not one this htask can use."""
    rerun = "rerun python -m bench.calibrate_decision --write"
    kind = entry.get("kind", LOGISTIC)
    if kind not in KINDS:
        raise InvalidInput(f"the decision model's kind {kind!r} is none of {', '.join(KINDS)}: {rerun}")
    features = tuple(entry["features"])
    try:
        base, _ = crossing(features)
    except ValueError as exc:
        raise InvalidInput(f"the decision model's features are malformed ({exc}): {rerun}") from None
    if features[:base] != FEATURES or kind == BOOSTED_TREES and base != len(features):
        raise InvalidInput(f"the decision model was fitted on features {features[:base]}, this htask computes "
                           f"{FEATURES}: {rerun}")
    estimator: Logistic | BoostedTrees
    try:
        if kind == BOOSTED_TREES:
            estimator = BoostedTrees.from_json(features, entry["trees"])
        else:
            estimator = Logistic(features, tuple(float(entry["weights"][f]) for f in features))
    except (KeyError, TypeError, ValueError) as exc:
        raise InvalidInput(f"the decision model's {kind} parameters are malformed ({exc}): {rerun}") from None
    extra = {k: v for k, v in entry.items()
             if k not in ("store", "measure", "kind", "features", "weights", "trees", "act_at", "offer_at")}
    return DecisionModel(estimator, float(entry["act_at"]), float(entry["offer_at"]),
                         str(entry["store"]), str(entry["measure"]), extra)


def load_model(measure: str, manifest: Mapping[str, Any] | None, path: Path | None = None) -> DecisionModel | None:
    """The calibrated model for this measure and store kind, or None when there is none."""
    source = path or model_path()
    if not source.exists():
        return None
    key = lift_policy.store_key(manifest)
    for entry in _read(str(source))["models"]:
        if entry.get("measure") == measure and entry.get("store") == key:
            return model_of(entry)
    return None


def check_policy(name: str) -> None:
    check_choice("policy", name, POLICIES)


def _possible(recipes: Mapping[str, SkillTree], scene: Scene) -> list[str]:
    return [s for s in sorted(recipes) if not missing_instances(recipes[s], scene)]


def decide(
    understanding: Understanding,
    scene: Scene,
    recipes: Mapping[str, SkillTree],
    thresholds: Thresholds,
    model: DecisionModel | None,
    policy: str = DEFAULT_POLICY,
) -> Decision:
    """The outcome of the module docstring's ``policy`` for one understood remark."""
    check_policy(policy)
    if policy == LIFT:
        return lift_policy.decide(understanding, scene, recipes, thresholds)
    if policy == PAPER:
        return _paper(understanding, scene, recipes)
    prep = prepare(understanding, scene, recipes, thresholds)
    if prep.early is not None:
        return replace(prep.early, policy=policy)
    base, proposed, evidence, info, possible = prep.base, prep.proposed, prep.evidence, prep.evidence.to_json(), prep.possible
    if proposed is None:
        return replace(base, kind=ASK_NOTHING, skill=None, evidence=info, policy=policy)
    if model is None:
        return replace(base, notes=base.notes + ("no calibrated decision model for this store: the lift policy decided",),
                       evidence=info, policy=LIFT)
    p = model.probability(evidence.vector())
    ranked = [s for s in sorted(possible, key=lambda s: (-base.skill_scores.get(s, 0.0), s))]
    if p >= model.act_at or p >= model.offer_at:
        missing = missing_instances(recipes[proposed], scene)
        if missing:
            names = ", ".join(f"{i} ({c})" for i, c in missing)
            return Decision(MISSING, None, proposed, (), base.skill_scores, base.ratio, tuple(missing),
                            reason=f"the scene has no {names} for the {proposed} skill", lift=base.lift,
                            min_lift=base.min_lift, probability=p, evidence=info, policy=policy)
        if p >= model.act_at:
            return Decision(ACT, proposed, proposed, (proposed,), base.skill_scores, base.ratio,
                            reason=f"P(wanted) = {p:.2f}, at or above {model.act_at:.2f}: act", lift=base.lift,
                            min_lift=base.min_lift, probability=p, evidence=info, policy=policy)
        return Decision(OFFER, None, proposed, (proposed,), base.skill_scores, base.ratio,
                        reason=f"P(wanted) = {p:.2f}: at least {model.offer_at:.2f} to offer, "
                               f"{model.act_at:.2f} to act", lift=base.lift, min_lift=base.min_lift,
                        probability=p, evidence=info, policy=policy)
    candidates = [proposed] + [s for s in ranked if s != proposed]
    return Decision(ASK_LOW, None, proposed, tuple(c for c in candidates if c in possible), base.skill_scores,
                    base.ratio, reason=f"P(wanted) = {p:.2f}, below {model.offer_at:.2f} to offer: ask",
                    lift=base.lift, min_lift=base.min_lift, probability=p, evidence=info, policy=policy)


@dataclass(frozen=True)
class Prepared:
    """Everything before the model: an early outcome (missing by name, decline), or the proposal and its evidence."""

    early: Decision | None
    proposed: str | None
    evidence: Evidence
    base: Decision  # the lift policy's decision, for its skill scores, ratio and lift
    possible: list[str]


def prepare(understanding: Understanding, scene: Scene, recipes: Mapping[str, SkillTree],
            thresholds: Thresholds) -> Prepared:
    """Steps 1-3 of the calibrated policy up to the model (shared by :func:`decide` and the calibration)."""
    possible = _possible(recipes, scene)
    named = named_skills(understanding, recipes)
    serve = [s for s in named if s in possible]
    unserved = [s for s in named if s not in possible]
    if unserved:
        vessels = vessel_named_skills(understanding, recipes)  # a mug asks for no coffee
        unserved = [s for s in unserved if s not in vessels]
    evidence = gather(understanding, recipes, thresholds)
    base = lift_policy.decide(understanding, scene, recipes, thresholds)
    products = product_skills(understanding, recipes) if unserved and serve else frozenset()
    if unserved and (not serve or set(serve) <= refused_skills(understanding, recipes)
                     or products & set(unserved) and not products & set(serve)):
        # "Proper coffee, not tea" at a table with no coffee: what it names and can be served, it refuses.
        early = Decision(MISSING, None, unserved[0], tuple(possible), {}, None, ((unserved[0], unserved[0]),),
                         reason=f"the remark names the {unserved[0]} skill, which this table cannot serve",
                         evidence=evidence.to_json())
        return Prepared(early, unserved[0], evidence, base, possible)
    if evidence.other_action and not named:
        early = Decision(DECLINE, None, understanding.choice.skill, tuple(possible), {}, None,
                         reason=f"the request's verb '{evidence.form.verb}' is none that a skill lists",
                         evidence=evidence.to_json())
        return Prepared(early, understanding.choice.skill, evidence, base, possible)
    proposed = understanding.choice.skill
    if evidence.form.denied and proposed is not None:
        # "I'm not hungry", "I don't want tea", "No, thanks": the negation denies the feeling, the want
        # or the request itself (htask.agent.denial), so whatever the words are about is not wanted;
        # the robot may ask, never start or offer.
        ranked = sorted(possible, key=lambda s: (-base.skill_scores.get(s, 0.0), s))
        early = Decision(ASK_LOW, None, proposed, tuple(ranked), base.skill_scores, base.ratio,
                         reason=(f"the remark's {evidence.form.kind} is negated: it denies the need, so ask"
                                 if evidence.form.kind in DENIABLE else "the remark refuses: it denies the need, so ask"),
                         lift=base.lift, min_lift=base.min_lift, evidence=evidence.to_json())
        return Prepared(early, proposed, evidence, base, possible)
    if len(serve) == 1 and not evidence.form.denied and serve[0] != proposed:
        proposed = serve[0]
        evidence = gather(understanding, recipes, thresholds, proposed=proposed)
    elif not named:
        serving = serving_skill(remark_kinds(understanding.analysis), proposed, possible, base.skill_scores) \
            or remedying_skill(understanding, proposed, possible) \
            or filling_skill(understanding.analysis, proposed, possible)
        if serving is not None:
            proposed = serving
            evidence = gather(understanding, recipes, thresholds, proposed=proposed)
    return Prepared(None, proposed, evidence, base, possible)


def _paper(understanding: Understanding, scene: Scene, recipes: Mapping[str, SkillTree]) -> Decision:
    """Algorithm 1 as published: the best object's skill, always."""
    skill = understanding.choice.skill
    if skill is None or skill not in recipes:
        return Decision(ASK_NOTHING, None, None, tuple(_possible(recipes, scene)), {}, None,
                        reason=understanding.choice.reason or "no skill was chosen", policy=PAPER)
    missing = missing_instances(recipes[skill], scene)
    if missing:
        names = ", ".join(f"{i} ({c})" for i, c in missing)
        return Decision(MISSING, None, skill, (), {}, None, tuple(missing),
                        reason=f"the scene has no {names} for the {skill} skill", policy=PAPER)
    return Decision(ACT, skill, skill, (skill,), {}, None, reason=understanding.choice.reason, policy=PAPER)


