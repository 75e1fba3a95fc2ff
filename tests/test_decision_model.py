"""The decision model and its calibration procedure, on data made here (no store needed)."""

from __future__ import annotations

import random

import pytest

from bench import calibrate_decision as cal
from bench.remarks import Remark, is_held_out, read_remarks
from htask.agent.decision import DecisionModel, model_of, model_path
from htask.agent.evidence import FEATURES
from htask.agent.model import LEAF, BoostedTrees, Logistic, Tree, crossing, fit, inputs, log_loss


def test_logistic_regression_recovers_a_separating_direction() -> None:
    rng = random.Random(3)
    X, y = [], []
    for _ in range(400):
        a, b = rng.gauss(0, 1), rng.gauss(0, 1)
        X.append([1.0, a, b])
        y.append(int(rng.random() < 1 / (1 + 2.718281828 ** -(2 * a - 0.5))))
    model = fit(("bias", "a", "b"), X, y, penalty=0.01)
    assert 1.4 < model.weights[1] < 2.8 and abs(model.weights[2]) < 0.4
    assert log_loss(model, X, y) < log_loss(Logistic(model.features, (0.0, 0.0, 0.0)), X, y)


def test_a_stronger_penalty_shrinks_the_weights() -> None:
    X = [[1.0, float(i % 2)] for i in range(40)]
    y = [i % 2 for i in range(40)]
    loose, tight = fit(("bias", "x"), X, y, 0.01), fit(("bias", "x"), X, y, 10.0)
    assert abs(tight.weights[1]) < abs(loose.weights[1])


def test_thresholds_minimise_the_costs() -> None:
    rows = [cal.Row(Remark("table-1", "tea", "need", str(i)), "tea", (), "right") for i in range(10)]
    rows += [cal.Row(Remark("table-1", "none", "trap", f"n{i}"), "tea", (), "none") for i in range(10)]
    probs = [0.95] * 10 + [0.1] * 10
    act_at, offer_at, cost = cal.best_thresholds(rows, probs)
    assert cost == 10 * cal.COSTS["ask"]["none"]  # every need acted on, every none asked
    assert 0.1 < act_at <= 0.95 and offer_at <= act_at


def test_the_act_threshold_keeps_within_the_null_budget() -> None:
    null = cal.NullScores(tuple(f"s{i}" for i in range(100)), (0.99, 0.95, 0.91, 0.5))
    assert null.started(0.9) == 0.03 and null.started(0.96) == 0.01
    assert cal.lowest_act_at(null, 0.015) == 0.96  # 0.92-0.94 would start 2 of 100
    rows = [cal.Row(Remark("table-1", "tea", "need", str(i)), "tea", (), "right") for i in range(10)]
    act_at, _, _ = cal.best_thresholds(rows, [0.9] * 10, lowest_act_at=0.96)
    assert act_at >= 0.96  # the cheapest pair below the floor is not taken


def test_the_calibration_null_shares_no_sentence_with_the_evaluation_null() -> None:
    from bench.null import CALIBRATION_NULL_SIZE, NULL_SIZE, calibration_null, evaluation_null

    evaluation, calibration = evaluation_null(), calibration_null()
    assert len(set(evaluation)) == NULL_SIZE and len(set(calibration)) == CALIBRATION_NULL_SIZE
    assert not set(evaluation) & set(calibration)


def test_the_held_out_split_depends_on_the_text_only() -> None:
    rows = read_remarks()
    assert len(rows) >= 300 and sum(r.scene == "table-1" for r in rows) >= 300
    held = [r for r in rows if r.held_out]
    assert 0.25 < len(held) / len(rows) < 0.42
    assert all(is_held_out(r.text) == r.held_out for r in rows)
    assert not any(r.text in ("I am thirsty", "It is cold outside", "I am hungry") for r in rows)


def test_the_committed_model_matches_the_features() -> None:
    import json

    doc = json.loads(model_path().read_text(encoding="utf-8"))
    stores = {m["store"] for m in doc["models"]}
    assert {"wordnet", "wordnet+conceptnet"} <= stores
    for entry in doc["models"]:
        model = model_of(entry)
        assert isinstance(model, DecisionModel) and model.estimator.features[:len(FEATURES)] == FEATURES
        assert crossing(entry["features"])[0] == len(FEATURES)  # its crossings are of this htask's base features
        assert model.estimator.kind == entry.get("kind", "logistic") and entry["chosen"] in entry["cv_log_loss"]
        assert entry["cv_log_loss"][entry["chosen"]] == min(entry["cv_log_loss"].values())
        assert model.to_json() == entry  # the file's layout is DecisionModel.to_json's, which the calibration writes
        assert 0 < model.offer_at <= model.act_at
        assert entry["sample"]["rows_reaching_the_model"] > 100


def test_crossed_features_are_products_of_base_features() -> None:
    features = ("bias", "a", "b", "c", "a*c")
    assert inputs(features, [[1.0, 2.0, 5.0, 3.0]]).tolist() == [[1.0, 2.0, 5.0, 3.0, 6.0]]
    with pytest.raises(ValueError):
        crossing(("bias", "a", "a*z"))  # z is no base feature
    with pytest.raises(ValueError):
        crossing(("bias", "a*b", "a", "b"))  # crossings follow the base features


def test_a_crossing_lets_the_model_learn_evidence_that_counts_only_together() -> None:
    # y is likely only when a and b are both 1: no weighting of a and b alone gives that, their product does.
    rng = random.Random(5)
    X = [[1.0, float(rng.random() < 0.5), float(rng.random() < 0.5)] for _ in range(600)]
    y = [int(rng.random() < (0.9 if x[1] and x[2] else 0.1)) for x in X]
    plain = fit(("bias", "a", "b"), X, y, penalty=0.01)
    both = fit(("bias", "a", "b", "a*b"), X, y, penalty=0.01)
    assert log_loss(both, X, y) < log_loss(plain, X, y) - 0.05
    assert both.probability([1.0, 1.0, 1.0]) > 0.8 and both.probability([1.0, 1.0, 0.0]) < 0.2


def test_only_common_evidence_is_crossed() -> None:
    n = len(FEATURES)
    rare, common = FEATURES.index("future"), FEATURES.index("past")
    rows = []
    for i in range(100):
        x = [1.0] + [0.0] * (n - 1)
        x[common] = float(i % 2)
        x[rare] = float(i < 2)  # non-zero on 2% of the rows
        x[FEATURES.index("lift")] = 0.5 + i
        rows.append(cal.Row(Remark("table-1", "tea", "need", str(i)), "tea", tuple(x), "right"))
    features = cal.crossed_features(rows)
    assert features[:n] == FEATURES and "lift*past" in features
    assert not any("future" in f for f in features[n:])


def test_a_model_fitted_on_other_features_is_refused() -> None:
    from htask.core.errors import InvalidInput

    entry = {"store": "wordnet", "measure": "ppr", "features": ["bias"], "weights": {"bias": 0.0},
             "act_at": 0.9, "offer_at": 0.5}
    with pytest.raises(InvalidInput, match="calibrate_decision"):
        model_of(entry)


def test_layers_ontology_imports_no_recipes_and_bench_no_cli() -> None:
    """ontology/ never loads recipes/ (nor agent/, cli/); bench/ never loads cli/."""
    import subprocess
    import sys

    code = ("import sys, importlib, pkgutil, htask.ontology as o, bench\n"
            "for m in pkgutil.iter_modules(o.__path__): importlib.import_module('htask.ontology.' + m.name)\n"
            "bad = sorted(k for k in sys.modules if k.split('.')[:2] in (['htask','recipes'], ['htask','agent'], "
            "['htask','cli']))\n"
            "for m in ('calibrate_decision', 'policy_eval', 'remarks', 'scoring', 'say_e2e', 'tagger_eval'):\n"
            "    importlib.import_module('bench.' + m)\n"
            "bad += sorted(k for k in sys.modules if k.startswith('htask.cli'))\n"
            "print(bad)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


def test_the_choice_and_the_lift_policy_live_in_agent() -> None:
    """Issue 11 item 7: Algorithm 1 and the lift policy are the agent's; the ontology only perceives and scores."""
    import importlib.util

    assert importlib.util.find_spec("htask.agent.choice") and importlib.util.find_spec("htask.agent.policy")
    assert importlib.util.find_spec("htask.ontology.choice") is None
    assert importlib.util.find_spec("htask.ontology.policy") is None


def _boosted_data(seed: int, n: int = 500) -> tuple[list[list[float]], list[int]]:
    # P(y) rises only inside a band of a and when b is on: no single weight on a or b, or on their product, fits it.
    rng = random.Random(seed)
    X = [[1.0, rng.uniform(-3, 3), float(rng.random() < 0.5)] for _ in range(n)]
    y = [int(rng.random() < (0.9 if -1 < x[1] < 1 and x[2] else 0.1)) for x in X]
    return X, y


def test_boosted_trees_are_evaluated_as_scikit_learn_evaluates_them() -> None:
    np = pytest.importorskip("numpy")
    ensemble = pytest.importorskip("sklearn.ensemble")
    from bench.boosting import TreeConfig, fit_boosted

    X, y = _boosted_data(7)
    config = TreeConfig(trees=40, depth=3, rate=0.1)
    model = fit_boosted(("bias", "a", "b"), X, y, config)
    reference = ensemble.GradientBoostingClassifier(
        n_estimators=40, max_depth=3, learning_rate=0.1, min_samples_leaf=config.min_leaf,
        subsample=config.subsample, random_state=config.seed).fit(np.array(X), y)
    expected = reference.predict_proba(np.array(X))[:, 1]
    assert max(abs(model.probability(x) - p) for x, p in zip(X, expected)) < 1e-9
    assert model.probability([1.0, 0.0, 1.0]) > 0.7 and model.probability([1.0, 2.5, 1.0]) < 0.3
    assert log_loss(model, X, y) < log_loss(fit(("bias", "a", "b", "a*b"), X, y, 0.01), X, y) - 0.05


def test_boosted_trees_survive_their_json() -> None:
    tree = Tree(feature=(1, LEAF, 2, LEAF, LEAF), threshold=(0.5, 0.0, 0.25, 0.0, 0.0), left=(1, -1, 3, -1, -1),
                right=(2, -1, 4, -1, -1), value=(0.0, -1.0, 0.0, 0.5, 2.0))
    model = BoostedTrees(("bias", "a", "b"), base_score=-0.2, rate=0.5, trees=(tree, tree))
    again = BoostedTrees.from_json(model.features, model.to_json())
    for x in ([1.0, 0.0, 0.0], [1.0, 0.9, 0.1], [1.0, 0.9, 0.9], [1.0, 0.5, 0.25]):
        assert again.probability(x) == model.probability(x)
    # a = 0.9 > 0.5 goes right; b = 0.9 > 0.25 goes right again, to 2.0: z = -0.2 + 0.5 * (2.0 + 2.0)
    assert model.probability([1.0, 0.9, 0.9]) == pytest.approx(1 / (1 + 2.718281828459045 ** -1.8))
    assert tree.output([1.0, 0.5, 0.0]) == -1.0  # a threshold itself goes left


def test_a_tree_that_points_outside_itself_or_back_up_is_refused() -> None:
    with pytest.raises(ValueError):
        Tree(feature=(0, LEAF), threshold=(0.0, 0.0), left=(1, -1), right=(2, -1), value=(0.0, 1.0))
    with pytest.raises(ValueError):
        Tree(feature=(0, 0, LEAF), threshold=(0.0,) * 3, left=(1, 0, -1), right=(2, 2, -1), value=(0.0,) * 3)
    with pytest.raises(ValueError):
        BoostedTrees(("bias",), 0.0, 0.1, (Tree((3, LEAF, LEAF), (0.0,) * 3, (1, -1, -1), (2, -1, -1), (0.0,) * 3),))
    with pytest.raises(ValueError):  # -2 would read the vector from its end
        Tree(feature=(-2, LEAF, LEAF), threshold=(0.0,) * 3, left=(1, -1, -1), right=(2, -1, -1), value=(0.0,) * 3)


def test_a_boosted_entry_is_read_and_a_broken_one_refused() -> None:
    from htask.core.errors import InvalidInput

    leaf = {"feature": [LEAF], "threshold": [0.0], "left": [-1], "right": [-1], "value": [1.0]}
    entry = {"store": "wordnet", "measure": "ppr", "kind": "boosted_trees", "features": list(FEATURES),
             "trees": {"base_score": 0.0, "rate": 0.5, "trees": [leaf]}, "act_at": 0.9, "offer_at": 0.5}
    model = model_of(entry)
    assert model.probability([0.0] * len(FEATURES)) == pytest.approx(1 / (1 + 2.718281828459045 ** -0.5))
    with pytest.raises(InvalidInput, match="calibrate_decision"):
        model_of({**entry, "trees": {"base_score": 0.0, "rate": 0.5, "trees": [{**leaf, "left": []}]}})
    with pytest.raises(InvalidInput, match="calibrate_decision"):
        model_of({**entry, "kind": "forest"})
    with pytest.raises(InvalidInput, match="calibrate_decision"):
        model_of({**entry, "features": list(FEATURES) + ["lift*lead"]})  # trees weigh no crossing


def test_the_candidates_are_both_families() -> None:
    from bench.boosting import TREE_CONFIGS

    rows = [cal.Row(Remark("table-1", "tea", "need", str(i)), "tea", (1.0,) + (float(i % 2),) * (len(FEATURES) - 1),
                    "right" if i % 3 else "none") for i in range(30)]
    tried = cal.candidates(rows)
    assert [c.penalty for c in tried if c.kind == "logistic"] == list(cal.PENALTIES)
    assert [c.trees for c in tried if c.kind == "boosted_trees"] == list(TREE_CONFIGS)
    assert all(c.features == FEATURES for c in tried if c.kind == "boosted_trees")
    assert len({c.name for c in tried}) == len(tried)


def test_out_of_fold_probabilities_come_from_models_that_never_saw_the_row() -> None:
    class Memorise:
        """A candidate whose model knows its training rows by heart: P 1 for them, 0 for any other."""

        def fit(self, rows: list[cal.Row]) -> object:
            seen = {r.x for r in rows}
            return type("M", (), {"probability": staticmethod(lambda x: float(x in seen))})()

    rows = [cal.Row(Remark("table-1", "tea", "need", str(i)), "tea", (float(i),), "right") for i in range(40)]
    assert cal.out_of_fold(rows, Memorise()) == [0.0] * 40  # type: ignore[arg-type]
