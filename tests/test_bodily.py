"""A remark states a bodily state when WordNet files one of its words under a drive or a bodily sensation."""

from __future__ import annotations

import pytest

from htask.agent.bodily import BODILY_ROOTS, bodily_synsets, is_bodily, states_bodily
from htask.ontology.analysis import analyze
from htask.ontology.wordnet_source import open_wordnet


@pytest.mark.parametrize("text,expected", [
    ("She is ravenous", True),  # a satellite of hungry: hunger is a drive
    ("My toes feel frosty", True),  # similar to cold, whose noun is a sensation
    ("The lawn is soggy", False),  # a condition of things
    ("He felt gloomy", False),  # an emotion
    ("The invoice is overdue", False),
    ("The runners were dehydrated", True),  # a participle with no bodily sense of its own: its verb's
    ("The figs were dried", False),  # ... only when the verb's senses are bodily
])
def test_remarks(text: str, expected: bool) -> None:
    assert states_bodily(analyze(text)) is expected


def test_the_roots_are_wordnet_synsets_with_the_meaning_the_docstring_gives() -> None:
    wn = open_wordnet()
    glosses = {name: wn.synset(name).definition() for name in BODILY_ROOTS}
    assert "physiological" in glosses["drive.n.09"] and "need" in glosses["drive.n.09"]
    assert "sensation" in glosses["somesthesia.n.01"]


def test_the_part_of_speech_decides() -> None:
    # Only senses in the part of speech the sentence gives count: "ravenous" is no verb.
    assert is_bodily("cold", "a") and is_bodily("ravenous", "a")
    assert not is_bodily("gloomy", "a")
    assert not is_bodily("ravenous", "v")


def test_the_synsets_below_the_roots_are_those_above_which_a_root_lies() -> None:
    wn = open_wordnet()
    below = bodily_synsets()
    assert BODILY_ROOTS <= below and len(below) > len(BODILY_ROOTS)
    for name in below:
        ancestors = {name} | {h.name() for h in wn.synset(name).closure(lambda s: s.hypernyms())}
        assert ancestors & BODILY_ROOTS, name


def test_an_adjective_that_describes_a_food_or_drink_states_nothing_of_the_speaker() -> None:
    """"Iced drinks hurt my teeth": *iced*/*cold* say what the drinks are like; "I'm cold" says how I am."""
    from htask.agent.bodily import states_bodily
    from htask.agent.consumption import describes_a_consumable
    from htask.ontology.analysis import analyze

    drinks = analyze("Cold drinks hurt my teeth.")
    assert states_bodily(drinks) and not states_bodily(drinks, 0, lambda p, at: describes_a_consumable(drinks, p, at))
    me = analyze("I am cold.")
    assert states_bodily(me, 0, lambda p, at: describes_a_consumable(me, p, at))


def test_a_drive_towards_something_not_eaten_or_drunk_states_no_need() -> None:
    """"Hungry for success" is ambition: the drive's *for* object is nothing eaten or drunk, so the remark states no
    bodily need and is about no eating; "hungry for a bowl of soup" and a drive with no object are needs still."""
    from htask.agent.bodily import drive_synsets, is_drive, states_bodily
    from htask.agent.consumption import drives_towards_another_thing, remark_kinds
    from htask.ontology.analysis import analyze

    assert {"hunger.n.01", "thirst.n.01"} <= drive_synsets() and "cold.n.03" not in drive_synsets()
    assert is_drive("famished", "a") and not is_drive("chilly", "a")
    for text, need in (("We are hungry for a win this season.", False), ("She is thirsty for knowledge.", False),
                       ("I'm hungry for a bowl of soup.", True), ("I'm so hungry.", True),
                       ("I'm cold for the first time this year.", True)):  # cold is no drive
        remark = analyze(text)
        assert states_bodily(remark, 0, lambda p, at: drives_towards_another_thing(remark, p, at)) is need, text
        assert bool(remark_kinds(remark)) is need or "cold" in text, text


def test_a_part_of_the_digestive_system_is_read_from_part_holonyms() -> None:
    """The throat, the tongue and the stomach are parts of WordNet's digestive system, a knee and a toe are not."""
    from htask.agent.bodily import names_digestive_part
    from htask.ontology.analysis import analyze

    for text, digestive in (("My throat is sore.", True), ("My tummy is rumbling.", True),
                            ("I burnt my tongue.", True), ("My knee aches.", False), ("I stubbed my toe.", False),
                            ("The bus is late.", False)):
        assert names_digestive_part(analyze(text)) is digestive, text
