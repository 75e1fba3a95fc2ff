"""What ConceptNet says things are like: the ``HasProperty`` objects of a word's concept.

ConceptNet 4 holds tens of thousands of such assertions ("snow is cold", "tea
is hot", "rain is wet"), which say what a thing is like rather than what it
is related to.  The decision reads them to see whether what a skill makes
has the property opposite to the one a remark speaks of
(:mod:`htask.agent.remedy`).  Only one-word properties are kept: a phrase
("cold enough to freeze water") has no WordNet adjective to oppose.

A store without ConceptNet has no properties; every answer is then empty.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING
from urllib.parse import unquote

from htask.ontology import relations, vocab
from htask.ontology.store_access import access

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory

HAS_PROPERTY = relations.conceptnet("/r/HasProperty").predicate
CACHE_KEY = "_properties"


def concept_properties(memory: SemanticMemory, word: str) -> frozenset[str]:
    """The one-word ``HasProperty`` objects of ``word``'s concept, as concept texts; cached per open store."""
    cache: dict[str, frozenset[str]] = memory.cache.setdefault(CACHE_KEY, {})
    found = cache.get(word)
    if found is None:
        texts = (unquote(iri[len(vocab.CN_CONCEPT_EN):]) for iri in access(memory).objects(vocab.concept(word), HAS_PROPERTY)
                 if iri.startswith(vocab.CN_CONCEPT_EN))
        found = frozenset(t for t in texts if t and "_" not in t)
        cache[word] = found
    return found


def properties_of(memory: SemanticMemory, words: Iterable[str]) -> dict[str, frozenset[str]]:
    """:func:`concept_properties` of each word."""
    return {w: concept_properties(memory, w) for w in dict.fromkeys(words)}
