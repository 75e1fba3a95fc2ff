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

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from htask.ontology.analysis import MODALS

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis

FORMS = ("feeling", "desire", "request", "question", "greeting", "narration")
WH_WORDS = frozenset({"what", "where", "when", "who", "whom", "whose", "why", "how", "which"})
INVERTING = frozenset({"is", "are", "am", "was", "were", "do", "does", "did", "have", "has", "had"}) | MODALS
NEGATIONS = frozenset({"not", "no", "never", "nothing", "nobody", "none", "neither", "nor"})
FORMULAS = frozenset({"hello", "hi", "hey", "hiya", "greetings", "morning", "afternoon", "evening", "night", "good",
                      "goodbye", "bye", "later", "see", "nice", "meet", "thank", "thanks", "cheers", "appreciate",
                      "appreciated", "welcome", "sorry", "great", "job", "well", "done", "much", "lot", "how",
                      "you", "are", "there", "robot", "a", "to", "for", "your", "help", "very", "so", "all", "it"})
"""Discourse formulas (greetings, farewells, thanks, apologies) and the words that go with them:
a remark made of nothing else asks for nothing."""
DESIRE_SENSES = frozenset({"desire.v.01", "want.v.02", "necessitate.v.01", "like.v.02", "wish.v.02"})
"""WordNet's verb synsets for wanting and needing: a verb whose senses fall under one of these expresses a desire."""
DESIRE_SENSE_DEPTH = 3


@dataclass(frozen=True)
class Form:
    """How a remark was said; ``verb`` is the lemma of the action a request asks for, if any."""

    kind: str  # one of FORMS
    negated: bool
    verb: str | None = None
    past: bool = False  # the first finite verb is in the past tense: a narrated event, not a present state
    first_person: bool = False  # the speaker speaks of themselves (I, me, my, we ...)
    conditional: bool = False  # a declarative with would/could/might ("a tea would be nice", "I could eat")

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "negated": self.negated, "verb": self.verb, "past": self.past,
                "first_person": self.first_person, "conditional": self.conditional}


@lru_cache(maxsize=4096)
def is_desire_verb(lemma: str) -> bool:
    """Whether one of the verb's first WordNet senses is, or falls under, a sense of wanting or needing."""
    from htask.ontology.lexicon import wordnet

    wn = wordnet()
    for synset in wn.synsets(lemma, pos="v")[:DESIRE_SENSE_DEPTH]:
        names = {synset.name()} | {h.name() for h in synset.closure(lambda s: s.hypernyms())}
        if names & DESIRE_SENSES:
            return True
    return False


def _words(analysis: Analysis) -> list[str]:
    return [t.text.lower() for t in analysis.tokens if any(c.isalpha() for c in t.text)]


FIRST_PERSON = frozenset({"i", "me", "my", "mine", "myself", "we", "us", "our", "ours", "ourselves"})
CONDITIONAL_MODALS = frozenset({"would", "could", "might"})
FINITE_TAGS = frozenset({"VBD", "VBP", "VBZ", "MD", "VB"})


def grammar_of(analysis: Analysis) -> tuple[bool, bool, bool]:
    """(past, first_person, conditional) from closed-class words and tags alone.

    *past*: the first finite verb (or modal, or an imperative's base form) is
    tagged ``VBD`` ("I ate", "the cup was chipped"; "I haven't had" is present
    perfect).  *first_person*: a first-person pronoun or possessive.
    *conditional*: *would*, *could* or *might* after the first word of a
    declarative - the mood of wishing ("a cup of tea would be nice").
    """
    words = _words(analysis)
    past = False
    for token in analysis.tokens:
        if token.tag in FINITE_TAGS:
            past = token.tag == "VBD"
            break
    first_person = any(w in FIRST_PERSON for w in words)
    conditional = bool(words) and words[0] not in INVERTING and any(w in CONDITIONAL_MODALS for w in words[1:])
    return past, first_person, conditional


def remark_form(analysis: Analysis) -> Form:
    """The remark's form, with the grammar of :func:`grammar_of` (see :func:`_kind_of`)."""
    form = _kind_of(analysis)
    past, first_person, conditional = grammar_of(analysis)
    return Form(form.kind, form.negated, form.verb, past, first_person, conditional)


def _kind_of(analysis: Analysis) -> Form:
    """The form of the remark (see the module docstring); the first matching rule wins.

    greeting (only formula words) > question (a question mark, a wh-word or an
    inverted auxiliary first, unless "can/could/would you ..." makes it a
    request) > request (an imperative, *please*, "let us", "can you ...",
    "can I have/get ...") > desire (a verb of wanting) > feeling (an adjective
    after a linking verb, or in a remark with no verb at all) > narration.
    """
    tokens = analysis.tokens
    words = _words(analysis)
    negated = any(w in NEGATIONS for w in words)
    if not words:
        return Form("narration", negated)
    if all(w in FORMULAS for w in words):
        return Form("greeting", negated)
    content_verbs = [w.lemma for w in analysis.words if w.pos == "v"]
    first = words[0]
    polite = "please" in words
    asks_you = len(words) > 1 and first in MODALS and words[1] == "you"
    asks_for_me = len(words) > 2 and first in MODALS and words[1] == "i" and words[2] in ("have", "get")
    lets = first == "let" and len(words) > 1 and words[1] in ("us", "me")
    verb = None
    if asks_you or polite or lets:
        verb = next((v for v in content_verbs), None)
        if lets and len(words) > 2 and words[2] == "have":
            verb = "have"
        return Form("request", negated, verb)
    if asks_for_me:
        return Form("request", negated, words[2])
    imperative = next((t for t in tokens if any(c.isalpha() for c in t.text)), None)
    if imperative is not None and imperative.tag == "VB" and first not in INVERTING and first not in WH_WORDS:
        return Form("request", negated, analysis.words[0].lemma if analysis.words and analysis.words[0].pos == "v"
                    else first)
    if analysis.text.rstrip().endswith("?") or first in WH_WORDS or first in INVERTING:
        return Form("question", negated)
    if any(is_desire_verb(v) for v in content_verbs) or any(
            words[i] in MODALS and words[i + 1] in ("like", "love", "prefer", "use") for i in range(len(words) - 1)):
        return Form("desire", negated)
    verbless = not any(t.tag.startswith(("VB", "MD")) for t in tokens)
    if any(t.tag.startswith("JJ") for t in tokens) and (verbless or any(t.text.lower() in LINKING_FORMS for t in tokens)):
        # "Not hungry, thanks." and "So cold." leave out "I am": an adjective with no verb at all is a feeling too.
        return Form("feeling", negated)
    return Form("narration", negated)


LINKING_FORMS = frozenset({"am", "is", "are", "was", "were", "be", "been", "being", "feel", "feels", "felt",
                           "feeling", "seem", "seems", "seemed", "get", "gets", "got", "getting", "look", "looks",
                           "looked", "become", "becomes", "became", "sound", "sounds", "grow", "grows", "turn",
                           "turns", "stay", "stays", "keep"})
"""Inflected linking verbs (:data:`htask.ontology.analysis.LINKING_VERBS` as they are said)."""
