"""Whether a remark states a bodily state: a physiological drive or a bodily sensation, by WordNet's hierarchy.

"I'm famished" and "I feel sad" have the same form (an adjective after a
linking verb) and, in the semantic memory, about the same lift towards the
table's food: both walks spread from a feeling.  What sets the first apart
is the *kind* of feeling.  WordNet files hunger and thirst under
``drive.n.09`` ("a physiological state corresponding to a strong need or
desire") and the sensation of cold under ``somesthesia.n.01`` ("the
perception of tactile or proprioceptive or visceral sensations"); sadness is
an emotion, wetness a condition of things.  A remark that states a drive or a
sensation of the body is the "need" form of issue 11's list, and the decision
model weighs it like any other feature: how much it counts is fitted on the
development remarks, not set here.

A content word states a bodily state when one of its first senses in the part
of speech the sentence gives - or a sense WordNet calls similar to it (the
head of an adjective satellite: *peckish* -> *hungry*) - is derivationally
related to a noun under one of :data:`BODILY_ROOTS` (*hungry* -> *hunger*,
*cold* -> *cold*, "the sensation produced by low temperatures"), or is such a
noun itself; a verb sense that WordNet defines as a state, "be cold"
(freeze.v.03), means what the adjective means.  Only WordNet's structure is read: no word names a need here.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from htask.agent.senses import first_senses, is_kind_of

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis

DRIVE = "drive.n.09"
BODILY_ROOTS = frozenset({DRIVE, "somesthesia.n.01"})
"""WordNet's physiological drives (hunger, thirst) and the body's sensations (cold, pain, touch)."""
SENSE_DEPTH = 3
BODY_PART = "body_part.n.01"
"""WordNet's "any part of an organism such as an organ or extremity": throat, lip, stomach, finger."""
BODY_PART_DEPTH = 2
"""A noun names a body part through its first senses only, as :mod:`htask.agent.evidence` reads names."""
"""A word states a bodily state through its first senses only, as :mod:`htask.agent.form` reads verbs of wanting."""
COPULAS = frozenset({"be", "feel", "become"})
"""Linking verbs that open a gloss defining a verb by a state ("be cold")."""
WORDNET_POS = frozenset("anvr")
"""The analysis's parts of speech; WordNet's senses of an adjective (``a``) include its satellites."""


def _pos(synset: Any) -> str:
    """The synset's tag from its name (``cold.a.01`` -> ``a``): no store query, unlike ``synset.pos()``."""
    return synset.name().rsplit(".", 2)[1]


def _derived(synset: Any) -> set[Any]:
    """The synsets of every lemma's derivationally related forms (the store's view reads them in one pass)."""
    lean = getattr(synset, "derived_synsets", None)
    if lean is not None:
        return set(lean())
    return {d.synset() for lemma in synset.lemmas() for d in lemma.derivationally_related_forms()}


@lru_cache(maxsize=1)
def bodily_synsets() -> frozenset[str]:
    """:data:`BODILY_ROOTS` and every synset below them (36 in WordNet 3.0), read once per process.

    Going down from the two roots once is cheaper than going up from every word's nouns.
    """
    return _below(BODILY_ROOTS)


def _below(roots: frozenset[str]) -> frozenset[str]:
    """``roots`` and every synset below them."""
    from htask.ontology.lexicon import wordnet

    wn = wordnet()
    found = set(roots)
    todo = list(roots)
    while todo:
        for child in wn.synset(todo.pop()).hyponyms():
            if child.name() not in found:
                found.add(child.name())
                todo.append(child.name())
    return frozenset(found)


def copular_adjectives(synset: Any) -> list[str]:
    """The adjectives a verb sense is defined as being: freeze.v.03 is "be cold", starve.v.01 "be hungry; ...".

    WordNet defines many state verbs by a linking verb and an adjective; the
    verb then means the state the adjective names.  Each ``;``-separated part
    of the gloss that is exactly "be/feel/become ADJECTIVE" gives one.
    """
    out = []
    for part in synset.definition().split(";"):
        words = part.split()
        if len(words) == 2 and words[0] in COPULAS and words[1].isalpha():
            out.append(words[1])
    return out


@lru_cache(maxsize=8192)
def related_synsets(lemma: str, pos: str) -> frozenset[str]:
    """The synsets a word reaches as the module docstring says: its first senses, a satellite's head, their derivations."""
    from htask.ontology.lexicon import wordnet

    if pos not in WORDNET_POS:
        return frozenset()
    senses = wordnet().synsets(lemma, pos=pos)[:SENSE_DEPTH]
    near = set(senses)
    for synset in senses:
        if _pos(synset) == "s":  # a satellite's head; a head's many satellites would say nothing of the word
            near |= set(synset.similar_tos())
    related = set(near)
    for synset in near:
        related |= _derived(synset)
    return frozenset(s.name() for s in related)


@lru_cache(maxsize=8192)
def state_synsets(lemma: str, pos: str) -> frozenset[str]:
    """What :func:`related_synsets` reaches and, for a verb sense defined as a state ("starve": "be hungry",
    freeze.v.03: "be cold"), what the adjective's reaches."""
    from htask.ontology.lexicon import wordnet

    out = set(related_synsets(lemma, pos))
    if pos == "v":
        for synset in wordnet().synsets(lemma, pos="v")[:SENSE_DEPTH]:
            for adjective in copular_adjectives(synset):
                out |= related_synsets(adjective, "a")
    return frozenset(out)


@lru_cache(maxsize=1)
def drive_synsets() -> frozenset[str]:
    """WordNet's physiological drives alone (hunger, thirst ...): the part of :func:`bodily_synsets` under
    ``drive.n.09``, the states that may take an object ("hungry for success")."""
    return _below(frozenset({DRIVE}))


def is_drive(lemma: str, pos: str) -> bool:
    """Whether the word ``lemma`` in part of speech ``pos`` names a physiological drive (:func:`drive_synsets`)."""
    return bool(state_synsets(lemma, pos) & drive_synsets())


def is_bodily(lemma: str, pos: str) -> bool:
    """Whether the word ``lemma`` in part of speech ``pos`` (a, n, v, r) names a drive or a bodily sensation."""
    return bool(state_synsets(lemma, pos) & bodily_synsets())


def names_body_part(analysis: Analysis) -> bool:
    """Whether one of the remark's nouns names a part of the body ("my throat", "our fingers"): a first sense under
    :data:`BODY_PART`.  A body part is where a sensation is felt; how much that says of a need is fitted, not set."""
    return any(w.pos == "n" and is_kind_of(w.lemma, "n", BODY_PART_DEPTH, BODY_PART) for w in analysis.words)


DIGESTIVE_SYSTEM = "digestive_system.n.01"
"""WordNet's "the system that makes food absorbable into the body": the throat, the tongue, the stomach are its
parts (by WordNet's part holonyms), a knee or a toe is not."""


@lru_cache(maxsize=4096)
def _part_of(name: str, whole: str) -> bool:
    """Whether the synset ``name`` is, through WordNet's part holonyms, a part of ``whole``."""
    from htask.ontology.lexicon import wordnet

    parts = wordnet().synset(name).closure(lambda s: s.part_holonyms())
    return any(p.name() == whole for p in parts)


def names_digestive_part(analysis: Analysis) -> bool:
    """Whether one of the remark's nouns names a part of the digestive system by one of its first senses ("my
    throat is sore", "my tummy is rumbling"): where what a skill makes goes, unlike a knee or a toe."""
    return any(w.pos == "n" and any(_part_of(s, DIGESTIVE_SYSTEM) for s in first_senses(w.lemma, "n", BODY_PART_DEPTH))
               for w in analysis.words)


def states_bodily(analysis: Analysis, since: int = 0, describes: Callable[[str, int | None], bool] | None = None) -> bool:
    """Whether one of the remark's content words (from token ``since`` on) names a drive or a bodily sensation.

    ``describes(pos, at)``: whether the word at token ``at`` only describes a thing ("*cold* drinks"), and so
    states nothing of the speaker."""
    return any((is_bodily(word.lemma, word.pos) or word.pos == "a" and participle_is_bodily(word.text.lower()))
               for word, at in zip(analysis.words, analysis.word_positions())
               if (at is None or at >= since) and not (describes is not None and describes(word.pos, at)))


@lru_cache(maxsize=4096)
def participle_is_bodily(word: str) -> bool:
    """Whether an adjective that is a verb's participle names a bodily state through its verb.  WordNet's
    *dehydrated* ("suffering from excessive loss of water from the body") is a satellite with no derivation,
    so nothing links it to a drive or a sensation; its verb *dehydrate* has *dehydration* (dehydration.n.02,
    a state below :data:`BODILY_ROOTS`) among its derivations.  A word that is no inflected verb form is only
    itself."""
    from htask.ontology.analysis import Morphology

    verb = Morphology().lemma(word, "v")
    return verb != word and is_bodily(verb, "v")
