"""What the remark says is lacking, read from WordNet's glosses: *dry* is "free from liquid", and tea is a liquid.

"I'm parched" names no drive WordNet links to thirst (*parched* is "dried
out by heat", similar to *dry*), and a walk from it reaches bread by way of
dough (wetness, sogginess, doughy).  WordNet's own definition says what is
missing: *dry* is "free from liquid or moisture; lacking natural or normal
moisture or depleted of water".  A skill whose product is a kind of what an
adjective's gloss says is lacking would fill that lack.

The glosses are read with the few phrases English definitions use to say
that something is absent (:data:`LACK_MARKERS`); the noun after one (past
its modifiers: "lacking natural or normal moisture") is read by its first
sense.  Only an adjective's first sense, and the senses WordNet calls similar
to it (a satellite's head, a head's satellites), are read; an adjective right before a food or a drink describes that ("dry
bread") and is not read.  Nothing here names a need, a drink or a food.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import TYPE_CHECKING

from htask.agent.consumption import describes_a_consumable
from htask.agent.contrast import contrast_start
from htask.agent.senses import first_senses, hypernym_closure, similar_senses

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis

LACK_MARKERS = (("free", "from"), ("lacking",), ("lacking", "in"), ("lack", "of"), ("depleted", "of"),
                ("devoid", "of"), ("deficient", "in"), ("short", "of"), ("needing",), ("without",))
"""The phrases with which a gloss says that something is absent ("free from liquid", "needing moisture")."""
NOUN_REACH = 4
"""How many words after a marker its noun may come, past the adjectives and conjunctions that modify it."""
GENERAL_ROOTS = frozenset({"entity.n.01", "physical_entity.n.01", "abstraction.n.06", "matter.n.03",
                           "substance.n.01", "substance.n.07", "part.n.01", "relation.n.01"})
"""WordNet's top categories: a gloss lacking "matter" or "substance" says nothing about what would fill it."""


@lru_cache(maxsize=4096)
def gloss_lacks(synset_name: str) -> frozenset[str]:
    """The first noun senses of the words the synset's gloss says are lacking: every word after a marker,
    up to :data:`NOUN_REACH` words or a comma or semicolon, that is no closed-class word and has a noun sense
    ("free from liquid or moisture" -> liquid.n.01, moisture.n.01).  A modifier's own noun sense comes along
    ("natural"), but only what a product is a kind of counts (:func:`fills_a_lack`)."""
    from htask.ontology.analysis import FUNCTION_WORDS
    from htask.ontology.lexicon import wordnet

    text = wordnet().synset(synset_name).definition().lower()
    words = [w.strip("()'`") for w in text.replace(";", " ; ").replace(",", " , ").split()]
    found: set[str] = set()
    for i in range(len(words)):
        for marker in LACK_MARKERS:
            if tuple(words[i:i + len(marker)]) != marker:
                continue
            for word in words[i + len(marker):i + len(marker) + NOUN_REACH]:
                if word in (";", ","):
                    break
                senses = () if word in FUNCTION_WORDS or not word.isalpha() else first_senses(word, "n", 1)
                if senses and senses[0] not in GENERAL_ROOTS:
                    found.add(senses[0])
    return frozenset(found)


@lru_cache(maxsize=4096)
def adjective_lacks(lemma: str) -> frozenset[str]:
    """What the word's first adjective sense, and the senses WordNet calls similar to it (a satellite's head, a
    head's satellites), say is lacking."""
    senses = first_senses(lemma, "a", 1)
    if not senses:
        return frozenset()
    return frozenset(n for name in (senses[0], *similar_senses(senses[0])) for n in gloss_lacks(name))


@lru_cache(maxsize=64)  # the evidence and the proposal's swap both ask, once per remark and skill
def lacks(analysis: Analysis) -> frozenset[str]:
    """The synsets the remark's adjectives say are lacking (see the module docstring); in a contrast, only the
    adjectives of its point (:func:`contrast_start`: "Not peckish at all, just parched." lacks no food)."""
    start = contrast_start(analysis)
    return frozenset(n for word, at in zip(analysis.words, analysis.word_positions())
                     if word.pos == "a" and (at is None or at >= start)
                     and not describes_a_consumable(analysis, word.pos, at)
                     for n in adjective_lacks(word.lemma))


def fills_a_lack(analysis: Analysis, skill: str | None) -> bool:
    """Whether ``skill``'s product (its id's first noun sense) is a kind of something the remark says is lacking."""
    if skill is None:
        return False
    product = first_senses(skill, "n", 1)
    lacking = lacks(analysis)
    return bool(product and lacking) and bool(lacking & hypernym_closure(product[0]))


def filling_skill(analysis: Analysis, proposed: str | None, possible: Sequence[str]) -> str | None:
    """The one skill whose product fills a lack the remark states, when the proposal's does not: None otherwise."""
    if proposed is None or fills_a_lack(analysis, proposed):
        return None
    filling = [s for s in possible if s != proposed and fills_a_lack(analysis, s)]
    return filling[0] if len(filling) == 1 else None
