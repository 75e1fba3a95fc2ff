"""The remark's form - question, request, greeting, feeling, desire, narration - from grammar alone.

With it, three facts of grammar (:func:`grammar_of`): the tense of its first
finite verb, whether the speaker speaks of themselves, and the conditional
mood of wishing.

A decision needs to know *how* something was said as well as what it is
about: "I am cold" states a condition, "Wash the dishes" asks for an action,
"Hello" asks for nothing.  Everything here is closed-class English (wh-words,
auxiliary inversion, imperatives, politeness markers, discourse formulas) or
WordNet's own verb hierarchy (which verbs express wanting); no word names a
thing or a need.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from htask.agent.consumption import declines_to_consume
from htask.agent.contrast import contrast_start
from htask.agent.denial import CLAUSE_PUNCTUATION, NEGATORS, before_adverbs, clauses, denies
from htask.agent.subject import SPEAKER_SUBJECTS, THING, subject_of_verb
from htask.ontology.analysis import MODALS, SUBJECT_PRONOUNS

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis, Token

FORMS = ("feeling", "desire", "request", "question", "greeting", "narration")
WH_WORDS = frozenset({"what", "where", "when", "who", "whom", "whose", "why", "how", "which"})
INVERTING = frozenset({"is", "are", "am", "was", "were", "do", "does", "did", "have", "has", "had"}) | MODALS
FORMULAS = frozenset({"hello", "hi", "hey", "hiya", "greetings", "morning", "afternoon", "evening", "night", "good",
                      "goodbye", "bye", "later", "see", "nice", "meet", "thank", "thanks", "cheers", "appreciate",
                      "appreciated", "welcome", "sorry", "great", "job", "well", "done", "much", "lot", "how",
                      "you", "are", "there", "robot", "a", "to", "for", "your", "help", "very", "so", "all", "it"})
"""Discourse formulas (greetings, farewells, thanks, apologies) and the words that go with them:
a remark made of nothing else asks for nothing."""
THANKS = frozenset({"thanks", "thank", "cheers", "ta"})
THANKS_COMPANIONS = frozenset({"you", "many", "so", "very", "much", "a", "lot", "oh", "well"})
"""A thanking formula ("thanks", "thank you so much", "cheers", "ta"): opening a remark before *for*, it thanks for
what follows ("Thanks for the tea"), which was given, not asked for."""
DESIRE_SENSES = frozenset({"desire.v.01", "want.v.02", "necessitate.v.01", "like.v.02", "wish.v.02"})
"""WordNet's verb synsets for wanting and needing: a verb whose senses fall under one of these expresses a desire."""
DESIRE_SENSE_DEPTH = 3
PLEASE = frozenset({"please", "pls", "plz"})
"""*Please* and its written shorthands ("tea pls")."""
COURTESY_OPENERS = frozenset({"if", "when", "whenever"})
COURTESY_AUXILIARIES = frozenset({"do", "would", "will"})
COURTESY_GETS = frozenset({"get", "have", "find"})
COURTESY_TIMES = frozenset({"chance", "moment", "minute", "sec", "second"})
"""The words of a courtesy clause: "if you don't mind", "when you get a chance", "when you have a moment"."""
ORDER_VERBS = frozenset({"have", "take"})
NOT_ORDERED = frozenset({"to", "had", "been", "got", "gone"})
"""Words after "I'll have" that make it an obligation or a perfect ("I'll have to go", "I'll have had lunch"),
not an order."""
MAIN_DO = frozenset({"do", "does", "did"})
MODAL_DESIRES = frozenset({"like", "love", "prefer", "use"})
"""Verbs that after a modal express a wish ("I'd like ...", "I could use ...")."""


@dataclass(frozen=True)
class Form:
    """How a remark was said; ``verb`` is the lemma of the action a request asks for, if any."""

    kind: str  # one of FORMS
    negated: bool
    verb: str | None = None
    past: bool = False  # the first finite verb is in the past tense: a narrated event, not a present state
    first_person: bool = False  # the speaker speaks of themselves (I, me, my, we ...)
    conditional: bool = False  # a declarative with would/could/might ("a tea would be nice", "I could eat")
    denied: bool = False  # the negation covers the feeling, the want or the request itself (htask.agent.denial)
    future: bool = False  # the remark speaks of a time to come ("we're going out for dinner tonight")
    gone: bool = False  # the remark dates what it says before today ("last winter", "years ago")
    span: bool = False  # the remark speaks of a stretch of time reaching now ("since six", "all morning")

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "negated": self.negated, "verb": self.verb, "past": self.past,
                "first_person": self.first_person, "conditional": self.conditional, "denied": self.denied,
                "future": self.future, "gone": self.gone, "span": self.span}


@lru_cache(maxsize=4096)
def is_desire_verb(lemma: str, depth: int | None = DESIRE_SENSE_DEPTH) -> bool:
    """Whether one of the verb's first ``depth`` WordNet senses (None: any) is, or falls under, a sense of
    wanting or needing."""
    from htask.ontology.lexicon import wordnet

    wn = wordnet()
    for synset in wn.synsets(lemma, pos="v")[:depth]:
        names = {synset.name()} | {h.name() for h in synset.closure(lambda s: s.hypernyms())}
        if names & DESIRE_SENSES:
            return True
    return False


REQUESTING = "request.v.01"
"""WordNet's "express the need or desire for; ask for": a verb whose first sense is it or falls under it (order,
request, beg, demand) asks to be given what follows ("Can I order a sandwich?", "Might I request a tea?")."""


@lru_cache(maxsize=4096)
def is_requesting_verb(lemma: str) -> bool:
    """Whether the verb's first WordNet sense is, or falls under, :data:`REQUESTING`."""
    from htask.agent.senses import is_kind_of

    return is_kind_of(lemma, "v", 1, REQUESTING)


AVAILABILITY_WORDS = frozenset({"any", "some", "there", "chance", "possible", "about"})
"""Words by which a question asks for a thing rather than about it: "Is there any ...?", "Any chance of ...?",
"Would it be possible to ...?", "How about ...?"."""


def question_asks_for(analysis: Analysis, listed: set[str]) -> bool:
    """Whether a question asks to be given something ("Can we have tea?", "Is there any bread?") rather than
    about it ("Is this cheese cheddar?", "How many calories are in a sandwich?").

    It asks when it speaks of availability (:data:`AVAILABILITY_WORDS`) or uses a verb that a skill answers
    to (``listed``: the recipes' verbs - have, get, make ...), a verb of wanting ("Fancy a cuppa?") or one of
    requesting ("Can I order a sandwich?": :func:`is_requesting_verb`).
    """
    words = _words(analysis)
    if any(w in AVAILABILITY_WORDS or w in listed for w in words) or _serves(words):
        return True
    return bool(wants_for(analysis)) or any(w.pos == "v" and (w.lemma in listed or is_desire_verb(w.lemma)
                                                              or is_requesting_verb(w.lemma))
                                            for w in analysis.words)


def _serves(words: Sequence[str]) -> bool:
    """Whether the question asks what the listener provides with a main-verb *do* after "do you": "Do you do
    tea?" asks to be served tea, as a cafe is asked."""
    return any(a in ("do", "does") and b == "you" and c == "do" for a, b, c in zip(words, words[1:], words[2:]))


def thanks_for(words: Sequence[str]) -> bool:
    """Whether the remark's words open with a thanking formula and then *for* (:data:`THANKS`)."""
    if "for" not in words:
        return False
    opening = words[:words.index("for")]
    return bool(opening) and any(w in THANKS for w in opening) and all(
        w in THANKS or w in THANKS_COMPANIONS for w in opening)


def _words(analysis: Analysis) -> list[str]:
    return [t.text.lower() for t in analysis.tokens if any(c.isalpha() for c in t.text)]


FIRST_PERSON = frozenset({"i", "me", "my", "mine", "myself", "we", "us", "our", "ours", "ourselves"})
CONDITIONAL_MODALS = frozenset({"would", "could", "might"})
FINITE_TAGS = frozenset({"VBD", "VBP", "VBZ", "MD", "VB"})
PAST_TAGS = frozenset({"VBD", "VBN"})


def grammar_of(analysis: Analysis) -> tuple[bool, bool, bool]:
    """(past, first_person, conditional) from closed-class words and tags alone.

    *past*: the first finite verb (or modal, or an imperative's base form) is
    tagged ``VBD`` ("I ate", "the cup was chipped"; "I haven't had" is present
    perfect); in a contrast, the first from its point on (:func:`contrast_start`:
    "I had lunch already, but I'm dying for a cuppa" speaks of now).
    *first_person*: a first-person pronoun or possessive.
    *conditional*: *would*, *could* or *might* after the first word of a
    declarative - the mood of wishing ("a cup of tea would be nice") - and
    not inverted before its subject ("Bread's gone up, would you believe"
    asks nothing).
    """
    words = _words(analysis)
    past = False
    point = contrast_start(analysis)
    for i, token in enumerate(analysis.tokens):
        if i >= point and token.tag in FINITE_TAGS:
            past = token.tag == "VBD" and not _elliptical_got(analysis.tokens, i)
            break
    first_person = any(w in FIRST_PERSON for w in words)
    conditional = bool(words) and (words[0] not in INVERTING and any(
        w in CONDITIONAL_MODALS and (k + 1 == len(words) or words[k + 1] not in INVERTED_SUBJECTS)
        for k, w in enumerate(words) if k > 0) or words[0] in CONDITIONAL_MODALS and drops_its_subject(analysis))
    return past, first_person, conditional


def drops_its_subject(analysis: Analysis) -> bool:
    """Whether the remark opens with a modal and then a verb (adverbs and *not* between), leaving its subject
    out, and asks nothing: "Could murder a cup of tea.", "Would love a cuppa." and "Wouldn't say no to a
    coffee." state a wish as "I could ..." does; "Could you ...?" and "Could I ...?" keep their subject, and a
    question mark makes the modal an inverted one."""
    tokens = [t for t in analysis.tokens if any(c.isalpha() for c in t.text)]
    if len(tokens) < 2 or tokens[0].text.lower() not in MODALS or "?" in analysis.text:
        return False
    at = 1
    while at < len(tokens) - 1 and tokens[at].tag == "RB":
        at += 1
    return tokens[at].tag.startswith("VB")


def opens_a_clause_with_a_wh_word(words: Sequence[str]) -> bool:
    """Whether a wh-word opens the remark with a subject pronoun right after it: "What I need is a proper hot
    drink.", "What I wouldn't give for a sandwich."  A direct question puts an auxiliary between the two
    ("What do I need?") or makes the wh-word the subject ("Who wants tea?"), so this is a clause - what is
    wanted, an exclamation, a time - that a statement goes on from, and asks nothing."""
    return len(words) > 2 and words[0] in WH_WORDS and words[1] in SUBJECT_PRONOUNS


def _elliptical_got(tokens: Sequence[Token], index: int) -> bool:
    """Whether the *got* at ``index`` opens a question with its auxiliary and subject left out: "Got any tea?" is
    "Have you got any tea?", present in meaning though tagged as a past."""
    if tokens[index].text.lower() != "got" or any(any(c.isalpha() for c in t.text) for t in tokens[:index]):
        return False
    return any(t.text == "?" for t in tokens[index + 1:])


FUTURE_AUXILIARIES = frozenset({"will", "shall"})
FUTURE_WORDS = FUTURE_AUXILIARIES | {"tomorrow", "tonight", "later", "next", "soon"}
"""The auxiliaries of the future and the deictic words for a time to come."""
CONSEQUENCE_WORDS = frozenset({"or", "otherwise", "else"})
"""Conjunctions after which a future says what will follow if nothing is done ("... or I'll pass out")."""
INVERTED_SUBJECTS = frozenset({"i", "you", "we", "they", "he", "she", "it"})


APPRAISING = frozenset({"sound", "sounds"})
"""The linking verb of a present appraisal ("Tea sounds good"): said of a thing, it welcomes it."""
WISHING_INTERJECTIONS = frozenset({"oh", "o"})
SUFFICING_AFTER = frozenset({"me", "us", "fine", "nicely", "lovely", "just"})
"""Words that may follow "... will do" when it says a thing suffices: "a tea would do me fine"."""


FRAGMENT_OPENERS = frozenset({"a", "an", "one", "some", "another", "more"})
"""Words that may open a verbless noun phrase of what is wanted ("One tea, strong", "A chunky sandwich, ...");
*the* and a possessive point at a thing already there ("The tea, it's gone cold")."""
FRAGMENT_ENDS = frozenset({",", ".", "!", "please", "pls", "plz"})


def opens_with_a_fragment(analysis: Analysis) -> bool:
    """Whether the remark opens with a verbless, indefinite noun phrase that ends at a comma, the end of the
    sentence or *please*: "One tea, strong, as it comes", "A chunky sandwich, that's the dream".  Said so, a
    noun phrase offers what it names as what is wanted, as "Tea, please" does; the caller asks whether it
    names the proposed skill."""
    tokens = analysis.tokens
    i = 1 if tokens and tokens[0].text.lower() in FRAGMENT_OPENERS else 0
    while i < len(tokens) and tokens[i].tag.startswith(("JJ", "RB")):
        i += 1
    nouns = 0
    while i < len(tokens) and tokens[i].tag.startswith("NN"):
        i, nouns = i + 1, nouns + 1
    return nouns > 0 and (i == len(tokens) or tokens[i].text.lower() in FRAGMENT_ENDS)


def appraises(analysis: Analysis) -> bool:
    """Whether the remark's first finite verb is an appraising *sound* with an adjective after it ("A hot drink
    sounds perfect right now"): it welcomes what it names, as "A sandwich would be great" wishes for it; or
    whether it says that a thing will do (:func:`suffices`)."""
    tokens = analysis.tokens
    if suffices(tokens):
        return True
    for i, token in enumerate(tokens):
        if token.tag in FINITE_TAGS:
            if token.text.lower() not in APPRAISING:
                return False
            rest = [t for t in tokens[i + 1:] if not t.tag.startswith("RB")]
            return bool(rest) and rest[0].tag.startswith("JJ")
    return False


def suffices(tokens: Sequence[Token]) -> bool:
    """Whether a noun phrase *will do* or *would do*, with nothing done after it: "any tea will do", "a tea would
    do me fine" accept what they name; "We'll do it then" (a pronoun, an object) does something else."""
    for k in range(1, len(tokens) - 1):
        if tokens[k].text.lower() not in ("will", "would") or tokens[k + 1].text.lower() != "do":
            continue
        after = tokens[k + 2] if k + 2 < len(tokens) else None
        j = k - 1
        while j > 0 and tokens[j].tag.startswith(("RB", "JJ")):
            j -= 1
        if tokens[j].tag.startswith("NN") and (after is None or after.text in CLAUSE_PUNCTUATION
                                               or after.text.lower() in SUFFICING_AFTER):
            return True
    return False


def speaks_of_future(analysis: Analysis) -> bool:
    """Whether the remark speaks of a time to come: :data:`FUTURE_WORDS`, "going to" before a verb, or a day of
    the week to come.

    A plan ("I'm cooking dinner for everyone tonight") is no present need, though its words are about one.
    """
    tokens = analysis.tokens
    words = [t.text.lower() for t in tokens]
    if any(w in FUTURE_WORDS and not (w in FUTURE_AUXILIARIES and not _plans(words, i)) for i, w in enumerate(words)):
        return True
    if any(words[i] == "going" and words[i + 1] == "to" and _may_be_verb(tokens[i + 2])
           for i in range(len(words) - 2)):
        return True
    return _names_a_coming_day(analysis, words)


GONE_DAYS = frozenset({"yesterday"})
TIME_PERIOD = "time_period.n.01"
"""WordNet's periods of time (night, week, winter, January, year): "last" before one, or one before "ago", dates
an event before today; hours and days (``time_unit.n.01``) are too near to be gone ("ran out hours ago")."""
SPAN_WORDS = frozenset({"since", "until", "till", "before"})
"""Prepositions after which a gone time opens a span that reaches now ("I haven't eaten since yesterday")."""


def speaks_of_a_gone_time(analysis: Analysis) -> bool:
    """Whether the remark dates what it says before today: *yesterday*, "last" + a period ("last winter"), a
    period + "ago" ("years ago"), or the habitual "used to" + a verb ("We used to brew our own beer").

    "The canal froze solid last January" narrates no present need, though its words are about the cold.
    A gone time after :data:`SPAN_WORDS` opens a span that reaches now ("since last night"): not gone.
    """
    from htask.agent.senses import is_kind_of

    tokens = analysis.tokens
    words = [t.text.lower() for t in tokens]
    for i, word in enumerate(words):
        start = i
        if word == "last" and i + 1 < len(words) and is_kind_of(words[i + 1], "n", 1, TIME_PERIOD):
            gone = True
        elif word == "ago" and i > 0 and is_kind_of(_singular(words[i - 1]), "n", 1, TIME_PERIOD):
            gone, start = True, i - 1
        elif word in GONE_DAYS:
            gone = True
        elif word == "used" and i + 2 < len(words) and words[i + 1] == "to" and _may_be_verb(tokens[i + 2]):
            gone = True
        else:
            gone = False
        before = [w for w in words[max(0, start - 2):start] if w.isalpha()]
        if gone and not any(w in SPAN_WORDS for w in before):
            return True
    return False


SPAN_OPENERS = frozenset({"all", "whole", "entire", "for", "several", "few", "many"})
"""Words before a period or a unit of time that make it a stretch: "all morning", "for hours", "the whole day"."""
TIME_STRETCHES = (TIME_PERIOD, "time_unit.n.01")


def speaks_of_a_span(analysis: Analysis) -> bool:
    """Whether the remark speaks of a stretch of time that reaches now: *since* ("nothing since breakfast"), or
    a period or unit of time (WordNet's :data:`TIME_STRETCHES`) after :data:`SPAN_OPENERS` or a number ("six
    hours on the deck", "all morning in the rain"; "in ten minutes" is a time to come).

    How long the speaker has gone without, or been out in the cold, is how a narration implies a need
    ("I've been scraping ice off the windscreen for an hour"); what it says is the model's to weigh.
    """
    from htask.agent.senses import is_kind_of

    tokens = analysis.tokens
    words = [t.text.lower() for t in tokens]
    if "since" in words:
        return True
    for i, word in enumerate(words):
        if not tokens[i].tag.startswith("NN") or \
                not any(is_kind_of(_singular(word), "n", 1, root) for root in TIME_STRETCHES):
            continue
        before = words[max(0, i - 2):i]
        number = next((k for k in range(max(0, i - 2), i) if tokens[k].tag == "CD"), None)
        if any(w in SPAN_OPENERS for w in before) or number is not None and (number == 0 or words[number - 1] != "in"):
            return True
    return False


def _singular(word: str) -> str:
    """The singular of a plural noun ("years" -> year), as the front end reads it."""
    from htask.ontology.analysis import Morphology

    return Morphology().singular(word)


DAY_OF_THE_WEEK = "day_of_the_week.n.01"
"""WordNet's days of the week: "on Saturday" in a remark not in the past is a day to come."""


def _names_a_coming_day(analysis: Analysis, words: list[str]) -> bool:
    """"We're having a barbecue on Saturday": a day of the week after *on*, *this* or *next*, in a remark whose
    first finite verb is not past, is a plan (a past remark's *on Saturday* is gone)."""
    from htask.agent.senses import is_kind_of

    if grammar_of(analysis)[0]:
        return False
    return any(w in ("on", "this", "next") and is_kind_of(words[i + 1], "n", 1, DAY_OF_THE_WEEK)
               for i, w in enumerate(words[:-1]))


def _plans(words: list[str], i: int) -> bool:
    """Whether the auxiliary *will*/*shall* at ``i`` states a plan.  Not when it is negated (a state that
    persists: "a cough that won't go away"), when it says what follows if nothing is done ("or I'll pass
    out"), or when its subject follows it (a tag or a question: "Let's have tea, shall we?")."""
    after = words[i + 1] if i + 1 < len(words) else None
    before = [w for w in words[max(0, i - 2):i]]
    return after != "not" and after not in INVERTED_SUBJECTS and not any(w in CONSEQUENCE_WORDS for w in before)


def _may_be_verb(token: Token) -> bool:
    """Tagged a base verb, or a word WordNet knows as a verb (the tagger reads "to paint" as a noun)."""
    from htask.ontology.analysis import Morphology

    return token.tag == "VB" or token.tag.startswith("NN") and Morphology().has(token.text.lower(), "v")


def remark_form(analysis: Analysis) -> Form:
    """The remark's form, with the grammar of :func:`grammar_of` (see :func:`_kind_of`) and whether it is denied."""
    form, request_verb = _kind_of(analysis)
    past, first_person, conditional = grammar_of(analysis)
    denied = denies(analysis, form.kind, LINKING_FORMS.__contains__, _desire_test(analysis), request_verb,
                    _is_need_state, since=contrast_start(analysis)) or declines_to_consume(analysis)
    return Form(form.kind, form.negated, form.verb, past, first_person, conditional, denied, speaks_of_future(analysis),
                speaks_of_a_gone_time(analysis), speaks_of_a_span(analysis))


def _is_need_state(word: str) -> bool:
    """A drive or a bodily sensation (:func:`htask.agent.bodily.is_bodily`), read as an adjective or a participle."""
    from htask.agent.bodily import is_bodily
    from htask.ontology.analysis import Morphology

    return is_bodily(word, "a") or is_bodily(Morphology().lemma(word, "v"), "v")


def _desire_test(analysis: Analysis) -> Callable[[str], bool]:
    """Whether a token of ``analysis`` is a verb of wanting, as :func:`_kind_of` reads the desire form."""
    lemmas = {w.text.lower(): w.lemma for w in analysis.words if w.pos == "v"}
    words = [t.text.lower() for t in analysis.tokens]
    after_modal = {words[i + 1] for i in range(len(words) - 1)
                   if words[i] in MODALS and words[i + 1] in MODAL_DESIRES}
    wanting_for = {analysis.tokens[i].text.lower() for i in wants_for(analysis)}

    def test(word: str) -> bool:
        return word in after_modal or word in wanting_for or (word in lemmas and is_desire_verb(lemmas[word]))
    return test


def desired_action(analysis: Analysis) -> str | None:
    """The verb a verb of wanting takes after *to*, as a lemma: "We need to *buy* bread", "I'd like to *learn*
    French"; None when no verb of wanting is followed by *to* and a verb.  What is wanted is then an action,
    and the caller asks whether a skill does it."""
    from htask.ontology.analysis import Morphology

    tokens = analysis.tokens
    wanting = _desire_test(analysis)
    for i in range(len(tokens) - 2):
        if tokens[i + 1].text.lower() == "to" and tokens[i].tag.startswith("VB") and wanting(tokens[i].text.lower()) \
                and (tokens[i + 2].tag.startswith("VB") or _may_be_verb(tokens[i + 2])):  # "to knit" is tagged VBN
            return Morphology().lemma(tokens[i + 2].text.lower(), "v")
    return None


@lru_cache(maxsize=64)  # the form, the denial and a question's reading each ask, once per remark
def wants_for(analysis: Analysis) -> tuple[int, ...]:
    """The token indexes of the verbs that *for* follows in a sense of wanting: "I'm dying for a cuppa"
    (die.v.06, "languish as with love or desire"), "I could go for a sandwich" (WordNet's *go for*,
    fancy.v.02), "itching for a biscuit".  The preposition selects the sense, so any of the verb's senses
    counts, or any of the verb-and-*for* compound's, where :func:`is_desire_verb` reads only the first.
    Not in the past tense: a want is felt now, and "He died for his country", "I went for a walk" are events."""
    tokens = analysis.tokens
    out = []
    for i, lemma in _verb_tokens(analysis).items():
        if i + 1 < len(tokens) and tokens[i + 1].text.lower() == "for" and tokens[i].tag not in PAST_TAGS and (
                is_desire_verb(lemma, None) or is_desire_verb(f"{lemma}_for", None)):
            out.append(i)
    return tuple(out)


def _kind_of(analysis: Analysis) -> tuple[Form, int | None]:
    """The form of the remark (see the module docstring), and a request's verb's token index; the first matching
    rule wins.

    greeting (only formula words) > question (a question mark in any of its
    sentences, a wh-word or an inverted auxiliary first, unless "can/could/would
    you ..." makes it a request) > request (an imperative, *please*, "let us", "can you ...",
    "can I have/get ...", an order: "I'll have a tea") > a wish ("Oh for a cuppa": desire) > elliptical
    request (nouns with no verb and no adjective: "Robot, tea.") > desire (a verb of wanting) > feeling (an
    adjective after a linking verb, or in a remark with no verb at all) >
    narration.
    """
    tokens = analysis.tokens
    words = _words(analysis)
    courtesy = courtesy_tokens(tokens)
    tagged = tag_question_tokens(tokens) | courtesy
    negated = any(t.text.lower() in NEGATORS for i, t in enumerate(tokens) if i not in tagged)
    if not words:
        return Form("narration", negated), None
    if all(w in FORMULAS for w in words) or thanks_for(words):
        return Form("greeting", negated), None
    every_verb = _verb_tokens(analysis)
    verbs = {i: lemma for i, lemma in every_verb.items() if i not in courtesy}
    first = words[0]
    polite = any(w in PLEASE for w in words)
    asks_you = len(words) > 1 and first in MODALS and words[1] == "you"
    asks_for_me = len(words) > 2 and first in MODALS and words[1] == "i" and words[2] in ("have", "get")
    lets = first == "let" and len(words) > 1 and words[1] in ("us", "me")
    if lets and len(words) > 2 and words[2] == "have":
        return Form("request", negated, "have"), None
    if asks_you or polite or lets:
        at = _requested_verb(analysis, verbs, after_you=asks_you)
        return Form("request", negated, _action(analysis, verbs, at)), at
    if asks_for_me:
        return Form("request", negated, words[2]), None
    ordered = _orders(words)
    if ordered is not None:
        return Form("request", negated, ordered), None
    negative_imperative = _negative_imperative(analysis, verbs)
    if negative_imperative is not None:
        return Form("request", True, _action(analysis, verbs, negative_imperative)), negative_imperative
    imperative = imperative_opening(tokens)
    opener = tokens[imperative].text.lower() if imperative is not None else first
    if imperative is not None and (tokens[imperative].tag == "VB" and opener not in INVERTING and opener not in WH_WORDS
                                   or verbs.get(imperative) == "do" and tokens[imperative].tag in ("VB", "VBP")):
        # "Do the dishes" is an imperative whatever the tagger calls its "do"; "Did the whole 10k in the
        # drizzle" leaves out its subject and narrates.
        if imperative in verbs:
            return Form("request", negated, _action(analysis, verbs, imperative)), imperative
        return Form("request", negated, first), imperative
    later = later_imperative(tokens, verbs)
    if later is not None:
        # "Honey's all jarred, now feed me.", "The meat delivery is late again, ring the butcher.": the request last.
        return Form("request", negated, _action(analysis, verbs, later)), later
    inverted = first in INVERTING and not (first in MAIN_DO and imperative in verbs) and not drops_its_subject(analysis)
    if "?" in analysis.text or first in WH_WORDS and not opens_a_clause_with_a_wh_word(words) or inverted:
        # A main-verb *do* first is no inverted auxiliary unless a question mark says so: "Did the whole 10k
        # in the drizzle" narrates ("Did the dog eat?" asks).  A question mark counts in any sentence of the
        # remark: "Any tea going? I'm gasping." asks first and explains after.
        return Form("question", negated), None
    if len(words) > 2 and words[0] in WISHING_INTERJECTIONS and words[1] == "for":
        return Form("desire", negated), None  # "Oh for a steaming cup of something": a wish for what follows
    verbless = not any(t.tag.startswith(("VB", "MD")) for i, t in enumerate(tokens) if i not in courtesy)
    if verbless and not any(t.tag.startswith("JJ") for t in tokens) and any(t.tag.startswith("NN") for t in tokens):
        # "Robot, tea." and "One tea, two sugars." name what they ask for and leave out the rest: an elliptical request.
        return Form("request", negated), None
    desiring = [i for i, lemma in every_verb.items() if is_desire_verb(lemma)] + list(wants_for(analysis))
    if desiring and not all(subject_of_verb(analysis, i) == THING for i in desiring) or any(
            words[i] in MODALS and words[i + 1] in MODAL_DESIRES for i in range(len(words) - 1)):
        # A thing needs what it requires, and wants nothing: "The recipe calls for two hundred grams of cheddar".
        return Form("desire", negated), None
    if any(t.tag.startswith("JJ") for t in tokens) and (verbless or any(t.text.lower() in LINKING_FORMS for t in tokens)):
        # "Not hungry, thanks." and "So cold." leave out "I am": an adjective with no verb at all is a feeling too.
        return Form("feeling", negated), None
    return Form("narration", negated), None


def _orders(words: Sequence[str]) -> str | None:
    """The verb of an order in the future, as a cafe hears one: "I'll have a tea", "We'll take two of those",
    "Go on then, I'll have one" - the speaker, *will* or *shall*, then *have* or *take* and what is ordered."""
    for k in range(len(words) - 3):
        if words[k] in SPEAKER_SUBJECTS and words[k + 1] in ("will", "shall") and words[k + 2] in ORDER_VERBS \
                and words[k + 3] not in NOT_ORDERED:
            return words[k + 2]
    return None


OPENER_LIMIT = 3
"""The most words a verbless opening before a comma may have to be an address or an interjection ("Robot,",
"Oh dear,", "Right then,"), not a clause of its own."""


def imperative_opening(tokens: Sequence[Token]) -> int | None:
    """The index of the token an imperative would open with: the first word, past a verbless address or
    interjection before a comma ("Robot, make me a tea", "Quickly, ...") and past adverbs that are no
    negation ("Just make me a sandwich", "Kindly assemble ...").  ``None`` when the remark has no word."""
    alpha = [i for i, t in enumerate(tokens) if any(c.isalpha() for c in t.text)]
    if not alpha:
        return None
    at = alpha[0]
    comma = next((i for i in range(at, len(tokens)) if tokens[i].text == ","), None)
    if comma is not None and 0 < sum(i < comma for i in alpha) <= OPENER_LIMIT and \
            not any(tokens[i].tag.startswith(("VB", "MD")) for i in range(at, comma)):
        after = [i for i in alpha if i > comma]
        if after:
            at = after[0]
    while at < len(tokens) - 1 and tokens[at].tag == "RB" and tokens[at].text.lower() not in NEGATORS:
        at += 1
    return at


CLAUSE_OPENERS = frozenset({",", ";", ":", ".", "!", "?", "so", "then"})
"""What may stand right before an imperative that opens a later clause (adverbs between): a clause's or a
sentence's punctuation, or *so* / *then*.  Not *and* / *or*: "I'd love to sit down and eat" coordinates an
infinitive."""


FORMULA_VERBS = frozenset({"excuse", "pardon", "forgive", "bless"})
"""Verbs of apology and blessing that, with the formula words, make a clause a formula ("excuse me")."""
_NO_REQUEST_VERBS = FORMULAS | FORMULA_VERBS
_NOT_SKIPPED = NEGATORS | CLAUSE_OPENERS


def later_imperative(tokens: Sequence[Token], verbs: Mapping[int, str]) -> int | None:
    """The index of the first verb in the base form (``VB``) that opens a clause after the first one
    (:data:`CLAUSE_OPENERS`, then adverbs that are no negation) and takes something after it: "Honey's all
    jarred, now feed me.", "Mum's bringing a cake round later, so save room.".  A formula is no request
    ("..., thank you", "see you later", "excuse me": a verb of :data:`FORMULAS` or :data:`FORMULA_VERBS`, or
    one whose object is *you*, for what a person asks of the robot is done to them or to a thing), and
    neither is a verb alone at its clause's end ("My hands are blue, look.").  None when there is none."""
    for i, token in enumerate(tokens):
        if i == 0 or token.tag != "VB" or i not in verbs or verbs[i] in _NO_REQUEST_VERBS:
            continue
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        if after is None or after.text in CLAUSE_PUNCTUATION or after.text.lower() == "you":
            continue
        j = before_adverbs(tokens, i, _NOT_SKIPPED)
        if j > 0 and tokens[j].text.lower() in CLAUSE_OPENERS:
            return i
    return None


def courtesy_tokens(tokens: Sequence[Token]) -> set[int]:
    """The token indexes of each courtesy clause: "if you (do not / would not) mind", "when you get a chance",
    "when you have a moment" (:data:`COURTESY_TIMES`).  Its verb is not the
    action asked for, its verb does not make the rest a sentence ("A cup of tea for me, if you don't mind" is as
    elliptical a request as "A cup of tea for me"), and its negation denies nothing."""
    words = [t.text.lower() for t in tokens]
    out: set[int] = set()
    for i, word in enumerate(words):
        if word not in COURTESY_OPENERS or i + 2 >= len(words) or words[i + 1] != "you":
            continue
        j = i + 2
        if words[j] in COURTESY_AUXILIARIES:
            j += 1
        if j < len(words) and words[j] == "not":
            j += 1
        if j < len(words) and word == "if" and words[j] == "mind":
            out.update(range(i, j + 1))
        elif (j + 2 < len(words) and words[j] in COURTESY_GETS and words[j + 1] in ("a", "the")
              and words[j + 2] in COURTESY_TIMES):
            out.update(range(i, j + 3))
    return out


TAG_AUXILIARIES = frozenset({"is", "are", "was", "were", "has", "have", "had", "do", "does", "did", "will", "would",
                             "can", "could", "shall", "should"})


def tag_question_tokens(tokens: Sequence[Token]) -> set[int]:
    """The token indexes of each tag question: a comma, an auxiliary, perhaps *not*, a pronoun and a question mark
    ("lovely, hasn't it?").  The tag asks the listener to agree; its negation denies nothing."""
    out: set[int] = set()
    for q, token in enumerate(tokens):
        if token.text != "?" or q < 3:
            continue
        j = q - 1
        if tokens[j].text.lower() not in INVERTED_SUBJECTS | {"there"}:
            continue
        j -= 1
        if tokens[j].text.lower() == "not":
            j -= 1
        if j >= 1 and tokens[j].text.lower() in TAG_AUXILIARIES and tokens[j - 1].text == ",":
            out.update(range(j, q + 1))
    return out


def _verb_tokens(analysis: Analysis) -> dict[int, str]:
    """Token index -> lemma of each content verb (the content words are a subsequence of the tokens), and of a
    main-verb *do*, which the analysis drops as an auxiliary."""
    tokens = analysis.tokens
    positions = analysis.word_positions()
    out = {i: w.lemma for w, i in zip(analysis.words, positions) if i is not None and w.pos == "v"}
    taken = set(positions)
    for i, token in enumerate(tokens):
        if i not in taken and token.text.lower() in MAIN_DO and i + 1 < len(tokens) and tokens[i + 1].tag in ("DT", "PRP$"):
            out[i] = "do"  # "Do the dishes": do-support needs a verb after it, so this *do* is the verb itself
    return dict(sorted(out.items()))


def _requested_verb(analysis: Analysis, verbs: dict[int, str], *, after_you: bool) -> int | None:
    """The token index of the action a polite request asks for, or None when it names a thing only.

    "Can you make ...": the first verb after *you* ("would you mind making ...": the gerund).  With
    *please*: the first verb of *please*'s clause, or, when *please* stands alone between commas, of the
    clause before it (or after it, when it opens the remark): "Something hot, please, I can't feel my
    fingers" asks for something hot, not for feeling.
    """
    tokens = analysis.tokens
    if after_you:
        you = next(i for i, t in enumerate(tokens) if t.text.lower() == "you")
        at = next((i for i in sorted(verbs) if i > you), None)
        if at is not None and verbs[at] == "mind" and at + 1 < len(tokens) and tokens[at + 1].tag == "VBG":
            return at + 1 if at + 1 in verbs else None
        return at
    clause = clauses(tokens)
    polite = [i for i, t in enumerate(tokens) if t.text.lower() in PLEASE]
    if not polite:
        return min(verbs, default=None)
    here = clause[polite[0]]
    alone = all(clause[i] != here or i == polite[0] or not any(c.isalpha() for c in tokens[i].text)
                for i in range(len(tokens)))
    if alone:
        here = here - 1 if here > 0 else here + 1
    return next((i for i in sorted(verbs) if clause[i] == here), None)


def _action(analysis: Analysis, verbs: dict[int, str], at: int | None) -> str | None:
    """The lemma of the action asked for at ``at``; None for a verb of wanting ("Need hydration", "Please, I want
    eat something"): the request is for a thing, and what follows is the speaker's own act - unless *you*
    follows ("I want you to walk the dog"), whose verb is the action asked for."""
    if at is None:
        return None
    lemma = verbs.get(at, analysis.tokens[at].text.lower())
    if not is_desire_verb(lemma):
        return lemma
    tokens = analysis.tokens
    if at + 1 < len(tokens) and tokens[at + 1].text.lower() == "you":
        later = next((i for i in sorted(verbs) if i > at + 1), None)
        return None if later is None else verbs[later]
    return None


def _negative_imperative(analysis: Analysis, verbs: dict[int, str]) -> int | None:
    """The verb's token index in "Don't make tea" / "Do not ..." / "Never mind ...": an imperative, negated.

    The opening *do* would otherwise make the remark an inverted question ("Do you ...?"), which a
    base-form verb right after *do not* rules out.
    """
    alpha = [i for i, t in enumerate(analysis.tokens) if any(c.isalpha() for c in t.text)]
    words = [analysis.tokens[i].text.lower() for i in alpha]
    if len(words) > 2 and words[0] == "do" and words[1] == "not":
        at = alpha[2]
    elif len(words) > 1 and words[0] == "never":
        at = alpha[1]
    else:
        return None
    return at if analysis.tokens[at].tag in ("VB", "VBP") else None


LINKING_FORMS = frozenset({"am", "is", "are", "was", "were", "be", "been", "being", "feel", "feels", "felt",
                           "feeling", "seem", "seems", "seemed", "get", "gets", "got", "getting", "look", "looks",
                           "looked", "become", "becomes", "became", "sound", "sounds", "grow", "grows", "turn",
                           "turns", "stay", "stays", "keep"})
"""Inflected linking verbs (:data:`htask.ontology.analysis.LINKING_VERBS` as they are said)."""
