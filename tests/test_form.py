"""The remark's form from grammar (htask.agent.form): greetings, questions, requests, desires, feelings."""

from __future__ import annotations

import pytest

from htask.agent.form import appraises, is_desire_verb, opens_with_a_fragment, remark_form
from htask.ontology.analysis import analyze


@pytest.mark.parametrize("text,kind", [
    ("Good afternoon to you", "greeting"),
    ("Thanks so much", "greeting"),
    ("Where are my glasses?", "question"),
    ("Is the shop open", "question"),
    ("Would love a lemonade.", "desire"),  # a modal and a verb, no subject and no question mark
    ("Open the door, please", "request"),
    ("Could you hand me the pen", "request"),
    ("Tidy the desk", "request"),
    ("We would love a holiday", "desire"),
    ("She wants a puppy", "desire"),
    ("The old engine needs oil", "narration"),  # a thing requires, and wants nothing
    ("The puppy needs a walk", "desire"),  # an animal wants
    ("My back needs a rest", "desire"),  # the speaker's body is the speaker
    ("My feet are sore", "feeling"),
    ("Very sleepy today", "feeling"),  # no verb: "I am" left out
    ("Oh for a slice of melon", "desire"),  # an interjection and *for* wish
    ("The bus left at noon", "narration"),
    ("Waiter, two lemonades.", "request"),  # elliptical: nouns alone, no verb, no adjective
    ("juice plz", "request"),  # a written shorthand of please
    ("Wouldn't say no to a lemonade.", "narration"),  # a modal, *not* and a verb: the subject left out
    ("What I need is a long holiday", "desire"),  # a wh-word and then a subject: a clause, no question
    ("What do I need", "question"),  # the auxiliary between them: a question
    ("Who wants melon", "question"),  # the wh-word is the subject
])
def test_forms(text: str, kind: str) -> None:
    assert remark_form(analyze(text)).kind == kind


@pytest.mark.parametrize("text,verb", [
    ("I'll have the soup.", "have"),
    ("Right, we'll take two lemonades", "take"),
    ("If you're pouring, I'll have one too.", "have"),
])
def test_an_order_in_the_future_is_a_request(text: str, verb: str) -> None:
    form = remark_form(analyze(text))
    assert (form.kind, form.verb) == ("request", verb)


@pytest.mark.parametrize("text", ["I'll have to leave at noon", "We'll have gone by then"])
def test_an_obligation_or_a_perfect_is_no_order(text: str) -> None:
    assert remark_form(analyze(text)).kind != "request"


@pytest.mark.parametrize("text,verb", [
    ("Waiter, fetch the menu.", "fetch"),  # a verbless address before a comma opens no clause
    ("Just open the window.", "open"),  # an adverb before the verb
    ("Kindly repaint the shed.", "repaint"),
    ("Quickly, close the door.", "close"),
])
def test_an_imperative_may_open_after_an_address_or_adverbs(text: str, verb: str) -> None:
    form = remark_form(analyze(text))
    assert (form.kind, form.verb) == ("request", verb)


@pytest.mark.parametrize("text,verb", [
    ("We are soaked. Close the window.", "close"),  # a second sentence opens with the request
    ("The garden is dry, water the roses.", "water"),  # a clause after a comma
    ("The shed is a mess, so tidy it.", "tidy"),  # after *so*
    ("The bins are full, now empty them.", "empty"),  # an adverb between
])
def test_an_imperative_may_open_a_later_clause(text: str, verb: str) -> None:
    form = remark_form(analyze(text))
    assert (form.kind, form.verb) == ("request", verb)


@pytest.mark.parametrize("text", [
    "I am going home now, see you tomorrow.",  # formulas are no request
    "The bus was late, thank you.",
    "The phone is ringing, excuse me.",
    "The river has flooded, look.",  # a verb alone at its clause's end
    "I would love to sit down and read.",  # after *and*: a coordinated infinitive
])
def test_a_later_clause_that_is_a_formula_or_a_bare_verb_requests_nothing(text: str) -> None:
    assert remark_form(analyze(text)).kind != "request"


@pytest.mark.parametrize("text,kind", [
    ("Honestly, I walked home.", "narration"),  # after the comma a subject, not a verb
    ("Never touch the stove.", "request"),  # a negative imperative
    ("Just got back from the gym.", "narration"),  # a past participle is no imperative
])
def test_what_follows_an_opening_decides_the_imperative(text: str, kind: str) -> None:
    assert remark_form(analyze(text)).kind == kind


@pytest.mark.parametrize("text,gone", [
    ("The pond froze over last winter.", True),  # "last" + a period of time
    ("We moved house three years ago.", True),  # a period + "ago"
    ("I saw her yesterday.", True),
    ("We used to keep bees.", True),  # the habitual past
    ("I haven't slept since last night.", False),  # a span that reaches now
    ("The bus left minutes ago.", False),  # minutes and hours are too near to be gone
    ("The last time I swam was fun.", False),  # "last time" is no period
    ("I am tired.", False),
])
def test_a_time_before_today_is_read_from_wordnet_periods(text: str, gone: bool) -> None:
    assert remark_form(analyze(text)).gone is gone


def test_a_request_names_its_verb_and_negation_is_seen() -> None:
    form = remark_form(analyze("Please repaint the shed"))
    assert (form.kind, form.verb) == ("request", "repaint")
    assert remark_form(analyze("I am not sleepy")).negated
    assert not remark_form(analyze("I am sleepy")).negated
    assert remark_form(analyze("Not sleepy, thanks")).kind == "feeling"
    assert remark_form(analyze("Not sleepy, thanks")).negated


def test_verbs_of_wanting_come_from_wordnet() -> None:
    assert is_desire_verb("want") and is_desire_verb("crave") and is_desire_verb("need")
    assert not is_desire_verb("paint") and not is_desire_verb("run")


@pytest.mark.parametrize("text,past,first,conditional", [
    ("We baked bread on Sunday", True, True, False),
    ("Our neighbours have not eaten since noon", False, True, False),  # present perfect
    ("The kettle was broken", True, False, False),
    ("A glass of juice would be lovely", False, False, True),
    ("I could murder a pizza", False, True, True),
    ("Would you pass the salt", False, False, False),  # a question's inverted modal is no mood
    ("Fetch my slippers", False, True, False),
    ("Got any biscuits? I'm famished.", False, True, False),  # "(have you) got": elliptical, present
    ("Got soaked on the way in.", True, False, False),  # no question: a statement's subject left out
    ("I got soaked on the way in?", True, True, False),  # *got* after its subject is a past
    ("Could murder a plate of chips.", False, False, True),  # the subject left out: a wish, not a question
    ("Wouldn't say no to a plate of chips.", False, False, True),  # and so with *not* before the verb
    ("Could you pass the salt", False, False, False),  # the subject kept: an inverted modal
    ("The rent went up again, would you believe", True, False, False),  # inverted after a clause: asks nothing
    ("I thought a pot of coffee would help", True, True, True),  # *would* before its verb: the mood
])
def test_tense_person_and_mood(text: str, past: bool, first: bool, conditional: bool) -> None:
    form = remark_form(analyze(text))
    assert (form.past, form.first_person, form.conditional) == (past, first, conditional)


def test_do_support_makes_the_next_word_the_verb() -> None:
    form = remark_form(analyze("They don't like olives"))
    assert form.kind == "desire" and form.negated


@pytest.mark.parametrize("text,verb", [
    ("Would you mind ironing my shirt?", "iron"),  # the gerund after "mind" is the action
    ("The blue towel, please, it is on the line", None),  # "please" on its own: the clause before it
    ("Please, I want some soup", None),  # ... or after it, when it opens the remark; a want asks for a thing
    ("Need a blanket now", None),
    ("I want you to wash the car, please", "wash"),  # "want you to": the action asked for
    ("Gimme the remote", "give"),  # an informal contraction, expanded
    ("Don't open the window", "open"),  # a negative imperative, not a question
    ("Do the laundry, please", "do"),  # a main-verb "do": no verb follows it
    ("Do your homework", "do"),
])
def test_the_verb_a_request_asks_for(text: str, verb: str | None) -> None:
    form = remark_form(analyze(text))
    assert (form.kind, form.verb) == ("request", verb)


@pytest.mark.parametrize("text,asks", [
    ("Is there any soup left?", True),  # availability
    ("Any chance of a biscuit?", True),
    ("Could we get some pancakes?", True),  # a verb a skill answers to
    ("Do you fancy making some porridge?", True),  # a verb of wanting
    ("Is this soup vegetarian?", False),  # a question about the thing
    ("How many calories are in a biscuit?", False),
    ("Do you do porridge?", True),  # a main-verb *do* after "do you": served, as a cafe is asked
    ("Do you remember the porridge?", False),
    ("Can I order the porridge?", True),  # a verb of requesting (WordNet's request.v.01)
    ("Might I request a biscuit?", True),
])
def test_a_question_asks_for_a_thing_or_about_it(text: str, asks: bool) -> None:
    from htask.agent.form import question_asks_for

    assert question_asks_for(analyze(text), {"make", "get", "have", "bring"}) is asks


@pytest.mark.parametrize("text,future", [
    ("We are going to paint the fence", True),
    ("The plumber comes tomorrow", True),
    ("I'll phone her later", True),
    ("The fence is painted", False),
    ("I am going home", False),  # going, but not "going to" before a verb
    ("We will paint the fence", True),
    ("This rash won't go away", False),  # a negated will: a state that persists, no plan
    ("Open the window or I'll faint", False),  # what follows if nothing is done
    ("Let's paint the fence, shall we?", False),  # a tag: the subject follows the auxiliary
    ("Will you phone her?", False),  # a question about now
    ("We are painting the fence on Sunday", True),  # a day of the week to come (WordNet's day_of_the_week)
    ("We painted the fence on Sunday", False),  # ... or gone
])
def test_the_future_is_read_from_closed_class_words(text: str, future: bool) -> None:
    assert remark_form(analyze(text)).future is future


@pytest.mark.parametrize("text,appraises_it", [
    ("Lemonade sounds lovely", True),  # welcomes what it names
    ("A walk sounds really nice right now", True),
    ("That sounds like thunder", False),  # no adjective: a comparison
    ("The radio was loud", False),  # no appraising verb
    ("Any lemonade will do", True),  # a thing that suffices
    ("A biscuit would do me fine", True),
    ("We'll do it later", False),  # a pronoun, and something done
    ("The plumber will do the kitchen", False),
])
def test_an_appraisal_welcomes_what_it_names(text: str, appraises_it: bool) -> None:
    assert appraises(analyze(text)) is appraises_it


@pytest.mark.parametrize("text,negated", [
    ("The garden looks lovely, doesn't it?", False),  # the tag asks for agreement and denies nothing
    ("The garden is not lovely, is it?", True),
    ("It's bitter in here, isn't it? I'm shivering.", False),
    ("The garden doesn't look lovely", True),
])
def test_a_tag_questions_negation_denies_nothing(text: str, negated: bool) -> None:
    assert remark_form(analyze(text)).negated is negated


@pytest.mark.parametrize("text,kind,negated", [
    ("Two slices of toast for me, if you don't mind.", "request", False),  # as elliptical as without the clause
    ("A glass of milk when you get a chance", "request", False),
    ("If you wouldn't mind, a mug of cocoa.", "request", False),
    ("If you do not mind me asking, where do you live?", "question", False),
    ("I don't mind the rain", "narration", True),  # no courtesy clause: the negation is the remark's own
])
def test_a_courtesy_clause_is_no_verb_and_denies_nothing(text: str, kind: str, negated: bool) -> None:
    form = remark_form(analyze(text))
    assert (form.kind, form.negated) == (kind, negated)


def test_a_courtesy_clause_is_not_the_verb_asked_for() -> None:
    form = remark_form(analyze("Sweep the porch when you have a moment"))
    assert (form.kind, form.verb) == ("request", "sweep")


@pytest.mark.parametrize("text,kind", [
    ("I'm dying for a mug of cocoa", "desire"),  # die.v.06, "languish as with love or desire", selected by *for*
    ("We're itching for a picnic", "desire"),
    ("I could go for a bowl of soup", "desire"),  # WordNet's *go for*: fancy.v.02
    ("The soldiers died for their king", "narration"),  # past: an event, not a want
    ("We are waiting for the bus", "narration"),  # *wait* has no sense of wanting
])
def test_a_verb_of_wanting_with_for_is_read_in_that_sense(text: str, kind: str) -> None:
    assert remark_form(analyze(text)).kind == kind


@pytest.mark.parametrize("text,thanks", [
    ("Thanks for the biscuits", True),  # thanks for what was given, not a request for it
    ("Thank you so much for the soup", True),
    ("Cheers for the lemonade", True),
    ("I'm starving, thanks for asking", False),  # the formula does not open the remark
    ("Thanks, but I need something for my cough", False),  # the formula ends before *for*
])
def test_thanking_for_something_asks_for_nothing(text: str, thanks: bool) -> None:
    assert (remark_form(analyze(text)).kind == "greeting") is thanks


def test_a_question_in_any_sentence_makes_the_remark_a_question() -> None:
    """"Any biscuits going? I'm starving." asks first and explains after."""
    assert remark_form(analyze("Any biscuits going? I'm starving.")).kind == "question"
    assert remark_form(analyze("I'm starving. Biscuits would be lovely.")).kind != "question"


def test_the_point_of_a_contrast_is_after_its_but() -> None:
    """"It's bitter out but I'm warm by the fire": the cold is set up to be denied; a *but* with no state after it
    leaves the remark whole."""
    from htask.agent.bodily import states_bodily
    from htask.agent.contrast import contrast_start

    warm = analyze("It's freezing out but I'm warm by the fire.")
    start = contrast_start(warm)
    assert start > 0 and warm.tokens[start - 1].text == "but"
    assert states_bodily(warm) and not states_bodily(warm, start)
    cold = analyze("The sun is out but I'm shivering and cold.")
    assert states_bodily(cold, contrast_start(cold))
    assert contrast_start(analyze("I'm freezing, but never mind.")) == 0


def test_a_clause_after_but_is_the_point_and_nothing_but_is_no_contrast() -> None:
    """"I was starving, but then I had a fry-up": a subject and a verb after *but* are the point; "nothing but
    crisps" means "except" and leaves the remark whole."""
    from htask.agent.bodily import states_bodily
    from htask.agent.contrast import contrast_start

    fed = analyze("I was starving this morning, but then I had a massive fry-up.")
    start = contrast_start(fed)
    assert start > 0 and fed.tokens[start - 1].text == "but"
    assert states_bodily(fed) and not states_bodily(fed, start)
    assert contrast_start(analyze("I've been revising for hours on nothing but crisps and I'm starving.")) == 0
    assert contrast_start(analyze("I'm starving, but please, whenever.")) == 0  # no subject, no state


def test_just_after_a_negation_and_a_comma_opens_the_point() -> None:
    """"I'm not peckish, just chilled to the bone": what the speaker is comes after the *just*; with no negation
    before it ("I'm tired, just so you know") a *just* opens nothing, and "yet" ending a question is an adverb."""
    from htask.agent.contrast import contrast_start

    chilled = analyze("I'm not peckish at all, just chilled to the bone")
    start = contrast_start(chilled)
    assert start > 0 and chilled.tokens[start - 1].text == "just"
    assert contrast_start(analyze("I'm so tired, just so you know, I was up all night.")) == 0
    assert contrast_start(analyze("Is it tea time yet? I'm gasping.")) == 0


def test_a_contrast_takes_its_tense_from_its_point() -> None:
    assert not remark_form(analyze("I had lunch already, but I'm dying for a cuppa.")).past
    assert remark_form(analyze("I was cold this morning, but then I had a hot bath.")).past
    assert remark_form(analyze("I had lunch already.")).past


@pytest.mark.parametrize("text,verb", [
    ("We need to buy more milk", "buy"),
    ("I'd like to learn Spanish", "learn"),
    ("I want to be warm", "be"),
    ("I need a biscuit", None),  # a thing is wanted, not an action
    ("I went to see a film", None),  # no verb of wanting
])
def test_the_action_a_desire_wants(text: str, verb: str | None) -> None:
    from htask.agent.form import desired_action

    assert desired_action(analyze(text)) == verb


@pytest.mark.parametrize("text,trade", [
    ("We need to buy more milk at the shop.", True),  # buy.v.01 is in WordNet's verb.possession
    ("I'd like to sell my bike.", True),
    ("I'd like to paint the fence.", False),  # an action, but no trade
    ("I want a biscuit.", False),  # no action wanted at all
])
def test_a_desire_to_buy_or_sell_wants_a_trade(text: str, trade: bool) -> None:
    from htask.agent.evidence import wants_to_trade

    assert wants_to_trade(analyze(text)) is trade


@pytest.mark.parametrize("text,fragment", [
    ("One tea, strong, as it comes", True),  # an indefinite noun phrase, then a comma
    ("A chunky sandwich, that's the dream", True),
    ("Cheese sandwich please", True),
    ("The tea, it's gone cold", False),  # *the* points at a thing already there
    ("Sandwiches are great", False),  # a verb follows: a sentence, not a fragment
    ("Cold feet before the big day", False),  # a preposition follows
])
def test_a_verbless_indefinite_noun_phrase_opening_the_remark_is_a_fragment(text: str, fragment: bool) -> None:
    assert opens_with_a_fragment(analyze(text)) is fragment


@pytest.mark.parametrize("text,span", [
    ("Nothing to eat since breakfast", True),
    ("I've been out in the snow all morning", True),
    ("Six hours on the deck in the rain", True),
    ("I waited forty minutes at the bus stop", True),
    ("I'll be there in ten minutes", False),  # a time to come
    ("The morning was lovely", False),  # a period, but no stretch of it
])
def test_a_stretch_of_time_reaching_now(text: str, span: bool) -> None:
    assert remark_form(analyze(text)).span is span
