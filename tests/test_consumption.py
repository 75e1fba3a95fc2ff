"""Eating and drinking, read from WordNet (htask.agent.consumption), and how the decision uses them."""

from __future__ import annotations

import json

import pytest

from _store_access import store_location
from htask.agent.consumption import (DRINK, EAT, KIND_NOUNS, KIND_VERBS, consumed, declines_to_consume, remark_kinds,
                                     serving_skill, skill_kind, word_kinds)
from htask.ontology.analysis import analyze
from htask.ontology.wordnet_source import open_wordnet


@pytest.mark.parametrize("lemma,pos,kinds", [
    ("breakfast", "n", {EAT}),  # a meal, a kind of food
    ("lemonade", "n", {DRINK}),  # a beverage
    ("gulp", "v", {DRINK}),  # a way to drink
    ("devour", "v", {EAT}),
    ("famished", "a", {EAT}),  # "extremely hungry"; hunger is "a physiological need for food"
    ("thirsty", "a", {DRINK}),  # thirst is "a physiological need to drink"
    ("drink", "n", {DRINK}),  # first "a single serving of a beverage": a quantity, of what its gloss names
    ("bite", "n", {EAT}),  # a wound first, then "a small amount of solid food"
    ("nibble", "n", {EAT}),  # "gentle biting", a kind of eating
    ("sip", "n", {DRINK}),  # "a small drink", two glosses deep
    ("helping", "n", {EAT}),  # "an individual quantity of food or drink": food is a root, drink only a quantity
    ("lunchtime", "n", {EAT}),  # "the customary or habitual hour for eating lunch": an hour, of what its gloss says
    ("bedtime", "n", set()),  # an hour of the day too, for nothing eaten
    ("thursday", "n", set()),  # a time period, "the fifth day of the week": *fifth* is first a measure of liquor
    ("fortnight", "n", set()),  # "a period of fourteen consecutive days"
    ("cup", "n", set()),  # a container, then "the quantity a cup will hold": of nothing its gloss names
    ("chilly", "a", set()),  # a sensation, but of nothing to eat or drink
    ("stapler", "n", set()),
])
def test_word_kinds(lemma: str, pos: str, kinds: set[str]) -> None:
    assert word_kinds(lemma, pos) == kinds


def test_the_roots_are_wordnets_division_of_what_is_consumed() -> None:
    wn = open_wordnet()
    roots = {kind: [root for k, root in KIND_NOUNS if k == kind] for kind in (DRINK, EAT)}
    assert "drinking" in wn.synset(roots[DRINK][0]).definition()  # a beverage: "any liquid suitable for drinking"
    assert "consuming liquids" in wn.synset(roots[DRINK][1]).definition()  # the act of drinking
    assert "consuming food" in wn.synset(roots[EAT][1]).definition()  # the act of eating
    assert "liquids" in wn.synset(dict(KIND_VERBS)[DRINK]).definition()
    assert "solid food" in wn.synset(dict(KIND_VERBS)[EAT]).definition()


def test_a_negated_word_says_nothing_of_what_is_wanted() -> None:
    assert remark_kinds(analyze("He is not thirsty, only famished")) == {EAT}
    assert remark_kinds(analyze("She is thirsty and famished")) == {EAT, DRINK}
    assert remark_kinds(analyze("We never got any breakfast")) == {EAT}  # all covered: a lack of what it names
    assert remark_kinds(analyze("Not a drop of lemonade since breakfast")) == {DRINK}  # a meal as a time
    assert remark_kinds(analyze("I had breakfast early, and I would love a lemonade")) == {DRINK}  # eaten already
    assert remark_kinds(analyze("The nurse told us not to eat before the scan")) == set()  # forbidden, not lacked
    assert remark_kinds(analyze("We have nothing to eat")) == {EAT}  # a lack
    assert remark_kinds(analyze("My uncle doesn't drink")) == set()  # a habit, no lack
    assert remark_kinds(analyze("My uncle didn't drink anything")) == {DRINK}  # a lack
    # A contrast's point is what is meant: what comes before it is set aside, not lacked
    assert remark_kinds(analyze("He is not peckish at all, just chilled to the bone")) == set()


def test_a_sense_the_corpora_never_tagged_is_not_what_a_word_is_about() -> None:
    from htask.agent.senses import first_senses, usual_senses

    # screwdriver.n.01, the tool, was tagged in WordNet's corpora; n.02, the cocktail, never was
    assert usual_senses("screwdriver", "n", 2) == first_senses("screwdriver", "n", 1)
    assert remark_kinds(analyze("Could you hand me that screwdriver?")) == set()
    # no sense of *nibble* was ever tagged: all are kept, and its third eats
    assert usual_senses("nibble", "v", 3) == first_senses("nibble", "v", 3)


def test_skills_are_drunk_or_eaten_by_their_own_sense() -> None:
    assert (skill_kind("tea"), skill_kind("coffee"), skill_kind("sandwich")) == (DRINK, DRINK, EAT)
    assert skill_kind("zzq_unknown_skill") is None


def test_the_serving_skill_replaces_only_a_proposal_of_the_other_kind() -> None:
    scores = {"tea": 0.3, "coffee": 0.2, "sandwich": 0.1}
    skills = ["coffee", "sandwich", "tea"]
    assert serving_skill(frozenset({EAT}), "tea", skills, scores) == "sandwich"
    assert serving_skill(frozenset({DRINK}), "sandwich", skills, scores) == "tea"  # the best-scoring drink
    assert serving_skill(frozenset({EAT}), "sandwich", skills, scores) is None  # already serves it
    assert serving_skill(frozenset({EAT, DRINK}), "tea", skills, scores) is None  # about both: no evidence
    assert serving_skill(frozenset(), "tea", skills, scores) is None
    assert serving_skill(frozenset({EAT}), "tea", ["coffee", "tea"], scores) is None  # nothing here serves it
    assert serving_skill(frozenset({EAT}), "zzq_unknown_skill", skills, scores) is None


@pytest.mark.parametrize("text,kinds", [
    ("We just had an enormous breakfast", {EAT}),  # a verb of consuming with a food after it
    ("She already ate", {EAT}),
    ("He drank two lemonades", {DRINK}),
    ("They have not eaten since noon", set()),  # the lack, not the meal
    ("I've eaten nothing today", set()),
    ("We skipped breakfast", set()),  # skipping is no way of consuming
    ("I had breakfast early, and I would love a lemonade", {EAT}),
    ("The kids are back from a birthday lunch", {EAT}),  # back from a meal: they have had it
    ("Back from the shops and starving", set()),  # back from somewhere else
    ("All we've had today is a biscuit", set()),  # *all* and *only* restrict it to too little
    ("I've only drunk one lemonade since noon", set()),
    ("I had a pie on the ferry", {EAT}),  # a pie is solid food only (food.n.02), no nutrient
    ("We grew apples", set()),  # solid food, but no verb of consuming took it
    ("I'm full, thanks", {EAT, DRINK}),  # full.s.03, "filled to satisfaction with food or drink"
    ("We're replete", {EAT, DRINK}),
    ("No more food, I'm stuffed", {EAT, DRINK}),  # stuffed.s.02, "crammed with food": a way of being full.a.01
    ("The turkey is stuffed", set()),  # not the speaker
    ("I'm full of energy today", set()),  # full of something else
    ("The bus is full", set()),  # not the speaker
    ("I'm not full yet", set()),
])
def test_consumed(text: str, kinds: set[str]) -> None:
    assert consumed(analyze(text)) == kinds


@pytest.mark.slow
def test_the_decision_proposes_what_the_words_ask_to_eat(cli, request) -> None:
    result = cli("say", "We skipped breakfast and now we could devour anything", "--robot", "none",
                 "--store", store_location(request, "conceptnet"), "--json")
    assert result.code == 0, result.stderr
    decision = json.loads(result.stdout)["decision"]
    assert decision["proposed"] == "sandwich", decision
    assert decision["evidence"]["features"]["serves_kind"] == 1.0


@pytest.mark.parametrize("text,declines", [
    ("I couldn't drink another drop", True),  # a modal, a negation, a verb of drinking: a refusal
    ("She won't have anything, thanks", True),
    ("I haven't eaten since noon", False),  # a lack, no modal
    ("We can't get the car to start", False),  # not a verb of consuming
])
def test_declining_to_consume(text: str, declines: bool) -> None:
    assert declines_to_consume(analyze(text)) is declines


def test_a_noun_after_of_is_asked_for_only_after_a_quantity() -> None:
    from types import SimpleNamespace

    from htask.agent.evidence import asked_skills, named_skills
    from htask.recipes.loader import load_builtin_recipes

    recipes = load_builtin_recipes()

    def remark(text: str) -> SimpleNamespace:
        return SimpleNamespace(analysis=analyze(text))

    assert "sandwich" in named_skills(remark("We adore the aroma of fresh bread"), recipes)
    assert "sandwich" not in asked_skills(remark("We adore the aroma of fresh bread"), recipes)  # the aroma is wanted
    assert "tea" in asked_skills(remark("I would adore a pot of tea"), recipes)  # a pot holds what is wanted
    assert "tea" in asked_skills(remark("Any chance of some tea"), recipes)


def test_a_container_before_of_gives_way_to_any_noun_after_it() -> None:
    """"a cup of cocoa": the cup (one of tea's objects) holds what is meant, which names no skill here."""
    from types import SimpleNamespace

    from htask.agent.evidence import named_skills
    from htask.recipes.loader import load_builtin_recipes

    recipes = load_builtin_recipes()
    assert "tea" not in named_skills(SimpleNamespace(analysis=analyze("Could I have a cup of cocoa?")), recipes)
    assert "tea" in named_skills(SimpleNamespace(analysis=analyze("Could I have a cup, please?")), recipes)


def test_an_animal_is_named_by_a_nouns_first_sense_unless_it_is_eaten() -> None:
    from htask.agent.evidence import names_an_animal

    assert names_an_animal(analyze("My dog is always hungry."))
    assert names_an_animal(analyze("The neighbour's cat was starving."))
    assert not names_an_animal(analyze("My son is always hungry."))  # a person is no animal in WordNet
    assert not names_an_animal(analyze("I fancy some fish."))  # fish is eaten (its second sense)
