"""The remark's shape (htask.agent.shape): clauses, coordination, length, a thing described by no noun."""

from __future__ import annotations

import pytest

from htask.agent.shape import (MAX_CLAUSES, MAX_WORDS, SHAPE_FEATURES, clause_count, coordinates_clauses,
                               describes_a_thing, follows_an_event, shape_values, word_count)
from htask.ontology.analysis import analyze


def test_clauses_are_counted_where_they_hold_a_content_word() -> None:
    assert clause_count(analyze("Tea")) == 1
    assert clause_count(analyze("My feet ache, my hands are numb and I'm soaked")) == 3
    assert clause_count(analyze("I've been out since six, and I'm soaked")) == 1  # no content word before *and*
    assert clause_count(analyze("Well, ... tea")) == 1  # a clause of punctuation or closed-class words alone is none


@pytest.mark.parametrize("text,joins", [
    ("I'm soaked and I'm freezing", True),
    ("Bread and cheese, please", False),  # two nouns of one phrase
    ("I want to eat and drink", False),  # two verbs
    ("I'm soaked through", False),
])
def test_an_and_between_clauses_coordinates_them(text: str, joins: bool) -> None:
    assert coordinates_clauses(analyze(text)) is joins


@pytest.mark.parametrize("text,described", [
    ("Something hot would be lovely", True),
    ("Have you got anything to eat?", True),
    ("Anything filling will do", True),
    ("Something smells nice", False),  # the pronoun is the subject, not described
    ("I've got something in my eye", False),
])
def test_an_indefinite_pronoun_described_after_it(text: str, described: bool) -> None:
    assert describes_a_thing(analyze(text)) is described


def test_values_are_scaled_and_capped_in_the_features_order() -> None:
    long = analyze(" and ".join(["I walked for a mile"] * 10))
    assert word_count(long) > MAX_WORDS and clause_count(long) > MAX_CLAUSES
    assert shape_values(long) == (1.0, 1.0, 0.0, 1.0, 0.0)
    assert len(shape_values(analyze("Tea, please"))) == len(SHAPE_FEATURES)
    assert shape_values(analyze("Tea, please"))[3] == pytest.approx(2 / MAX_WORDS)


@pytest.mark.parametrize("text,after", [
    ("I'm starving after my run", True),
    ("Parched after shouting bids all day", True),
    ("After the match we went home", True),
    ("I'll look after it", False),  # a particle at the end of its phrase
    ("He came after", False),
])
def test_after_opening_a_phrase_tells_what_came_before(text: str, after: bool) -> None:
    assert follows_an_event(analyze(text)) is after
