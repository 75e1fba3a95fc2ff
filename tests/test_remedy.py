"""A skill remedies a remark when ConceptNet gives its product the property WordNet opposes to the remark's."""

from __future__ import annotations

import pytest

from _store_access import store_location
from htask.agent.choice import understand
from htask.agent.remedy import adjective_heads, opposites, remedies
from htask.ontology.objects import skill_uses
from htask.ontology.properties import concept_properties
from htask.ontology.store import open_memory
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.scene import resolve_scene


def test_opposites_and_heads_come_from_wordnet() -> None:
    assert opposites("cold.a.01") == {"hot.a.01"}
    assert adjective_heads("hot") == {"hot.a.01"}
    assert adjective_heads("frigid") and not adjective_heads("stapler")


@pytest.mark.slow
def test_conceptnet_gives_properties_and_a_store_without_it_none(request) -> None:
    with_cn = open_memory(store_location(request, "conceptnet"))
    assert "hot" in concept_properties(with_cn, "tea") and "cold" in concept_properties(with_cn, "snow")
    assert all("_" not in p for p in concept_properties(with_cn, "snow"))  # one-word properties only
    assert concept_properties(open_memory(store_location(request, "wordnet")), "tea") == frozenset()


@pytest.mark.slow
def test_tea_remedies_a_remark_about_snow_and_a_sandwich_does_not(request) -> None:
    memory = open_memory(store_location(request, "conceptnet"))
    uses = skill_uses(load_builtin_recipes())
    scene = resolve_scene("table-1")
    u = understand("The whole valley lies under deep snow", scene, memory, uses=uses)
    assert remedies(u, "tea") and not remedies(u, "sandwich")
    plain = understand("The invoice lies on the desk", scene, memory, uses=uses)
    assert not remedies(plain, "tea")


@pytest.mark.slow
def test_a_word_for_a_time_says_when_not_what(request) -> None:
    # ConceptNet 4 holds "today is cold"; "today" dates the remark and is not what it is about.
    memory = open_memory(store_location(request, "conceptnet"))
    assert "cold" in concept_properties(memory, "today")
    u = understand("The library closed early today", resolve_scene("table-1"), memory, uses=skill_uses(load_builtin_recipes()))
    assert not remedies(u, "tea")


def test_a_words_own_gloss_says_what_it_is_like() -> None:
    from htask.agent.remedy import _gloss_words

    # frozen.a.01: "turned into ice; affected by freezing or by long and severe cold"
    assert "cold" in _gloss_words("frozen", "a")
    assert _gloss_words("frozen", "n") == ()  # WordNet has no noun *frozen*
    # chill.n.01: "coldness due to a cold environment"; only the first sense in the sentence's part of speech
    assert "cold" in _gloss_words("chill", "n")
    assert "cold" not in _gloss_words("snack", "n")


@pytest.mark.slow
def test_tea_remedies_being_frozen_through_the_adjectives_gloss(request) -> None:
    memory = open_memory(store_location(request, "conceptnet"))
    u = understand("Honestly, we are frozen", resolve_scene("table-1"), memory, uses=skill_uses(load_builtin_recipes()))
    assert remedies(u, "tea") and not remedies(u, "sandwich")


@pytest.mark.slow
def test_a_negated_state_is_read_as_its_opposite(request) -> None:
    """"I can't get warm": not warm is cool (warm's antonym) or cold (the antonym of hot, which WordNet sees with
    warm), and tea is hot; "It's not cold in here" speaks of no cold that tea would remedy."""
    memory = open_memory(store_location(request, "conceptnet"))
    uses, scene = skill_uses(load_builtin_recipes()), resolve_scene("table-1")
    assert remedies(understand("I just can't get warm", scene, memory, uses=uses), "tea")
    assert not remedies(understand("It's not cold in here", scene, memory, uses=uses), "tea")


@pytest.mark.slow
def test_an_adjective_before_a_food_or_drink_describes_it_not_the_speaker(request) -> None:
    memory = open_memory(store_location(request, "conceptnet"))
    uses, scene = skill_uses(load_builtin_recipes()), resolve_scene("table-1")
    assert not remedies(understand("They sell cold lemonade at the fair", scene, memory, uses=uses), "tea")
    assert remedies(understand("They stood in the cold wind at the fair", scene, memory, uses=uses), "tea")


@pytest.mark.slow
def test_the_one_skill_that_remedies_a_sensation_is_proposed(request) -> None:
    """A sensation of the body (no drive) that only tea's product remedies proposes tea whatever the walk reached
    first; a drive, or a proposal that already remedies, is left alone."""
    from htask.agent.remedy import feels_a_sensation, remedying_skill
    from htask.ontology.analysis import analyze

    assert feels_a_sensation(analyze("My whole body is cold.")) and not feels_a_sensation(analyze("I'm cold and hungry."))
    # A negated adjective states the sensation it lacks: not warm is cold, not happy is no sensation
    assert feels_a_sensation(analyze("She just can't get warm.")) and not feels_a_sensation(analyze("He's not happy."))
    memory = open_memory(store_location(request, "conceptnet"))
    uses = skill_uses(load_builtin_recipes())
    scene = resolve_scene("table-1")
    possible = ["sandwich", "tea"]
    cold = understand("My whole body is cold.", scene, memory, uses=uses)
    assert remedying_skill(cold, "sandwich", possible) == "tea"
    assert remedying_skill(cold, "tea", possible) is None
    hungry = understand("I'm cold and hungry.", scene, memory, uses=uses)
    assert remedying_skill(hungry, "sandwich", possible) is None
    unwarmed = understand("She just can't get warm.", scene, memory, uses=uses)
    assert remedying_skill(unwarmed, "sandwich", possible) == "tea"
