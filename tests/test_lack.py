"""What a remark says is lacking, read from WordNet's glosses (htask.agent.lack), and the skill that fills it."""

from __future__ import annotations

import pytest

from htask.agent.lack import adjective_lacks, filling_skill, fills_a_lack, gloss_lacks
from htask.ontology.analysis import analyze


def test_a_gloss_says_what_is_lacking() -> None:
    # dry.a.01: "free from liquid or moisture; lacking natural or normal moisture or depleted of water; ..."
    assert {"liquid.n.01", "moisture.n.01", "water.n.01"} <= gloss_lacks("dry.a.01")
    assert not gloss_lacks("red.s.01")  # a gloss with no marker of absence lacks nothing


def test_a_satellite_is_read_with_the_heads_it_is_similar_to() -> None:
    # *parched* is first "dried out by heat or excessive exposure to sunlight", similar to *dry*.
    assert "liquid.n.01" in adjective_lacks("parched")
    assert not adjective_lacks("happy")


@pytest.mark.parametrize("text,skill,fills", [
    ("I'm parched.", "tea", True),  # tea is a beverage, and a beverage a liquid
    ("I'm parched.", "sandwich", False),
    ("My throat is so dry.", "tea", True),
    ("I am starved.", "sandwich", True),  # starved: "suffering from lack of food"
    ("I love a dry sherry.", "tea", False),  # an adjective before a drink describes it
    ("The sky is blue.", "tea", False),
    ("She is not starved, only parched.", "sandwich", False),  # what a contrast sets aside lacks nothing
    ("She is not starved, only parched.", "tea", True),
])
def test_a_product_that_is_a_kind_of_what_is_lacking_fills_it(text: str, skill: str, fills: bool) -> None:
    assert fills_a_lack(analyze(text), skill) is fills


def test_the_one_skill_that_fills_a_lack_is_proposed_instead() -> None:
    possible = ["tea", "sandwich"]
    assert filling_skill(analyze("Ugh, I'm parched."), "sandwich", possible) == "tea"
    assert filling_skill(analyze("Ugh, I'm parched."), "tea", possible) is None  # the proposal already fills it
    assert filling_skill(analyze("I am starved."), "tea", possible) is None  # both fill it: no swap
