"""WordNet's hypernym closures and glosses, read once per synset: what a sense is, and what it says it is.

The decision's WordNet features (:mod:`htask.agent.bodily`,
:mod:`htask.agent.consumption`) ask the same question of many words - is
this sense a kind of that one? - so the closures are cached here, per
process, by synset name.
"""

from __future__ import annotations

from functools import lru_cache

TIME_ROOTS = ("time.n.05", "time_period.n.01", "time_unit.n.01")
"""WordNet's present time (today, tonight), periods (morning, week, winter, Thursday) and units of time (day, hour)."""


@lru_cache(maxsize=16384)
def hypernym_closure(name: str) -> frozenset[str]:
    """The synset ``name`` and every synset above it (hypernyms and instance hypernyms)."""
    from htask.ontology.lexicon import wordnet

    synset = wordnet().synset(name)
    return frozenset({name} | {h.name() for h in synset.closure(lambda s: s.hypernyms() + s.instance_hypernyms())})


@lru_cache(maxsize=16384)
def first_senses(lemma: str, pos: str, depth: int) -> tuple[str, ...]:
    """The names of the word's first ``depth`` senses in part of speech ``pos``."""
    from htask.ontology.lexicon import wordnet

    return tuple(s.name() for s in wordnet().synsets(lemma, pos=pos)[:depth])


@lru_cache(maxsize=8192)
def usual_senses(lemma: str, pos: str, depth: int) -> tuple[str, ...]:
    """:func:`first_senses`, without the senses WordNet's sense-tagged corpora never used when they used the
    first: WordNet orders a word's senses by those counts, so an untagged sense after a tagged one is a rare
    reading ("hand me that screwdriver" is the tool, tagged, not the cocktail).  A word none of whose senses
    was tagged keeps all ``depth``."""
    from htask.ontology.lexicon import wordnet

    synsets = wordnet().synsets(lemma, pos=pos)[:depth]
    counts = [max((l.count() for l in s.lemmas() if l.name().lower() == lemma), default=0) for s in synsets]
    if not counts or counts[0] == 0:
        return tuple(s.name() for s in synsets)
    return tuple(s.name() for s, c in zip(synsets, counts) if c > 0)


@lru_cache(maxsize=16384)
def similar_senses(name: str) -> tuple[str, ...]:
    """The synsets WordNet calls similar to the adjective synset ``name``: a satellite's head, a head's satellites."""
    from htask.ontology.lexicon import wordnet

    return tuple(s.name() for s in wordnet().synset(name).similar_tos())


@lru_cache(maxsize=4096)
def first_sense_file(lemma: str, pos: str) -> str | None:
    """The lexicographer file of the word's first sense in part of speech ``pos`` ("verb.possession" for *buy*),
    or None when WordNet has no such sense."""
    senses = first_senses(lemma, pos, 1)
    if not senses:
        return None
    from htask.ontology.lexicon import wordnet

    return wordnet().synset(senses[0]).lexname()


def is_kind_of(lemma: str, pos: str, depth: int, root: str) -> bool:
    """Whether one of the word's first ``depth`` senses is ``root`` or a kind of it."""
    return any(root in hypernym_closure(s) for s in first_senses(lemma, pos, depth))


@lru_cache(maxsize=16384)
def gloss_words(name: str) -> tuple[str, ...]:
    """The content words of the synset's gloss, lower-cased, in order: its alphabetic words that are no
    closed-class word ("a single serving of a beverage" -> single, serving, beverage).  The closed-class
    words say nothing of what the sense is, and each would cost a lookup of all its senses."""
    from htask.ontology.analysis import FUNCTION_WORDS
    from htask.ontology.lexicon import wordnet

    text = wordnet().synset(name).definition().replace(";", " ").replace(",", " ")
    return tuple(w for w in (t.lower() for t in text.split()) if w.isalpha() and w not in FUNCTION_WORDS)
