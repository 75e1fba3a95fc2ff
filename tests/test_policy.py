"""Knowing when not to act: the decision rules, the calibration arithmetic, and the committed policy file."""

from __future__ import annotations

import json
from dataclasses import replace
from types import SimpleNamespace

import pytest

from htask.agent import policy
from htask.agent.choice import ScoredPair, choose
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.scene import resolve_scene

RECIPES = load_builtin_recipes()
USES = {s: tuple(t.categories) for s, t in RECIPES.items()}


def understanding(rows: dict[str, dict[str, float | None]]):
    """What decide() reads from an Understanding: the pairs, Algorithm 1's choice, the lifts (none: a set measure)."""
    pairs = [ScoredPair(word, item, score) for word, row in rows.items() for item, score in row.items()]
    return SimpleNamespace(pairs=tuple(pairs), choice=choose(pairs, USES), lifts={})


THRESHOLDS = policy.Thresholds(min_score=0.01, max_ratio=0.8, measure="jaccard", store="wordnet")


@pytest.fixture(scope="module")
def table1():
    return resolve_scene("table-1")


def test_clear_strong_choice_acts(table1):
    u = understanding({"thirst": {"tea": 0.05, "cup": 0.02, "bread": 0.01, "teapot": 0.09}})
    d = policy.decide(u, table1, RECIPES, THRESHOLDS)
    assert d.act and d.skill == "tea" and d.kind == policy.ACT
    assert d.skill_scores == {"tea": 0.05, "sandwich": 0.01}  # teapot belongs to no skill
    assert d.ratio == pytest.approx(0.2)


def test_weak_best_score_asks_and_names_candidates(table1):
    u = understanding({"bicycle": {"tea": 0.004, "bread": 0.001}})
    d = policy.decide(u, table1, RECIPES, THRESHOLDS)
    assert d.kind == policy.ASK_LOW and d.skill is None and d.proposed == "tea"
    assert d.candidates == ("tea", "sandwich")


def test_close_runner_up_asks(table1):
    u = understanding({"food": {"bread": 0.050, "sugar": 0.045}})
    d = policy.decide(u, table1, RECIPES, THRESHOLDS)
    assert d.kind == policy.ASK_CLOSE and d.skill is None
    assert set(d.candidates) == {"sandwich", "tea"} and d.candidates[0] == "sandwich"
    # the same scores with a looser margin act
    loose = replace(THRESHOLDS, max_ratio=0.95)
    assert policy.decide(u, table1, RECIPES, loose).skill == "sandwich"


def test_exact_tie_always_asks(table1):
    u = understanding({"snack": {"bread": 0.05, "sugar": 0.05}})
    assert policy.decide(u, table1, RECIPES, replace(THRESHOLDS, max_ratio=1.0)).kind == policy.ASK_CLOSE


def test_no_content_words_asks_with_every_possible_skill(table1):
    d = policy.decide(understanding({}), table1, RECIPES, THRESHOLDS)
    assert d.kind == policy.ASK_NOTHING and d.skill is None
    assert set(d.candidates) == {"tea", "sandwich"}  # coffee's objects are not on table-1


def test_uncalibrated_policy_follows_algorithm_1_and_says_so(table1):
    u = understanding({"bicycle": {"tea": 0.0001}})
    d = policy.decide(u, table1, RECIPES, policy.Thresholds(None, None, "jaccard", "wordnet", {"note": "x"}))
    assert d.skill == "tea" and d.notes and "uncalibrated" in d.notes[0]


def test_missing_objects_are_named_and_nothing_starts(table1):
    scene = replace(table1, objects=tuple(o for o in table1.objects if o.instance not in ("Sugar",)))
    u = understanding({"thirst": {"tea": 0.05, "bread": 0.01}})
    d = policy.decide(u, scene, RECIPES, THRESHOLDS)
    assert d.kind == policy.MISSING and d.skill is None and d.proposed == "tea"
    assert d.missing == (("Sugar", "sugar"),)


def test_or_needs_only_one_alternative(table1):
    sandwich = RECIPES["sandwich"]
    no_meat = replace(table1, objects=tuple(o for o in table1.objects if o.instance != "Meat"))
    assert policy.missing_instances(sandwich, no_meat) == []
    neither = replace(table1, objects=tuple(o for o in table1.objects if o.instance not in ("Meat", "Lettuce")))
    assert policy.missing_instances(sandwich, neither) == [("Meat", "meat")]
    one_bread = replace(table1, objects=tuple(o for o in table1.objects if o.instance != "Bread2"))
    assert policy.missing_instances(sandwich, one_bread) == [("Bread2", "bread")]


def test_decide_skill_checks_objects(table1):
    assert policy.decide_skill("tea", table1, RECIPES).skill == "tea"
    d = policy.decide_skill("coffee", table1, RECIPES)
    assert d.skill is None and {c for _, c in d.missing} == {"mug", "coffee", "milk"}


def test_percentile_matches_linear_interpolation():
    assert policy.percentile([1.0, 2.0, 3.0, 4.0], 50) == pytest.approx(2.5)
    assert policy.percentile([0.0, 10.0], 95) == pytest.approx(9.5)
    assert policy.percentile([5.0], 95) == 5.0
    with pytest.raises(ValueError):
        policy.percentile([], 50)


def test_null_statistics_and_thresholds():
    uses = {"tea": ("tea", "cup"), "sandwich": ("bread",)}
    rows = [None, {"tea": None, "cup": None, "bread": None}]  # two unknown lemmas
    rows += [{"tea": 0.0, "cup": 0.0, "bread": 0.0}] * 10  # unrelated
    rows += [{"tea": 0.02 * (i + 1), "cup": 0.0, "bread": 0.01 * (i + 1)} for i in range(30)]  # ratio 0.5 each
    null = policy.null_statistics(rows, uses)
    assert null.unknown == 2 and len(null.best) == 40
    assert len(null.ratios) == 30 and all(r == pytest.approx(0.5) for r in null.ratios)
    min_score, max_ratio = policy.thresholds_from_null(null)
    assert min_score == pytest.approx(policy.percentile(null.best, 95))
    assert max_ratio == pytest.approx(0.5)
    few = policy.null_statistics(rows[:15], uses)
    assert policy.thresholds_from_null(few)[1] is None  # too few to set a margin


def test_store_key():
    assert policy.store_key({"sources": [{"kind": "conceptnet"}, {"kind": "wordnet"}]}) == "wordnet+conceptnet"
    assert policy.store_key({"sources": [{"kind": "wordnet"}]}) == "wordnet"
    assert policy.store_key(None) == "unknown"


def test_load_thresholds_picks_measure_and_store(tmp_path):
    path = tmp_path / "policy.json"
    path.write_text(json.dumps({"format": policy.POLICY_FORMAT, "calibrations": [
        {"measure": "jaccard", "store": "wordnet", "min_score": 0.01, "max_ratio": 0.9},
        {"measure": "jaccard", "store": "wordnet+conceptnet", "min_score": 0.02, "max_ratio": None},
    ]}))
    wn = policy.load_thresholds("jaccard", {"sources": [{"kind": "wordnet"}]}, path)
    assert (wn.min_score, wn.max_ratio) == (0.01, 0.9) and wn.calibrated
    cn = policy.load_thresholds("jaccard", {"sources": [{"kind": "wordnet"}, {"kind": "conceptnet"}]}, path)
    assert (cn.min_score, cn.max_ratio) == (0.02, None)
    other = policy.load_thresholds("ppr", {"sources": [{"kind": "wordnet"}]}, path)
    assert not other.calibrated and "ppr" in other.provenance["note"]


def test_committed_policy_file_has_provenance():
    path = policy.policy_path()
    if not path.exists():
        pytest.skip("ontology/data/policy.json not generated yet (python -m bench.calibrate_policy --write)")
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert doc["format"] == policy.POLICY_FORMAT and doc["calibrations"]
    for entry in doc["calibrations"]:
        assert entry["sample"]["size"] >= 500 and isinstance(entry["sample"]["seed"], int)
        assert entry["store_manifest"]["sources"] and entry["scene"]["items"]
        if entry["measure"] == "ppr":
            # the lift replaces the raw score; a bigger table never gets a lower bar
            assert entry["min_score"] is None
            bars = [entry["min_lift"][str(k)] for k in sorted(map(int, entry["min_lift"]))]
            assert bars == sorted(bars) and bars[0] > 1.0
            assert entry["lift_null"]["remarks"] >= 500 and entry["lift_null"]["objects"] >= 100
            continue
        # the stored thresholds are the documented percentiles of the stored null quantiles
        assert entry["min_score"] == pytest.approx(entry["null_quantiles"]["best"]["95"], abs=1e-6)
        if entry["max_ratio"] is not None:
            assert entry["max_ratio"] == pytest.approx(entry["null_quantiles"]["ratio"]["95"], abs=1e-6)


# --------------------------------------------------------------------------- the lift check (ppr)

LIFT_THRESHOLDS = policy.Thresholds(None, 0.8, "ppr", "wordnet", {}, {1: 2.0, 4: 3.0, 8: 4.0})


def lifted(rows: dict[str, dict[str, float | None]], lifts: dict[str, float | None]):
    u = understanding(rows)
    return SimpleNamespace(pairs=u.pairs, choice=u.choice, lifts=lifts)


def test_min_lift_for_clamps_and_steps():
    t = LIFT_THRESHOLDS
    assert [t.min_lift_for(k) for k in (0, 1, 3, 4, 7, 8, 30)] == [2.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0]
    assert policy.Thresholds(0.1, None, "jaccard", "wordnet").min_lift_for(5) is None


def test_low_lift_asks_whatever_the_raw_score(table1):
    # A broad remark: a high raw cosine with tea, but no more than with any object (lift 1.1).
    u = lifted({"(utterance)": {"tea": 0.09, "bread": 0.02}},
               {"tea": 1.1, "bread": 0.9, "cup": 1.0, "sugar": 1.0, "meat": 1.0, "cheese": 1.0, "lettuce": 1.0,
                "teapot": 3.0})
    d = policy.decide(u, table1, RECIPES, LIFT_THRESHOLDS)
    assert d.kind == policy.ASK_LOW and d.skill is None and d.proposed == "tea"
    # seven candidates (the teapot belongs to no skill): the 4-object bar applies
    assert d.lift == pytest.approx(1.1) and d.min_lift == 3.0
    assert "1.10 times" in d.reason and "7 objects" in d.reason


def test_high_lift_acts_even_with_a_small_raw_score(table1):
    u = lifted({"(utterance)": {"tea": 0.004, "bread": 0.001}},
               {"tea": 5.0, "bread": 1.0, "cup": 2.0, "sugar": 1.2})
    d = policy.decide(u, table1, RECIPES, LIFT_THRESHOLDS)
    assert d.act and d.skill == "tea" and d.lift == 5.0 and d.min_lift == 3.0
    assert d.to_json()["lift"] == 5.0 and d.to_json()["min_lift"] == 3.0


def test_lift_thresholds_match_the_maximum_of_uniforms():
    # Independent U(0,1) lifts: the best of k has CDF x**k, so its 95th percentile is 0.95**(1/k).
    import numpy as np

    null = np.random.default_rng(3).random((400, 60))
    bars = policy.lift_thresholds(null, (1, 2, 5, 10), draws=50, seed=1)
    for k, bar in bars.items():
        assert bar == pytest.approx(0.95 ** (1 / k), abs=0.006)
    assert list(bars) == [1, 2, 5, 10] and list(bars.values()) == sorted(bars.values())
    assert 61 not in policy.lift_thresholds(null, (61,), draws=1, seed=1)  # more objects than the null has


def test_load_thresholds_reads_min_lift(tmp_path):
    path = tmp_path / "policy.json"
    path.write_text(json.dumps({"format": policy.POLICY_FORMAT, "calibrations": [
        {"measure": "ppr", "store": "wordnet", "min_score": None, "max_ratio": 0.9, "min_lift": {"1": 2.0, "7": 4.5}},
    ]}))
    t = policy.load_thresholds("ppr", {"sources": [{"kind": "wordnet"}]}, path)
    assert t.calibrated and t.min_score is None and t.min_lift == {1: 2.0, 7: 4.5} and t.min_lift_for(9) == 4.5
