"""Whether what a skill makes has the property opposite to one the remark speaks of: tea for the cold.

"It's snowing outside" names no need and nothing on the table, yet ConceptNet
says snow is cold and tea is hot, and WordNet says hot is the opposite of
cold: tea would remedy what the remark is about.  A remark's properties are
its content words themselves, read as adjectives, what ConceptNet says
they are like (:mod:`htask.ontology.properties`), and the words of the
WordNet gloss of each word's first sense in its part of speech (*frozen* is
"affected by freezing or by long and severe cold", *chill* "coldness due to
a cold environment"); a skill's are what
ConceptNet says its id's concept is like.  Each property word is read as its
first WordNet adjective sense, a satellite by its head (*icy* -> *cold*), and
the remark's heads are opposed by WordNet's antonymy; a negated adjective is read as its opposites
(:func:`_lacked`: "I can't get warm" speaks of the cold).  A noun for a time
(its first sense a kind of ``time.n.05``, ``time_period.n.01`` or
``time_unit.n.01``: *today*, *morning*, *week*) dates the remark and is not
what it is about, so its properties are not read (ConceptNet 4 holds "today
is cold").

How much the remedy says of a need is the decision model's to weigh (the
``remedies`` feature of :mod:`htask.agent.evidence`); nothing here names a
need or a temperature.  Without ConceptNet a skill has no properties, so
nothing remedies anything.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from functools import lru_cache
from typing import TYPE_CHECKING

from htask.agent.bodily import is_bodily, is_drive
from htask.agent.consumption import describes_a_consumable
from htask.agent.denial import clauses, in_negation_scope
from htask.agent.senses import TIME_ROOTS, first_senses, gloss_words, is_kind_of, similar_senses

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis
    from htask.ontology.pipeline import Understanding


@lru_cache(maxsize=16384)
def adjective_heads(word: str) -> frozenset[str]:
    """The head synset of the word's first adjective sense (itself, or a satellite's head); empty if it is none."""
    senses = first_senses(word, "a", 1)
    if not senses:
        return frozenset()
    if senses[0].rsplit(".", 2)[1] == "s":
        return frozenset(similar_senses(senses[0]))
    return frozenset(senses)


@lru_cache(maxsize=4096)
def opposites(head: str) -> frozenset[str]:
    """The synsets of the head adjective's antonyms (cold.a.01 -> hot.a.01)."""
    from htask.ontology.lexicon import wordnet

    return frozenset(a.synset().name() for lemma in wordnet().synset(head).lemmas() for a in lemma.antonyms())


def _names_a_time(lemma: str, pos: str) -> bool:
    """Whether the word is a noun whose first sense is a time (see the module docstring)."""
    return pos == "n" and any(is_kind_of(lemma, "n", 1, root) for root in TIME_ROOTS)


@lru_cache(maxsize=4096)
def _gloss_words(lemma: str, pos: str) -> tuple[str, ...]:
    """The words of the gloss of the word's first sense in ``pos``: *frozen* is "affected by ... long and severe
    cold", the noun *chill* "coldness due to a cold environment" (round 15: adjectives' glosses alone until then)."""
    senses = first_senses(lemma, pos, 1)
    return gloss_words(senses[0]) if senses else ()


def _heads(words: Iterable[str]) -> set[str]:
    return {h for w in words for h in adjective_heads(w)}


@lru_cache(maxsize=256)
def _words_of(head: str) -> frozenset[str]:
    """Every lemma of the head adjective and of its satellites: the only words whose first sense can be it."""
    from htask.ontology.lexicon import wordnet

    synset = wordnet().synset(head)
    return frozenset(lemma.name().lower() for s in (synset, *synset.similar_tos()) for lemma in s.lemmas())


@lru_cache(maxsize=64)
def _remedied(properties: frozenset[str]) -> tuple[frozenset[str], frozenset[str]]:
    """(the heads opposite to a product's properties, every word that may have one of them as its head)."""
    wanted = frozenset(o for h in _heads(properties) for o in opposites(h))
    return wanted, frozenset(w for h in wanted for w in _words_of(h))


def remedies(understanding: Understanding, skill: str | None, since: int = 0) -> bool:
    """Whether ``skill``'s product has a property opposite to one of the remark's (see the module docstring).

    Worked from the product's side: its properties' opposites, and the few
    words that can mean them, are read once per process; the remark's words
    (from token ``since`` on: the point after a contrast) and their properties
    are then looked up among those words.
    """
    if skill is None:
        return False
    wanted, candidates = _remedied(understanding.properties.get(skill, frozenset()))
    if not wanted:
        return False
    analysis = understanding.analysis
    clause_of = clauses(analysis.tokens)
    read = [(word, at) for word, at in zip(analysis.words, analysis.word_positions())
            if (at is None or at >= since)
            and not _names_a_time(word.lemma, word.pos) and not describes_a_consumable(analysis, word.pos, at)]
    negated = [word for word, at in read
               if word.pos == "a" and at is not None and in_negation_scope(analysis.tokens, at, clause_of)]
    said = {w for word, _ in read if word not in negated
            for w in (word.lemma, *understanding.properties.get(word.lemma, ()), *_gloss_words(word.lemma, word.pos))}
    return any(adjective_heads(w) & wanted for w in said & candidates) or \
        any(_lacked(h) & wanted for word in negated for h in adjective_heads(word.lemma))


@lru_cache(maxsize=1024)
def _lacked(head: str) -> frozenset[str]:
    """What a negated adjective says the speaker is instead: its antonyms, and those of the adjectives WordNet
    sees with it ("I can't get warm": warm.a.01 is opposed to cool, and seen with hot, opposed to cold)."""
    from htask.ontology.lexicon import wordnet

    return opposites(head) | frozenset(o for also in wordnet().synset(head).also_sees() for o in opposites(also.name()))


def feels_a_sensation(analysis: Analysis) -> bool:
    """Whether the remark states a bodily sensation and no drive: "My body is cold", not "I'm cold and hungry"
    (:mod:`htask.agent.bodily`); a negated adjective states the sensation it lacks (:func:`_lacked`): "I can't
    get warm" feels the cold."""
    words = analysis.words
    if any(is_drive(w.lemma, w.pos) for w in words):
        return False
    return any(is_bodily(w.lemma, w.pos) for w in words) or _lacks_a_sensation(analysis)


def _lacks_a_sensation(analysis: Analysis) -> bool:
    """Whether a negated adjective's opposites (:func:`_lacked`) include a bodily sensation's adjective."""
    from htask.ontology.lexicon import wordnet

    clause_of = clauses(analysis.tokens)
    return any(is_bodily(wordnet().synset(o).lemmas()[0].name(), "a")
               for word, at in zip(analysis.words, analysis.word_positions())
               if word.pos == "a" and at is not None and in_negation_scope(analysis.tokens, at, clause_of)
               for h in adjective_heads(word.lemma) for o in _lacked(h))


def remedying_skill(understanding: Understanding, proposed: str | None, possible: Sequence[str]) -> str | None:
    """The one skill that remedies a sensation the remark states, when the proposal does not: None otherwise.

    A walk from "My body is cold, very cold" can reach the sandwich's things first (ConceptNet keeps cold
    food in a fridge), yet the sensation is of the body, and only tea is hot.  Only a sensation is read
    so: a drive says itself what it needs (:mod:`htask.agent.consumption`), and a remedy for anything else
    the remark is about ("It's snowing outside") is left to the decision model's ``remedies`` weight (round 8:
    proposing the remedying skill for any remark raised the development remarks' whole-policy cost by 23.7).
    """
    if proposed is None or not feels_a_sensation(understanding.analysis) or remedies(understanding, proposed):
        return None
    remedying = [s for s in possible if s != proposed and remedies(understanding, s)]
    return remedying[0] if len(remedying) == 1 else None
