"""Whether a negation denies the remark's need or only something beside it (htask.agent.denial)."""

from __future__ import annotations

import pytest

from htask.agent.form import remark_form
from htask.ontology.analysis import analyze


@pytest.mark.parametrize("text", [
    "I am not thirsty",
    "Not peckish at all, thanks",  # no verb: the adjective is the head
    "We do not want any biscuits",
    "Don't bring the soup",
    "Please never fetch the paper again",
    "No, thanks.",  # a refusal, whatever follows
    "Nothing for me, I'm fine",
    "No soup for us, thanks",
    "We ate at noon, so nothing for us today",  # the refusing clause need not come first
    "I'm not cold, not at all",
])
def test_a_negated_head_or_a_refusal_denies(text: str) -> None:
    form = remark_form(analyze(text))
    assert form.negated and form.denied, form


@pytest.mark.parametrize("text", [
    "I'm not chilly, just famished.",  # the point of the contrast is the hunger, which nothing negates
    "Don't want anything to eat, just something hot to drink.",
    "I don't want anything to eat, but I'm absolutely freezing.",
    "No soup for me, but I'd take a bowl of porridge.",  # a refusal before the point refuses what it sets aside
])
def test_a_negation_before_the_point_of_a_contrast_denies_nothing(text: str) -> None:
    form = remark_form(analyze(text))
    assert form.negated and not form.denied, form


def test_a_negated_need_at_the_point_of_a_contrast_denies() -> None:
    """"It's freezing outside but I'm not cold": the cold outside is set up, and the speaker's is denied."""
    assert remark_form(analyze("It's freezing outside but I'm not cold")).denied


@pytest.mark.parametrize("text", [
    "I just can't get warm",  # not warm: the opposite state, which may be the need itself
    "Any snack will do, I'm not fussy",  # a state that says nothing of a need
])
def test_a_negated_feeling_that_is_no_state_of_need_denies_nothing(text: str) -> None:
    form = remark_form(analyze(text))
    assert form.negated and not form.denied, form


@pytest.mark.parametrize("text", [
    "I am so sleepy I can't think",  # the negation comes after the feeling
    "Soup, please, no onions",  # it scopes over the onions, not the soup
    "Porridge, please, and not too sweet",  # a clause of its own
    "My feet are all blistered, I haven't sat down today",  # the head is the participle of the first clause
    "A blanket would be lovely, if it's no bother",
    "I'm not sure, but I think I'm sleepy",  # one head is negated, the other is not
    "Something warm, please, I can't feel my toes",  # the request asks for something warm
])
def test_a_negation_beside_the_head_does_not_deny(text: str) -> None:
    form = remark_form(analyze(text))
    assert form.negated and not form.denied, form


def test_a_refusal_without_a_negator_denies() -> None:
    assert remark_form(analyze("Nope")).denied and remark_form(analyze("Nah, thanks")).denied


def test_a_question_or_narration_is_never_denied_except_as_a_refusal() -> None:
    assert not remark_form(analyze("Isn't the shop open today?")).denied
    assert not remark_form(analyze("The bus did not come")).denied


def test_and_or_between_two_words_of_one_kind_keep_one_clause() -> None:
    """"not to eat or drink": the *or* joins two verbs, so the *not* covers both; before a subject it opens a
    clause."""
    from htask.agent.denial import clauses, in_negation_scope

    tokens = analyze("You are not to eat or drink anything").tokens
    drink = next(i for i, t in enumerate(tokens) if t.text == "drink")
    assert tokens[drink].tag.startswith("VB") and in_negation_scope(tokens, drink)
    tokens = analyze("I am not sleepy and I am freezing").tokens
    freezing = next(i for i, t in enumerate(tokens) if t.text == "freezing")
    assert not in_negation_scope(tokens, freezing) and len(set(clauses(tokens))) == 2
