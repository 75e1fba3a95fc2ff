"""``htask say`` with the five outcomes (issue 11): offer and --yes, decline, missing by name, --policy paper."""

from __future__ import annotations

import json

import pytest

from _store_access import store_location
from htask.agent.evidence import changes_the_speaker, handles_a_vessel


def say(cli, request, *args: str) -> dict:
    result = cli("say", *args, "--robot", "none", "--store", store_location(request, "conceptnet"), "--json")
    assert result.code == 0, result.stderr
    return json.loads(result.stdout)


@pytest.mark.slow
def test_an_offer_starts_nothing_and_yes_accepts_it(cli, request) -> None:
    doc = say(cli, request, "My fingers are freezing")
    kind = doc["decision"]["kind"]
    assert kind in ("act", "offer", "ask_low_score"), doc["decision"]
    if kind == "offer":
        assert doc["skill"] is None and "Shall I" in doc["reply"]
        assert doc["reply_kind"] == "offer"
        accepted = say(cli, request, "My fingers are freezing", "--yes")
        assert accepted["skill"] == doc["decision"]["proposed"] and accepted["reply_kind"] == "accept"
    elif kind == "act":
        assert doc["skill"] == doc["decision"]["skill"]


@pytest.mark.slow
def test_a_request_for_another_action_is_declined(cli, request) -> None:
    doc = say(cli, request, "Please mow the lawn")
    assert doc["decision"]["kind"] == "decline" and doc["skill"] is None
    assert "make tea" in doc["reply"] and "make a sandwich" in doc["reply"]


@pytest.mark.slow
@pytest.mark.parametrize("text", ["Could you fix my umbrella?", "Please bring me the newspaper",
                                  "Bring me the newspaper, Gromit"])  # a name is no thing a skill might make
def test_a_skills_verb_asked_of_a_thing_no_skill_makes_is_declined(cli, request, text: str) -> None:
    # *fix* and *bring* are every skill's verbs (a sandwich is fixed, tea brought), but not of an umbrella.
    doc = say(cli, request, text)
    assert doc["decision"]["kind"] == "decline" and doc["skill"] is None, doc["decision"]


@pytest.mark.slow
@pytest.mark.parametrize("text", ["Could you fix me a plate of something?", "Bring me something for the chills",
                                  "Could you make me a wibblenut?",  # a noun WordNet does not know may be food
                                  "Could I have a Bramblefizz?",  # a name alone names no thing at all
                                  # a thing described by what it is for, not named: the nouns say who or what else
                                  "Give us something to chew on, I've got a long drive home.",
                                  "Could I have something to wet my whistle?"])
def test_a_skills_verb_asked_of_a_container_or_a_need_is_not_declined(cli, request, text: str) -> None:
    doc = say(cli, request, text)
    assert doc["decision"]["kind"] != "decline", doc["decision"]


@pytest.mark.slow
def test_naming_a_skill_this_table_cannot_serve_says_what_is_missing(cli, request) -> None:
    doc = say(cli, request, "An espresso, please")
    assert doc["decision"]["kind"] == "missing_objects" and doc["skill"] is None
    assert doc["reply"].startswith("I have no coffee here.") and "I can make" in doc["reply"]


@pytest.mark.slow
@pytest.mark.parametrize("text,kind", [
    ("A latte, not tea", "missing_objects"),  # what the table serves is refused: coffee is what is meant
    ("No tea for me, an espresso instead", "missing_objects"),
])
def test_naming_a_missing_skill_and_refusing_a_served_one_says_what_is_missing(cli, request, text: str,
                                                                             kind: str) -> None:
    doc = say(cli, request, text)
    assert doc["decision"]["kind"] == kind and doc["skill"] is None, doc["decision"]
    assert doc["reply"].startswith("I have no coffee here."), doc["reply"]


@pytest.mark.slow
@pytest.mark.parametrize("text,missing", [
    ("Black coffee, two sugars, ta.", True),  # coffee by its product, tea only by sugar, one of its objects
    ("An espresso with two sugars", True),  # a kind of coffee
    ("Coffee or tea, whatever", False),  # tea by its product too: the table can serve it
])
def test_a_missing_product_named_beside_a_served_skills_object_says_what_is_missing(cli, request, text: str,
                                                                                   missing: bool) -> None:
    doc = say(cli, request, text)
    assert (doc["decision"]["kind"] == "missing_objects") is missing, doc["decision"]


@pytest.mark.slow
@pytest.mark.parametrize("text,missing", [
    ("Honestly, I just want to wrap my hands round a mug.", False),  # coffee's mug, but a vessel holds any drink
    ("Could you make me a mug of coffee with cream?", True),  # coffee by its product, in a mug
])
def test_a_missing_skill_named_only_by_its_vessel_is_not_missing(cli, request, text: str, missing: bool) -> None:
    doc = say(cli, request, text)
    assert (doc["decision"]["kind"] == "missing_objects") is missing, doc["decision"]


@pytest.mark.slow
def test_a_negated_feeling_or_want_is_asked_about_never_started(cli, request) -> None:
    # The last has no verb at all: an adjective on its own is a feeling, so its negation is seen too.
    for text in ("My cousin is not hungry", "We do not want any biscuits", "Not peckish at all, thanks"):
        doc = say(cli, request, text)
        assert doc["decision"]["kind"] == "ask_low_score" and doc["skill"] is None, doc["decision"]
        assert "negated" in doc["decision"]["reason"]
        # The person said what they do not want: the robot accepts it and only says what it can do.
        assert doc["reply"].startswith("All right. If you change your mind, I can make "), doc["reply"]


@pytest.mark.slow
def test_a_refusal_is_accepted_never_started(cli, request) -> None:
    for text in ("No, thanks.", "Nothing for me, I ate at noon"):
        doc = say(cli, request, text)
        assert doc["decision"]["kind"] == "ask_low_score" and doc["skill"] is None, doc["decision"]
        assert "refuses" in doc["decision"]["reason"] or "negated" in doc["decision"]["reason"]
        assert doc["reply"].startswith("All right."), doc["reply"]


@pytest.mark.slow
def test_policy_paper_always_acts_on_the_best_object(cli, request) -> None:
    doc = say(cli, request, "The bicycle is in the shed", "--policy", "paper")
    assert doc["decision"]["policy"] == "paper"
    assert doc["decision"]["kind"] == "act" and doc["skill"] in ("tea", "sandwich")


def test_an_unknown_policy_is_a_usage_error(cli) -> None:
    assert cli("say", "I am thirsty", "--policy", "always", "--store", "/nonexistent/never-built").code == 2


@pytest.mark.slow
@pytest.mark.parametrize("text,asks", [
    ("Could we have some tea?", 1.0),  # a question that names the skill asks for it
    ("A cheese sandwich would be nice", 1.0),  # so does a wish in the conditional
    ("We had tea with the neighbours yesterday", 0.0),  # a past narration asks for nothing
    ("Might I bother you for a slice of bread?", 1.0),  # a for-phrase on a verb names what is wanted
    ("Is it too early for a pot of tea?", 1.0),  # ... or on an adjective
    ("The recipe for this bread is my gran's.", 0.0),  # on a noun it says what that thing is for
    ("I have a real hankering for some bread.", 1.0),  # ... unless the noun is a feeling (WordNet's first sense)
    ("Remind me to buy lettuce tomorrow", 0.0),  # a request for another action asks for that action
])
def test_asking_for_a_named_skill_is_read_from_the_form(cli, request, text: str, asks: float) -> None:
    doc = say(cli, request, text)
    features = doc["decision"]["evidence"]["features"]
    assert features["names_proposed"] == 1.0, doc["decision"]
    assert features["asks_for_named"] == asks


@pytest.mark.slow
@pytest.mark.parametrize("text", ["Could you knock up some supper for me?", "Sort me out with something to drink"])
def test_a_request_about_eating_or_drinking_in_unlisted_verbs_is_not_declined(cli, request, text: str) -> None:
    # No recipe lists *knock* or *sort*, but supper is eaten and a drink drunk: what a skill makes.
    doc = say(cli, request, text)
    assert doc["decision"]["kind"] != "decline", doc["decision"]


@pytest.mark.parametrize("text,changes", [
    ("Warm me up, please", True),  # warm.v.01 is a verb of change, done to the speaker
    ("Feed me, robot", True),  # feed.v.01 is a verb of consumption
    ("Feed the cat", False),  # done to someone else
    ("Wash me a shirt", False),  # wash.v.01 is a verb of contact
])
def test_a_request_to_change_the_speakers_own_state(text: str, changes: bool) -> None:
    from htask.agent.form import remark_form
    from htask.ontology.analysis import analyze

    analysis = analyze(text)
    assert changes_the_speaker(analysis, remark_form(analysis).verb) is changes


@pytest.mark.parametrize("text,vessel", [
    ("Put the kettle on, would you?", True),  # kettle.n.01 is a vessel for liquids
    ("Pop the teapot on", True),
    ("Can you hold the ladder steady?", False),
    ("Could you carry these sacks to the trailer?", False),  # a sack is a container, but no vessel
])
def test_a_vessel_is_read_from_a_nouns_first_sense(text: str, vessel: bool) -> None:
    from htask.ontology.analysis import analyze

    assert handles_a_vessel(analyze(text)) is vessel


@pytest.mark.slow
@pytest.mark.parametrize("text,declined", [
    ("Pop the kettle on, would you?", False),  # a vessel: maybe a drink's first step
    ("Warm me up, please", False),  # the remedy of a need, asked of the robot
    ("Could you hold the ladder steady?", True),
    ("Feed the cat", True),
])
def test_an_unlisted_verb_is_declined_unless_it_serves_the_speaker_or_handles_a_vessel(
        cli, request, text: str, declined: bool) -> None:
    doc = say(cli, request, text)
    assert (doc["decision"]["kind"] == "decline") is declined, doc["decision"]


@pytest.mark.slow
@pytest.mark.parametrize("text,declined", [
    ("I'd love to play chess tonight", True),  # a wanted action no skill does
    ("I want to knit a scarf", True),
    ("I need to grab a bite", False),  # the words are about eating
    ("I'd like to warm up a bit", False),  # a change of one's own state may be the need itself
])
def test_a_desire_for_an_action_no_skill_does_is_declined(cli, request, text: str, declined: bool) -> None:
    doc = say(cli, request, text)
    assert (doc["decision"]["kind"] == "decline") is declined, doc["decision"]
