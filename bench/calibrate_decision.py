"""Fit the decision model on the development remarks: ``agent/data/decision.json``.

``python -m bench.calibrate_decision [--store DIR] [--write]``

The procedure (docs/decision.md), rerunnable and seeded:

1. every development remark (``bench/data/remarks.tsv`` minus its held-out
   third) is understood on its scene and taken through the calibrated
   policy's steps before the model (:func:`htask.agent.decision.prepare`);
   a remark that reaches the model is one training row: its evidence
   (:mod:`htask.agent.evidence`) and whether the proposed skill is its label;
2. the candidates (:func:`candidates`) are logistic regressions, one per L2
   penalty of :data:`PENALTIES`, over the base features and every two of
   them (the bias aside) that are each non-zero on at least
   :data:`CROSS_SHARE` of the rows (:func:`crossed_features`), and boosted
   trees over the base features, one per size of
   :data:`bench.boosting.TREE_CONFIGS`; the one with the lowest
   :data:`FOLDS`-fold cross-validated log loss, averaged over the fold
   assignments of :data:`SEEDS`, is chosen;
3. with it, each row's out-of-fold probability is computed under
   every seed's folds, and the two thresholds (act from ``act_at``, offer
   from ``offer_at``) are the pair on a grid that minimises the total of
   :data:`COSTS` over all of them (one seed's folds alone moved ``act_at`` by
   up to 0.1: the thresholds fitted the folds' luck);
   ... among the pairs whose ``act_at`` keeps the refitted model's starts on
   the calibration null (:func:`bench.null.calibration_null`: WordNet example
   sentences, none of them in the evaluation's null) within
   :data:`NULL_BUDGET`;
4. the chosen model is refitted on all rows and written with the
   thresholds, every candidate's log loss, the costs, the sample sizes, the
   null's starts and the store's key.

Boosted trees need scikit-learn (``pip install -e '.[calibrate]'``; the
test extra has it); htask itself only reads the written trees.

The held-out third is never read here.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from bench.boosting import TREE_CONFIGS, TreeConfig, fit_boosted
from bench.remarks import NONE, Remark, development

REPO = Path(__file__).resolve().parents[1]
SCENES = {"table-1": "table-1", "coffee-table": str(REPO / "tests" / "data" / "coffee-table.yaml")}
PENALTIES = (0.03, 0.1, 0.3, 1.0, 3.0, 10.0)
FOLDS = 5
SEEDS = (11, 1, 2, 3, 4, 5, 6, 7)
"""Fold assignments the cross-validation averages over (11 alone until round 4)."""
GRID = tuple(round(0.02 * i, 2) for i in range(5, 50))
CROSS_SHARE = 0.05
"""A base feature is crossed with the others when it is non-zero on at least this share of the training rows:
a rarer one (a greeting, a plan, having just eaten) would give crossings that are non-zero on a handful of
rows, whose weights fit those rows' luck."""
NULL_BUDGET = 0.015
"""The most starts the act threshold may allow on the calibration null: half of issue 11's 3% on the
evaluation's null, as a margin for the sampling error of 1,000 sentences (about 0.4 points at 1.5%)."""
COSTS = {
    "act": {"right": 0.0, "wrong": 10.0, "none": 10.0},
    "offer": {"right": 1.0, "wrong": 2.0, "none": 2.0},
    "ask": {"right": 3.0, "wrong": 1.0, "none": 1.0},
}
"""What each outcome costs, by what the person wanted: the proposed skill (right), another skill
(wrong), or nothing (none).  Starting a skill nobody wanted is the worst by far (objects move, the
person must stop it); an offer costs a yes/no answer, twice that when the answer is no; an open
question costs the person more than a yes when the robot had it right."""


@dataclass(frozen=True)
class Row:
    remark: Remark
    proposed: str | None
    x: tuple[float, ...]
    truth: str  # right | wrong | none


def truth_of(label: str, proposed: str | None) -> str:
    if label == NONE:
        return "none"
    return "right" if proposed == label else "wrong"


class Bench:
    """One store, its scorer per scene, the recipes and the lift calibration: what every remark is run through."""

    def __init__(self, memory: Any) -> None:
        from htask.agent.policy import load_thresholds
        from htask.ontology.similarity import Scorer
        from htask.recipes.loader import load_builtin_recipes
        from htask.recipes.scene import resolve_scene

        self.memory = memory
        self.recipes = load_builtin_recipes()
        self.thresholds = load_thresholds("ppr", memory.manifest)
        self.scenes = {name: resolve_scene(where) for name, where in SCENES.items()}
        self.scorer = Scorer(memory, "ppr")

    def understand(self, text: str, scene: str) -> Any:
        from htask.ontology.objects import skill_uses
        from htask.agent.choice import understand

        return understand(text, self.scenes[scene], self.memory, scorer=self.scorer, uses=skill_uses(self.recipes))

    def prepare(self, text: str, scene: str) -> Any:
        from htask.agent.decision import prepare

        return prepare(self.understand(text, scene), self.scenes[scene], self.recipes, self.thresholds)


def training_rows(bench: Bench, remarks: Sequence[Remark]) -> list[Row]:
    rows = []
    for remark in remarks:
        prep = bench.prepare(remark.text, remark.scene)
        if prep.early is not None or prep.proposed is None:
            continue
        rows.append(Row(remark, prep.proposed, tuple(prep.evidence.vector()), truth_of(remark.label, prep.proposed)))
    return rows


def folds_of(rows: Sequence[Row], seed: int = SEEDS[0]) -> list[int]:
    """Each row's fold, from a hash of its remark (text and scene) and ``seed``.

    Keyed by the remark, not by its position: a rule that moves one remark
    into or out of the model's rows (an early decline, say) leaves every other
    remark in its fold, so two versions of the code are compared on the same
    splits and a change's cost is not drowned by a reshuffle of all the folds
    (a positional shuffle moved the whole-policy cost by about 10 for one row).
    """
    import hashlib

    def fold(row: Row) -> int:
        key = f"{seed}\x1f{row.remark.scene}\x1f{row.remark.text}".encode("utf-8")
        return int.from_bytes(hashlib.blake2b(key, digest_size=8).digest(), "big") % FOLDS

    return [fold(r) for r in rows]


def crossed_features(rows: Sequence[Row]) -> tuple[str, ...]:
    """The model's features: the evidence's base features, then each pair of the base features (bias aside)
    that are each non-zero on at least :data:`CROSS_SHARE` of ``rows``, in the base order."""
    from itertools import combinations

    from htask.agent.evidence import FEATURES
    from htask.agent.model import crossed

    common = [f for i, f in enumerate(FEATURES)
              if f != "bias" and sum(r.x[i] != 0 for r in rows) >= CROSS_SHARE * len(rows)]
    return FEATURES + tuple(crossed(a, b) for a, b in combinations(common, 2))


@dataclass(frozen=True)
class Candidate:
    """One model the calibration may choose: logistic with an L2 ``penalty`` over crossed ``features``, or
    boosted ``trees`` of one size over the base features."""

    name: str
    features: tuple[str, ...]
    penalty: float | None = None
    trees: TreeConfig | None = None

    @property
    def kind(self) -> str:
        from htask.agent.model import BOOSTED_TREES, LOGISTIC

        return LOGISTIC if self.trees is None else BOOSTED_TREES

    def fit(self, rows: Sequence[Row]) -> Any:
        from htask.agent.model import fit

        X, y = [r.x for r in rows], [int(r.truth == "right") for r in rows]
        if self.trees is not None:
            return fit_boosted(self.features, X, y, self.trees)
        assert self.penalty is not None
        return fit(self.features, X, y, self.penalty)

    def settings(self) -> dict[str, Any]:
        if self.trees is not None:
            return asdict(self.trees)  # every field of the size, in its order
        return {"penalty": self.penalty, "cross_share": CROSS_SHARE}


def candidates(rows: Sequence[Row]) -> list[Candidate]:
    """Every model the calibration tries: each penalty of :data:`PENALTIES` on the crossed features, then
    each size of :data:`bench.boosting.TREE_CONFIGS` on the base features."""
    from htask.agent.evidence import FEATURES

    crossed = crossed_features(rows)
    return [Candidate(f"logistic-penalty{pen}", crossed, penalty=pen) for pen in PENALTIES] + [
        Candidate(f"boosted-{config.name}", FEATURES, trees=config) for config in TREE_CONFIGS]


def out_of_fold(rows: Sequence[Row], candidate: Candidate, seed: int = SEEDS[0]) -> list[float]:
    """Each row's probability from ``candidate`` fitted on the other :data:`FOLDS` - 1 folds."""
    fold = folds_of(rows, seed)
    probs = [0.0] * len(rows)
    for k in range(FOLDS):
        model = candidate.fit([r for r, f in zip(rows, fold) if f != k])
        for i, (r, f) in enumerate(zip(rows, fold)):
            if f == k:
                probs[i] = model.probability(r.x)
    return probs


def log_loss_of(rows: Sequence[Row], probs: Sequence[float]) -> float:
    import math

    eps = 1e-9
    return -sum(math.log(max(p, eps)) if r.truth == "right" else math.log(max(1 - p, eps))
                for r, p in zip(rows, probs)) / max(len(rows), 1)


def cv_log_loss(rows: Sequence[Row], per_seed: Sequence[Sequence[float]]) -> float:
    """The cross-validated log loss of out-of-fold probabilities, one list per seed's folds, averaged."""
    return sum(log_loss_of(rows, probs) for probs in per_seed) / len(per_seed)


def outcome(p: float, act_at: float, offer_at: float) -> str:
    return "act" if p >= act_at else "offer" if p >= offer_at else "ask"


def best_thresholds(rows: Sequence[Row], probs: Sequence[float], lowest_act_at: float = 0.0) -> tuple[float, float, float]:
    """(act_at, offer_at, total cost): the grid pair with the lowest cost (ties: the higher thresholds), with
    ``act_at`` at least ``lowest_act_at``."""
    best = None
    for act_at in tuple(a for a in GRID if a >= lowest_act_at) + (1.01,):
        for offer_at in GRID:
            if offer_at > act_at:
                continue
            cost = sum(COSTS[outcome(p, act_at, offer_at)][r.truth] for r, p in zip(rows, probs))
            key = (cost, -act_at, -offer_at)
            if best is None or key < best[0]:
                best = (key, act_at, offer_at, cost)
    assert best is not None
    return best[1], best[2], best[3]


def calibrate(memory: Any) -> dict[str, Any]:
    from htask.agent.decision import DecisionModel
    from htask.agent.policy import store_key

    bench = Bench(memory)
    remarks = development()
    rows = training_rows(bench, remarks)
    tried = candidates(rows)
    # Each candidate's out-of-fold probabilities under every seed's folds, computed once: the log loss that
    # chooses the model and the thresholds that the chosen model's costs pick both read them.
    out_of_folds = {c.name: [out_of_fold(rows, c, seed) for seed in SEEDS] for c in tried}
    losses = {name: round(cv_log_loss(rows, per_seed), 5) for name, per_seed in out_of_folds.items()}
    chosen = min(tried, key=lambda c: losses[c.name])  # ties: the first tried, the simpler family
    pooled_rows = [r for _ in SEEDS for r in rows]
    pooled = [p for probs in out_of_folds[chosen.name] for p in probs]
    model = chosen.fit(rows)
    null = null_probabilities(bench, model)
    floor = lowest_act_at(null, NULL_BUDGET)
    act_at, offer_at, total = best_thresholds(pooled_rows, pooled, floor)
    cost = total / len(SEEDS)
    provenance = {
        "procedure": "python -m bench.calibrate_decision (docs/decision.md)",
        "chosen": chosen.name, "settings": chosen.settings(), "cv_log_loss": losses,
        "cv_cost": round(cost, 3), "costs": COSTS, "folds": FOLDS, "seeds": list(SEEDS),
        "sample": {"development_remarks": len(remarks), "rows_reaching_the_model": len(rows),
                   "right": sum(r.truth == "right" for r in rows), "wrong": sum(r.truth == "wrong" for r in rows),
                   "none": sum(r.truth == "none" for r in rows)},
        "calibration_null": {"sentences": len(null.sentences), "reaching_the_model": len(null.probabilities),
                             "budget": NULL_BUDGET, "lowest_act_at": floor,
                             "started_at_act_at": null.started(act_at)},
    }
    # The entry as the decision layer writes one (store, measure, kind, features, weights or trees, thresholds),
    # so the file's layout has a single definition, DecisionModel.to_json.
    return DecisionModel(model, act_at, offer_at, store_key(memory.manifest), "ppr", provenance).to_json()


@dataclass(frozen=True)
class NullScores:
    sentences: tuple[str, ...]
    probabilities: tuple[float, ...]
    """The model's probability for each calibration-null sentence that reaches it (the others never start)."""

    def started(self, act_at: float) -> float:
        return round(sum(p >= act_at for p in self.probabilities) / max(len(self.sentences), 1), 4)


def null_probabilities(bench: Bench, model: Any) -> NullScores:
    """The refitted model's probabilities on the calibration null, each sentence said at table-1."""
    from bench.null import calibration_null

    sentences = tuple(calibration_null())
    probs = []
    for text in sentences:
        prep = bench.prepare(text, "table-1")
        if prep.early is None and prep.proposed is not None:
            probs.append(model.probability(tuple(prep.evidence.vector())))
    return NullScores(sentences, tuple(probs))


def lowest_act_at(null: NullScores, budget: float) -> float:
    """The lowest grid threshold whose starts on the calibration null stay within ``budget``."""
    return next((a for a in GRID if null.started(a) <= budget), 1.01)


def dumps(doc: Any, indent: int = 0) -> str:
    """JSON indented by two spaces a level, with each list of numbers or strings on one line: a model's trees
    are thousands of numbers, one line each under ``json.dumps(indent=2)``."""
    pad, inner = " " * indent, " " * (indent + 2)
    if isinstance(doc, dict) and doc:
        items = [f"{inner}{json.dumps(str(k))}: {dumps(v, indent + 2)}" for k, v in doc.items()]
        return "{\n" + ",\n".join(items) + f"\n{pad}}}"
    if isinstance(doc, list) and doc and any(isinstance(v, (dict, list)) for v in doc):
        return "[\n" + ",\n".join(f"{inner}{dumps(v, indent + 2)}" for v in doc) + f"\n{pad}]"
    return json.dumps(doc)


def write(entry: dict[str, Any]) -> Path:
    from htask.agent.decision import MODEL_FORMAT, model_path

    path = REPO / "agent" / "data" / "decision.json"
    doc: dict[str, Any] = {"format": MODEL_FORMAT, "models": []}
    if path.exists():
        doc = json.loads(path.read_text(encoding="utf-8"))
    if doc.get("format") != MODEL_FORMAT:  # another format's entries cannot stay beside this one
        doc = {"format": MODEL_FORMAT, "models": []}
    doc["models"] = [m for m in doc["models"] if (m["store"], m["measure"]) != (entry["store"], entry["measure"])]
    doc["models"].append(entry)
    doc["models"].sort(key=lambda m: (m["measure"], m["store"]))
    path.write_text(dumps(doc) + "\n", encoding="utf-8")
    assert model_path().name == path.name
    return path


def main(argv: list[str]) -> None:
    from htask.ontology.store import open_memory

    parser = argparse.ArgumentParser(prog="python -m bench.calibrate_decision", description=__doc__.split("\n")[0])
    parser.add_argument("--store", default=None)
    parser.add_argument("--write", action="store_true", help="write agent/data/decision.json")
    args = parser.parse_args(argv)
    entry = calibrate(open_memory(args.store, build_if_missing=False))
    print(dumps(entry))
    if args.write:
        print(f"wrote {write(entry)}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
