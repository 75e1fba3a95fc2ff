"""The remark's shape: how many clauses it has, whether *and* joins them, how long it is, whether it
describes a thing it names by no noun, and whether it says what came before ("after my run").

People who need something often say how they came to need it before saying what they feel ("I've been out
on the scaffold since six and my hands have gone numb"); a remark that asks for nothing is more often one
short clause ("The kettle's new").  How much that says is the decision model's to weigh, as for every feature
(:mod:`htask.agent.evidence`); nothing here names a need or a thing.  Counted in words and clauses (closed-class
grammar: :func:`htask.agent.denial.clauses`), not characters, so a typing style does not change it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from htask.agent.denial import clauses, joins_words
from htask.ontology.analysis import INDEFINITE_PRONOUNS

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis

SHAPE_FEATURES = ("clauses", "coordinated", "described_thing", "length", "after_event")
"""The evidence's names for :func:`shape_values`, in order."""
MAX_CLAUSES = 4
"""Clauses counted up to this many, scaled to 0..1: past four, one more says little."""
MAX_WORDS = 30
"""Words counted up to this many, scaled to 0..1 (the development remarks run from 1 to about 35 words)."""


def clause_count(analysis: Analysis) -> int:
    """How many of the remark's clauses hold a content word."""
    clause_of = clauses(analysis.tokens)
    return len({clause_of[at] for at in analysis.word_positions() if at is not None})


def coordinates_clauses(analysis: Analysis) -> bool:
    """Whether an *and* joins two clauses ("I'm soaked and I'm freezing"), not two words of one kind
    ("bread and cheese": :func:`htask.agent.denial.joins_words`)."""
    return any(t.text.lower() == "and" and not joins_words(analysis.tokens, i) for i, t in enumerate(analysis.tokens))


def describes_a_thing(analysis: Analysis) -> bool:
    """Whether an indefinite pronoun has what describes it right after it: an adjective or a participle
    ("something hot", "anything filling") or an infinitive ("something to eat") - a thing wanted by what it
    is like or what it is for, where no noun names it."""
    tokens = analysis.tokens
    return any(t.text.lower() in INDEFINITE_PRONOUNS and i + 1 < len(tokens)
               and (tokens[i + 1].tag.startswith(("JJ", "VBG", "VBN")) or tokens[i + 1].text.lower() == "to")
               for i, t in enumerate(tokens))


def word_count(analysis: Analysis) -> int:
    """The remark's words: tokens with a letter, punctuation and numbers in figures aside."""
    return sum(any(c.isalpha() for c in t.text) for t in analysis.tokens)


def follows_an_event(analysis: Analysis) -> bool:
    """Whether *after* opens a phrase of its own: "after my run", "after shouting bids all day"."""
    tokens = analysis.tokens
    return any(t.text.lower() == "after" and i + 1 < len(tokens)
               and tokens[i + 1].tag.startswith(("NN", "VBG", "DT", "PRP$", "CD", "JJ")) for i, t in enumerate(tokens))


def shape_values(analysis: Analysis) -> tuple[float, ...]:
    """The values of :data:`SHAPE_FEATURES` for one remark."""
    return (min(clause_count(analysis), MAX_CLAUSES) / MAX_CLAUSES, float(coordinates_clauses(analysis)),
            float(describes_a_thing(analysis)), min(word_count(analysis), MAX_WORDS) / MAX_WORDS,
            float(follows_an_event(analysis)))
