"""WordNet's hypernym closures, read once per synset: what a sense is, and every kind it is a kind of.

The decision's WordNet features (:mod:`htask.agent.bodily`,
:mod:`htask.agent.consumption`) ask the same question of many words - is
this sense a kind of that one? - so the closures are cached here, per
process, by synset name.
"""

from __future__ import annotations

from functools import lru_cache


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


def is_kind_of(lemma: str, pos: str, depth: int, root: str) -> bool:
    """Whether one of the word's first ``depth`` senses is ``root`` or a kind of it."""
    return any(root in hypernym_closure(s) for s in first_senses(lemma, pos, depth))
