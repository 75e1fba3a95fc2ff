"""The sentences of the outcomes that recipes have no template for: offer, decline, missing by name, and the
answer to a denial.

Each is built from a recipe's own words (its name as a verb phrase, its
accept sentence), so a new skill gets all three by writing a recipe.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from htask.recipes import replies

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.tree import SkillTree


def _phrase(tree: SkillTree) -> str:
    return tree.name[:1].lower() + tree.name[1:]


def can_do(trees: Sequence[SkillTree]) -> str:
    """"I can make tea or make a sandwich." (every skill this table can serve)."""
    if not trees:
        return "I can't make anything with the things on this table."
    phrases = [_phrase(t) for t in trees]
    listed = phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + f" or {phrases[-1]}"
    return f"I can {listed}."


def offer(tree: SkillTree, feeling: str | None, obj: str | None) -> str:
    """The accept sentence as a yes/no question: "You sound cold. Shall I make you a cup of tea?"."""
    accept = replies.accept_reply(tree, feeling, obj)
    head, sep, tail = accept.rpartition("I'll ")
    if sep and tail.endswith("."):
        return f"{head}Shall I {tail[:-1]}?"
    return f"{accept[:-1] if accept.endswith('.') else accept}? Shall I {_phrase(tree)}?"


def alternatives(trees: Sequence[SkillTree]) -> str:
    """The skills' names as one verb phrase, each named once: "make a sandwich or tea".

    When every name starts with the same verb ("Make a sandwich", "Make tea"),
    the verb is said once; otherwise each name is said whole ("make tea or
    assemble a salad").
    """
    phrases = [_phrase(t) for t in trees]
    heads = {p.split(" ", 1)[0] for p in phrases}
    if len(phrases) > 1 and len(heads) == 1 and all(" " in p for p in phrases):
        verb = heads.pop()
        rests = [p.split(" ", 1)[1] for p in phrases]
        return f"{verb} {', '.join(rests[:-1])} or {rests[-1]}"
    return phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + f" or {phrases[-1]}"


def question(candidates: Sequence[SkillTree], feeling: str | None = None) -> str:
    """The open question: "I'm not sure what you would like. Should I make a sandwich or tea?".

    Each candidate is named once, in its recipe's words.  With one candidate or
    none, the recipes' own question (:func:`htask.recipes.replies.question`:
    the recipe's ``ask`` template, or what the robot can do).
    """
    if len(candidates) < 2:
        return replies.question(candidates, feeling)
    return f"I'm not sure what you would like. Should I {alternatives(candidates)}?"


def after_denial(candidates: Sequence[SkillTree]) -> str:
    """The reply to a remark that denies the need ("No, thanks.", "I'm not hungry"): accept it, and say what
    the robot can do should the person change their mind."""
    if not candidates:
        return "All right."
    return f"All right. If you change your mind, I can {alternatives(candidates)}."


def decline(possible: Sequence[SkillTree]) -> str:
    """The remark asks for an action no skill does: say so, and say what the robot can do."""
    return f"Sorry, that is not something I can do. {can_do(possible)}"


def missing_named(what: str, possible: Sequence[SkillTree]) -> str:
    """The remark names a skill (or its object) this table cannot serve: "I have no coffee here. I can ..."."""
    return f"I have no {what} here. {can_do(possible)}"
