"""A remark's subject: the speaker, someone else, a thing, or none (a dummy *it* or *there*)."""

from __future__ import annotations

import pytest

from htask.agent.subject import NONE, OTHER, SPEAKER, THING, subject_of
from htask.ontology.analysis import analyze


@pytest.mark.parametrize("text,expected", [
    ("I am starving", SPEAKER),
    ("We were soaked through", SPEAKER),
    ("My fingers are numb", SPEAKER),  # a part of the speaker's body
    ("Her fingers are numb", OTHER),  # ... of someone else's
    ("The porters on the early shift look frozen", OTHER),  # the head before the prepositional phrase
    ("Our cat is hungry again", OTHER),  # an animal
    ("She is parched", OTHER),
    ("The fridge has stopped working", THING),
    ("Hot soup gives me hiccups", THING),  # a base form after its subject is a present tense
    ("It is bitter out there", NONE),  # a dummy subject: the speaker's surroundings
    ("There is a draught in this hall", NONE),
    ("Walked home in the sleet", SPEAKER),  # the subject left out
    ("Bring me a scone", SPEAKER),  # an imperative has no subject of its own
    ("Frozen.", SPEAKER),  # no verb at all
])
def test_the_subject_of_the_first_clause(text: str, expected: str) -> None:
    assert subject_of(analyze(text)) == expected


def test_a_contrast_is_read_from_its_point() -> None:
    analysis = analyze("The kettle is broken, but I am fine")
    point = next(i for i, t in enumerate(analysis.tokens) if t.text == "I")
    assert subject_of(analysis) == THING
    assert subject_of(analysis, point) == SPEAKER
