"""The comparison behind measured goldens: it forgives a measurement's last digits, nothing else."""

from __future__ import annotations

from _approx_text import mismatch

RUN = "Stage 1  (tick 2, t = 10.4 s)\n  0.1.0   PicknPlace Meat   running right |  1.00  0.096 yes no\n"


def test_identical_text_matches():
    assert mismatch(RUN, RUN) is None


def test_decimals_may_drift_a_little_and_padding_may_follow():
    drifted = RUN.replace("10.4 s", "10.5 s").replace("0.096", "0.097").replace("right |", "right  |")
    assert mismatch(RUN, drifted) is None


def test_a_changed_word_integer_node_or_big_drift_is_a_mismatch():
    for changed in (RUN.replace("Meat", "Lettuce"), RUN.replace("tick 2", "tick 3"),
                    RUN.replace("0.1.0", "0.1.1"), RUN.replace("10.4 s", "12.4 s"),
                    RUN.replace("running", "succeeded"), RUN.replace(" yes no", " no no"), RUN + "extra\n"):
        assert mismatch(RUN, changed) is not None, changed


def test_json_floats_drift_within_their_margins_and_nothing_else_does():
    from _approx_text import json_mismatch

    doc = {"time": 29.667, "actions": [{"object": "Bread1", "success": True, "tilt_deg": 0.3, "retargets": 0}]}
    assert json_mismatch(doc, {"time": 29.663, "actions": [{"object": "Bread1", "success": True, "tilt_deg": 0.9,
                                                           "retargets": 0}]}) is None
    for key, value in (("object", "Bread2"), ("success", False), ("tilt_deg", 2.0), ("retargets", 1)):
        changed = {"time": 29.667, "actions": [{**doc["actions"][0], key: value}]}
        assert json_mismatch(doc, changed) is not None, key
    assert json_mismatch(doc, {**doc, "time": 31.0}) is not None
    assert json_mismatch(doc, {"actions": doc["actions"], "time": 29.667}) is not None  # key order is output order


def test_walk_scores_may_round_the_other_way_in_their_last_digit_and_no_more():
    from _approx_text import WALK, json_mismatch

    table = "hot      0.1149  0.0195\nhungry   0.0091  0.2210\n"
    assert mismatch(table, table.replace("0.1149", "0.1148"), WALK) is None  # a rounding flip
    for changed in (table.replace("0.1149", "0.1147"), table.replace("0.0091", "0.0093"),
                    table.replace("hungry", "thirst"), table.replace("0.2210", "0.2310")):
        assert mismatch(table, changed, WALK) is not None, changed
    doc = {"rows": [{"word": "hot", "scores": {"Tea": 0.114875, "Bread": 0.009116}, "best": "Tea"}]}
    drifted = {"rows": [{"word": "hot", "scores": {"Tea": 0.114874, "Bread": 0.009115}, "best": "Tea"}]}
    assert json_mismatch(doc, drifted, WALK) is None
    moved = {"rows": [{"word": "hot", "scores": {"Tea": 0.114905, "Bread": 0.009116}, "best": "Tea"}]}
    assert json_mismatch(doc, moved, WALK) is not None  # 3e-5: beyond 0.01% and the last place
    assert json_mismatch(doc, {"rows": [{**drifted["rows"][0], "best": "Bread"}]}, WALK) is not None
