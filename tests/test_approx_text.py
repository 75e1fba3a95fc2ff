"""The comparison behind physics goldens: it forgives a measurement's last digits, nothing else."""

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
