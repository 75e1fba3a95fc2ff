"""Whether a remark's negation denies the need itself, or only something beside it.

"I'm not hungry" denies the feeling; "I'm so hungry I can't think straight"
states it, with a negation in another part of the sentence.  "A sandwich,
please, no cheese" asks for a sandwich; "No tea for me, thanks" refuses one.
Counting any negation anywhere as a denial turned needs into questions, so a
negation denies only when its *scope* covers the remark's *head*:

* the head is what the form rests on (:mod:`htask.agent.form`): a feeling's
  predicate adjectives or participles ("I feel *cold*", "my lips are all
  *cracked*"; without one, every adjective), a desire's verbs of wanting ("I don't
  *want* ..."), a request's verb ("Don't *make* tea"), or, for a request with
  no verb, the first noun ("*Lunch*, please, nothing fancy");
* a negation (*not*, *never*, *no*, *nothing* ...) scopes over the rest of its
  clause, and a clause ends at punctuation or at a conjunction ("..., and not
  too strong", "... if it's no bother"), except an *and* / *or* between two
  words of one kind ("not to eat or drink");
* the remark is denied when every head lies in a negation's scope ("I'm not
  hungry, just tired" states tiredness); in a contrast, only the heads from its
  point on count ("I don't want anything to eat, but I'm freezing": the
  caller's ``since``, :func:`htask.agent.contrast.contrast_start`) - a feeling only when a negated head
  is a state of need, a drive or a bodily sensation ("I can't get warm" states
  the cold; "I'm not fussy" says nothing of a need);
* a refusal is denied whatever its head: an opening *no* / *nope* / *nah* on
  its own ("No, thanks."), or a clause opened by a negative quantifier with
  "for me/us" ("Nothing for me", "I'm on a diet, so no cake for us").

All of it is closed-class English grammar; no word here names a thing or a need.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis, Token

NEGATORS = frozenset({"not", "no", "never", "nothing", "nobody", "none", "neither", "nor"})
CLAUSE_PUNCTUATION = frozenset({",", ".", ":", ";", "!", "?", "--", "-"})
CLAUSE_CONJUNCTIONS = frozenset({"and", "but", "or", "if", "because", "though", "although", "while", "since",
                                 "unless", "whereas", "cause", "cos"})
REFUSALS = frozenset({"no", "nope", "nah"})
NEGATIVE_QUANTIFIERS = frozenset({"no", "nothing", "none", "neither"})
CLAUSE_OPENERS = CLAUSE_CONJUNCTIONS | {"so", "then", "just", "thanks", "thank", "you"}
"""Words that may open a clause before its first word proper ("..., so no snacks for me")."""
REFUSAL_FOLLOWERS = frozenset({"thanks", "thank", "thx", "ta"})
DENIABLE = frozenset({"feeling", "desire", "request"})
"""Forms whose negated head denies the need (a question or a narration states or asks nothing to deny)."""


WORD_COORDINATORS = frozenset({"and", "or", "nor"})
"""Conjunctions that may join two words of one clause ("not to eat or drink") instead of two clauses."""


def joins_words(tokens: Sequence[Token], i: int) -> bool:
    """Whether the coordinator at ``i`` joins two words of one kind (verb or verb, noun and noun, adjective and
    adjective): "I'm not to eat or drink anything" keeps *drink* under the *not*; "I'm not hungry and I'm
    cold" opens a clause, for a subject follows the *and*."""
    if tokens[i].text.lower() not in WORD_COORDINATORS or i == 0 or i + 1 >= len(tokens):
        return False
    before, after = tokens[i - 1].tag[:2], tokens[i + 1].tag[:2]
    return before == after and before in ("VB", "NN", "JJ")


def clauses(tokens: Sequence[Token]) -> list[int]:
    """Each token's clause number: a clause ends at punctuation and before a conjunction (unless it joins two
    words of one kind: :func:`joins_words`)."""
    out: list[int] = []
    clause = 0
    for i, token in enumerate(tokens):
        lower = token.text.lower()
        if lower in CLAUSE_CONJUNCTIONS and not joins_words(tokens, i):
            clause += 1
        out.append(clause)
        if token.tag in CLAUSE_PUNCTUATION or lower in CLAUSE_PUNCTUATION:
            clause += 1
    return out


def before_adverbs(tokens: Sequence[Token], index: int, stops: frozenset[str]) -> int:
    """The index of the word before ``index``, past the adverbs between that are not in ``stops`` (0 at the
    remark's start): what a verb follows, whatever adverbs stand between ("I just don't drink", "..., now feed
    me").  The caller's ``stops`` are the adverbs it reads itself (a negator, a clause opener)."""
    j = index - 1
    while j > 0 and tokens[j].tag == "RB" and tokens[j].text.lower() not in stops:
        j -= 1
    return j


def _alphabetic(tokens: Sequence[Token]) -> list[int]:
    return [i for i, t in enumerate(tokens) if any(c.isalpha() for c in t.text)]


def is_refusal(tokens: Sequence[Token], since: int = 0) -> bool:
    """"No, thanks." / "Nope." / "Nothing for me" / "..., so no soup for us today": the remark refuses, whatever
    else it says (a clause opened by a negative quantifier and "for me/us") - from its point ``since`` on (the
    start after a contrast: "No sandwich for me, but I'd take a cuppa." refuses only what it sets aside)."""
    alphabetic = [i for i in _alphabetic(tokens) if i >= since]
    if not alphabetic:
        return False
    first = alphabetic[0]
    after = tokens[first + 1] if first + 1 < len(tokens) else None
    if tokens[first].text.lower() in REFUSALS and (after is None or after.tag in CLAUSE_PUNCTUATION
                                 or after.text.lower() in REFUSAL_FOLLOWERS):
        return True
    clause_of = clauses(tokens)
    starts: dict[int, int] = {}
    for i in alphabetic:
        if tokens[i].text.lower() not in CLAUSE_OPENERS:
            starts.setdefault(clause_of[i], i)
    for start in starts.values():
        if tokens[start].text.lower() not in NEGATIVE_QUANTIFIERS:
            continue
        after = [t.text.lower() for t in tokens[start + 1:start + 6] if any(c.isalpha() for c in t.text)]
        if any(a == "for" and b in ("me", "us") for a, b in zip(after, after[1:])):
            return True
    return False


def heads(tokens: Sequence[Token], kind: str, is_linking: Callable[[str], bool],
          is_desire: Callable[[str], bool], request_verb: int | None = None) -> list[int]:
    """The token indices the form rests on (see the module docstring); empty when none is found.

    ``is_linking(word)``: an inflected linking verb; ``is_desire(word)``: a
    verb of wanting; ``request_verb``: the token index of a request's verb
    (:mod:`htask.agent.form` finds it).
    """
    if kind == "feeling":
        found = []
        for i, token in enumerate(tokens):
            if not token.tag.startswith(("JJ", "VBN", "VBD")):
                continue
            j = i - 1
            while j >= 0 and (tokens[j].tag.startswith("RB") or tokens[j].text.lower() in NEGATORS
                              or tokens[j].tag == "DT" and tokens[j].text.lower() in ("a", "all")
                              or tokens[j].text.lower() == "bit"):
                j -= 1
            if j >= 0 and is_linking(tokens[j].text.lower()) or token.tag.startswith("JJ") and (
                    j < 0 or tokens[j].tag in CLAUSE_PUNCTUATION):
                found.append(i)
        return found or [i for i, t in enumerate(tokens) if t.tag.startswith("JJ")]
    if kind == "desire":
        return [i for i, t in enumerate(tokens) if t.tag.startswith("VB") and is_desire(t.text.lower())]
    if kind == "request":
        if request_verb is not None:
            return [request_verb]
        nouns = [i for i, t in enumerate(tokens) if t.tag.startswith("NN") and t.text.lower() not in NEGATORS]
        return nouns[:1]
    return []


def in_negation_scope(tokens: Sequence[Token], index: int, clause_of: Sequence[int] | None = None) -> bool:
    """Whether a negator stands before ``tokens[index]`` in the same clause (``clause_of``: :func:`clauses`)."""
    clause_of = clause_of if clause_of is not None else clauses(tokens)
    return any(tokens[j].text.lower() in NEGATORS and clause_of[j] == clause_of[index] for j in range(index))


def denies(analysis: Analysis, kind: str, is_linking: Callable[[str], bool],
           is_desire: Callable[[str], bool], request_verb: int | None = None,
           is_need_state: Callable[[str], bool] = lambda _: True, since: int = 0) -> bool:
    """Whether the remark, of form ``kind``, denies its own need (see the module docstring).

    A feeling is denied only when one of its negated heads is a state of need
    (``is_need_state``: "I'm not hungry"); negating another state says the
    opposite of it, which may be the need itself ("I can't get warm") or
    nothing about one ("I'm not fussy").
    """
    tokens = analysis.tokens
    if is_refusal(tokens, since):
        return True
    if kind not in DENIABLE:
        return False
    found = [i for i in heads(tokens, kind, is_linking, is_desire, request_verb) if i >= since]
    if not found:
        return False
    clause_of = clauses(tokens)
    if not all(in_negation_scope(tokens, i, clause_of) for i in found):
        return False
    return kind != "feeling" or any(is_need_state(tokens[i].text.lower()) for i in found)
