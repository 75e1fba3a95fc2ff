"""What the robot says, built from the recipe's own reply templates.

Every sentence about a skill comes from its recipe (``replies:``), so a new
skill taught by a recipe file speaks without code changes.  The few sentences
that are about no single skill - the clarifying question naming several
candidates, the refusal when objects are missing - are composed here from the
recipes' human names.

Placeholders (the recipe registry lists them): ``{feeling}`` the feeling word
the person used, ``{skill}`` the skill id, ``{name}`` the skill's human name,
``{object}`` the object that decided the skill.  A template naming a value we
do not have falls back to ``accept`` rather than printing a hole.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.tree import SkillTree


def _fill(template: str, values: dict[str, str]) -> str | None:
    try:
        return template.format(**values)
    except (KeyError, IndexError, ValueError):
        return None


def _values(tree: SkillTree, feeling: str | None, obj: str | None) -> dict[str, str]:
    values = {"skill": tree.skill, "name": tree.name}
    if feeling:
        values["feeling"] = feeling
    if obj:
        values["object"] = obj
    return values


def accept_reply(tree: SkillTree, feeling: str | None = None, obj: str | None = None) -> str:
    """``accept_feeling`` when the person named a feeling and the recipe has it, else ``accept``.

    "You sound thirsty. I'll make you a cup of tea." repeats the hidden context
    back, so the person hears why the robot chose what it chose.
    """
    values = _values(tree, feeling, obj)
    if feeling and "accept_feeling" in tree.replies:
        text = _fill(tree.replies["accept_feeling"], values)
        if text is not None:
            return text
    text = _fill(tree.replies.get("accept", ""), values)
    return text if text else f"I'll {tree.name[:1].lower()}{tree.name[1:]}."


def outcome_reply(tree: SkillTree, success: bool, feeling: str | None = None, obj: str | None = None) -> str:
    """``done`` or ``failed`` after the run; a plain sentence when the recipe has neither."""
    name = "done" if success else "failed"
    template = tree.replies.get(name)
    if template:
        text = _fill(template, _values(tree, feeling, obj))
        if text is not None:
            return text
    lowered = tree.name[:1].lower() + tree.name[1:]
    return f"Done: {lowered}." if success else f"Sorry, I could not {lowered}."


def _phrase(tree: SkillTree) -> str:
    """The recipe's human name as a verb phrase inside a sentence ("make tea")."""
    return tree.name[:1].lower() + tree.name[1:]


def question(candidates: Sequence[SkillTree], feeling: str | None = None) -> str:
    """The clarifying question: names every candidate skill, or asks yes/no about one.

    With one candidate the recipe's ``ask`` template is used when it has one.
    With none, the robot says what it can do instead of guessing.
    """
    if not candidates:
        return "I'm not sure what you would like, and I can't do anything with the things on this table."
    if len(candidates) == 1:
        tree = candidates[0]
        if "ask" in tree.replies:
            text = _fill(tree.replies["ask"], _values(tree, feeling, None))
            if text is not None:
                return text
        return f"I'm not sure I understood. Would you like me to {_phrase(tree)}?"
    phrases = [f"{_phrase(t)} ({t.skill})" for t in candidates]
    listed = ", ".join(phrases[:-1]) + f" or {phrases[-1]}"
    return f"I'm not sure what you would like. Should I {listed}?"


def missing_reply(tree: SkillTree, missing: Sequence[tuple[str, str]]) -> str:
    """Why the robot will not start: the recipe instances with no object on the table.

    ``missing`` holds (instance, category) pairs.
    """
    wanted: dict[str, list[str]] = {}
    for instance, category in missing:
        wanted.setdefault(category, []).append(instance)
    # An instance is named only where its name says more than its category ("bread (for Bread1 and
    # Bread2)"); "mug (for Mug)" says the same word twice.
    things = [category if [i.lower() for i in instances] == [category.lower()]
              else f"{category} (for {' and '.join(instances)})" for category, instances in wanted.items()]
    listed = things[0] if len(things) == 1 else ", ".join(things[:-1]) + f" and {things[-1]}"
    return f"I would {_phrase(tree)}, but I can't see any {listed} on the table, so I won't start."


def cancelled_reply() -> str:
    return "All right, never mind."


def declined_reply(tree: SkillTree) -> str:
    return f"All right, I won't {_phrase(tree)}."


def confirm_question(tree: SkillTree, accept: str) -> str:
    """Asked before acting under ``--confirm``: the accept sentence turned into an offer."""
    return f"{accept} Shall I go ahead? (yes/no)"
