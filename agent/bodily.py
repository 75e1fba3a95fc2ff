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
noun itself.  Only WordNet's structure is read: no word names a need here.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis

BODILY_ROOTS = frozenset({"drive.n.09", "somesthesia.n.01"})
"""WordNet's physiological drives (hunger, thirst) and the body's sensations (cold, pain, touch)."""
SENSE_DEPTH = 3
"""A word states a bodily state through its first senses only, as :mod:`htask.agent.form` reads verbs of wanting."""
WORDNET_POS = {"a": ("a", "s"), "n": ("n",), "v": ("v",), "r": ("r",)}
"""The analysis's parts of speech as WordNet's synset tags (an adjective may be a head or a satellite)."""


def _related(synsets: Iterable[Any]) -> set[Any]:
    """The synsets and those their lemmas are derivationally related to."""
    out = set(synsets)
    for synset in list(out):
        out |= {d.synset() for lemma in synset.lemmas() for d in lemma.derivationally_related_forms()}
    return out


@lru_cache(maxsize=8192)
def is_bodily(lemma: str, pos: str) -> bool:
    """Whether the word ``lemma`` in part of speech ``pos`` (a, n, v, r) names a drive or a bodily sensation."""
    from htask.ontology.lexicon import wordnet

    tags = WORDNET_POS.get(pos, (pos,))
    senses = [s for s in wordnet().synsets(lemma) if s.pos() in tags][:SENSE_DEPTH]
    near = set(senses)
    for synset in senses:
        near |= set(synset.similar_tos())
    for synset in _related(near):
        if synset.pos() != "n":
            continue
        kinds = {synset.name()} | {h.name() for h in synset.closure(lambda s: s.hypernyms())}
        if kinds & BODILY_ROOTS:
            return True
    return False


def states_bodily(analysis: Analysis) -> bool:
    """Whether one of the remark's content words names a drive or a bodily sensation."""
    return any(is_bodily(word.lemma, word.pos) for word in analysis.words)
