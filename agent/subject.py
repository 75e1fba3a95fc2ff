"""Who or what a remark's clause is about: its grammatical subject, read from closed-class words, tags and WordNet.

"I'm freezing", "My hands are freezing", "Gran is freezing" and "The cold store is freezing" have
the same form and nearly the same words, and the semantic memory lifts tea for all four.  What sets
them apart is the subject: the speaker (or a part of the speaker's body), another person or an
animal, or a thing.  A need of the speaker is what a helpful robot serves first; a state of someone
else is labelled both ways by the development writers ("Gran just came in and she's shivering" is
tea, "My sister says she's freezing in Norway" is none); a thing's state is mostly narration ("Bread's
gone up to two pounds a loaf", "The quarry canteen stopped serving lunch"), though a room's cold is a
need.  How much each says is fitted on the development remarks (:mod:`htask.agent.evidence`), not set
here.

The subject is the head of the noun phrase before the clause's first finite verb or modal - its last
noun or pronoun, prepositional phrases after it skipped - from ``since``, the point of a contrast
(:func:`htask.agent.contrast.contrast_start`).  A clause with no verb, or
whose verb comes first (an imperative, a question, "Just came in from the snow"), leaves its subject
out; the speaker is meant, and it counts as the speaker's.  Dummy subjects (*it*, *there*, *this*,
*that*) count as none: "It's freezing in here" is the speaker's surroundings.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from htask.agent.bodily import BODY_PART
from htask.agent.senses import is_kind_of

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis, Token

SPEAKER = "speaker"
OTHER = "other"
THING = "thing"
NONE = "none"

FINITE_TAGS = frozenset({"VBD", "VBP", "VBZ", "MD"})
"""Tags that mark a clause's finite verb; a base form (``VB``) is an imperative's or an infinitive's."""
SPEAKER_SUBJECTS = frozenset({"i", "we"})
SPEAKER_OBJECTS = frozenset({"me", "us"})
SPEAKER_PRONOUNS = SPEAKER_SUBJECTS | SPEAKER_OBJECTS
OTHER_PRONOUNS = frozenset({"he", "she", "they", "him", "her", "them", "you", "everyone", "everybody", "someone",
                            "somebody", "nobody", "anyone", "anybody"})
FIRST_POSSESSIVES = frozenset({"my", "our"})
LIVING_ROOTS = ("person.n.01", "animal.n.01")
"""WordNet's people and animals: a subject that is one is someone else (a nurse, a toddler, the dog)."""
SENSE_DEPTH = 1
"""A subject is read by its first sense: "hand" is a body part before it is a hired hand."""


def subject_of(analysis: Analysis, since: int = 0) -> str:
    """:data:`SPEAKER`, :data:`OTHER`, :data:`THING` or :data:`NONE` for the first clause from token ``since``."""
    tokens = analysis.tokens
    verb = next((i for i in range(since, len(tokens)) if _is_finite(tokens, i)), None)
    return SPEAKER if verb is None else _subject_before(analysis, verb, since)


def subject_of_verb(analysis: Analysis, verb: int) -> str:
    """:func:`subject_of` for the clause of the verb at token ``verb``: the head of the noun phrase before it
    (:data:`SPEAKER` when there is none)."""
    return _subject_before(analysis, verb, 0)


def _subject_before(analysis: Analysis, verb: int, since: int) -> str:
    tokens = analysis.tokens
    head = _subject_head(tokens, verb, since)
    if head is None:
        return SPEAKER
    lemma = next((word.lemma for word, at in zip(analysis.words, analysis.word_positions()) if at == head),
                 tokens[head].text.lower())
    return _kind_of_head(tokens, head, lemma, since)


def _is_finite(tokens: Sequence[Token], i: int) -> bool:
    """A finite verb or modal; a base form right after a noun or pronoun is a present tense the lexicon missed
    ("Cold drinks give me toothache"), elsewhere an imperative's or an infinitive's."""
    if tokens[i].tag in FINITE_TAGS:
        return True
    return tokens[i].tag == "VB" and i > 0 and tokens[i - 1].tag.startswith(("NN", "PRP")) and \
        tokens[i - 1].tag != "PRP$"


def _is_nominal(token: Token) -> bool:
    return token.tag.startswith(("NN", "PRP", "EX")) and token.tag != "PRP$"


def _subject_head(tokens: Sequence[Token], verb: int, since: int) -> int | None:
    """The head noun or pronoun of the noun phrase before ``verb``: the last of its nouns, skipping the
    prepositional phrases after it ("The nurses on the night shift say ..." is about the nurses)."""
    head = None
    for i in range(verb - 1, since - 1, -1):
        token = tokens[i]
        if token.tag in (",", ":", "CC") or token.tag.startswith("W"):
            break
        if token.tag == "IN":
            if head is None or i == since or tokens[i - 1].tag in (",", ":", "CC"):
                break  # a subordinator opens the clause ("Since I came in ...")
            head = None  # the noun found was the preposition's object
        elif head is None and _is_nominal(token):
            head = i
    return head


def _kind_of_head(tokens: Sequence[Token], head: int, lemma: str, since: int) -> str:
    word = tokens[head].text.lower()
    if word in SPEAKER_PRONOUNS:
        return SPEAKER
    if word in OTHER_PRONOUNS:
        return OTHER
    if tokens[head].tag.startswith(("PRP", "EX")):
        return NONE  # it, there, this, that
    if tokens[head].tag.startswith("NNP") and not tokens[head].text.isupper():
        return OTHER  # a name: "Gran", "Mrs Hughes"
    if any(is_kind_of(lemma, "n", SENSE_DEPTH, root) for root in LIVING_ROOTS):
        return OTHER
    if is_kind_of(lemma, "n", SENSE_DEPTH, BODY_PART):
        return SPEAKER if _possessor(tokens, head, since) in FIRST_POSSESSIVES else OTHER
    return THING


def _possessor(tokens: Sequence[Token], head: int, since: int) -> str | None:
    """The possessive determiner of the noun phrase that ends at ``head`` ("my", "his"), if it has one."""
    for i in range(head - 1, since - 1, -1):
        if tokens[i].tag == "PRP$":
            return tokens[i].text.lower()
        if not tokens[i].tag.startswith(("JJ", "NN", "RB", "DT")):
            return None
    return None
