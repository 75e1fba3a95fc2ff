"""Where a remark's point begins: what follows a contrast is what the speaker means.

"It's freezing outside but I'm warm in this coat" and "I'm not peckish at
all, just chilled to the bone" set something up in order to set it aside.
Every reader of what a remark wants - the walk's seeds, the denial, the
remedy, the kinds of consumption, the lacks - reads it from the point on;
this module finds the point, and only from the remark's tokens, so that each
of those readers may ask without importing the others.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import TYPE_CHECKING

from htask.agent.denial import CLAUSE_PUNCTUATION, NEGATORS

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis, Token

CONTRASTIVE = frozenset({"but", "yet"})
RESTRICTIVE = frozenset({"just", "only"})
"""Adverbs that, after a negation and then a comma, open what the speaker does mean: "I'm not peckish, just
chilled", "Don't want anything to eat, just something hot to drink"."""
EXCEPTIVE = frozenset({"nothing", "anything", "everything", "all", "none", "nobody", "anyone", "everyone"})
"""Words before which *but* means "except" ("nothing but crisps"), opening no contrast."""
SUBJECT_TAGS = ("PRP", "NN", "EX")
"""Tags of words that can be a clause's subject (a pronoun, a noun, existential *there*)."""


@lru_cache(maxsize=64)  # the walk, the tense, the denial, the evidence, the kinds and the lacks ask, once per remark
def contrast_start(analysis: Analysis) -> int:
    """The token index where the remark's point begins: after its last *but* (or *yet*, or a *just* / *only*
    that follows a negation and a comma: :func:`_contrast_markers`) when the part after it states a state - an
    adjective or a participle - or is a clause of its own, a subject and then a verb; 0 otherwise.

    "It's freezing outside but I'm warm in this coat" sets the cold up to
    deny it, and so do "I was starving this morning, but then I had a fry-up"
    and "My toddler's hungry, but I've got his snack right here": what follows
    the *but* is what the speaker means.  A *but* followed by neither ("I'm
    freezing, but whatever", "..., but never mind") leaves the remark whole,
    and so does the *but* of "nothing but crisps", which means "except".
    """
    tokens = analysis.tokens
    at = max(_contrast_markers(tokens), default=None)
    if at is None:
        return 0
    rest = tokens[at + 1:]
    states = any(t.tag.startswith("JJ") or t.tag == "VBN" for t in rest)  # "..., just famished": a state
    clause = any(t.tag.startswith(SUBJECT_TAGS) and any(u.tag.startswith(("VB", "MD")) for u in rest[k + 1:])
                 for k, t in enumerate(rest))
    return at + 1 if states or clause else 0


def _contrast_markers(tokens: Sequence[Token]) -> list[int]:
    """The indices of the words that may open a contrast: *but* or *yet* (not the *but* of "nothing but"), and
    *just* or *only* right after a comma in a remark that has negated something before it.  A word that ends its
    clause is an adverb ("Is it tea time yet?")."""
    out = []
    negated = False
    for i, token in enumerate(tokens):
        lower = token.text.lower()
        conjunction = lower in CONTRASTIVE and i + 1 < len(tokens) and tokens[i + 1].text not in CLAUSE_PUNCTUATION \
            and not (i > 0 and tokens[i - 1].text.lower() in EXCEPTIVE)
        restriction = lower in RESTRICTIVE and negated and i > 0 and tokens[i - 1].text in CLAUSE_PUNCTUATION
        if conjunction or restriction:
            out.append(i)
        negated = negated or lower in NEGATORS
    return out
