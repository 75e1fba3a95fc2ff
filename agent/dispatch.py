"""One dispatch from a decision to what the robot says and does: every front end goes through :func:`respond`.

``htask say``, ``htask chat`` and the benches all turn a
:class:`~htask.agent.policy.Decision` into a :class:`Response` here, so an
outcome is worded, and acted on, the same way everywhere:

* **act** -> ``accept``: the recipe's accept sentence; ``start`` names the skill to run;
* **offer** -> ``offer``: one yes/no question ("You sound cold. Shall I make
  you a cup of tea?"); nothing starts unless the person accepts;
* **ask** -> ``question``: the open question naming the candidates (after a denial, "I'm not
  hungry", only what the robot can do: "All right. If you change your mind, I can make ...");
* **decline** -> ``decline``: not something the robot can do, and what it can;
* **missing** -> ``missing``: what is not on the table (and, when the
  remark named that skill, what the robot can do instead).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from htask.agent import replies as agent_replies
from htask.agent.policy import ACT, DECLINE, MISSING, OFFER, Decision, missing_instances
from htask.recipes import replies

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree

ACCEPT = "accept"
OFFERED = "offer"
QUESTION = "question"
DECLINED = "decline"
MISSING_REPLY = "missing"


@dataclass(frozen=True)
class Response:
    """What to say, and which skill to start now (only for ``accept``) or to offer."""

    kind: str  # ACCEPT, OFFERED, QUESTION, DECLINED or MISSING_REPLY
    text: str
    start: str | None = None  # the skill to run now
    offered: str | None = None  # the skill a yes would start
    candidates: tuple[str, ...] = ()


def possible_trees(recipes: Mapping[str, SkillTree], scene: Scene) -> list[SkillTree]:
    return [recipes[s] for s in sorted(recipes) if not missing_instances(recipes[s], scene)]


def respond(decision: Decision, recipes: Mapping[str, SkillTree], scene: Scene,
            feeling: str | None = None, obj: str | None = None) -> Response:
    """The reply to ``decision`` (see the module docstring)."""
    if decision.kind == ACT and decision.skill is not None:
        return Response(ACCEPT, replies.accept_reply(recipes[decision.skill], feeling, obj), start=decision.skill,
                        candidates=(decision.skill,))
    if decision.kind == OFFER and decision.proposed is not None:
        tree = recipes[decision.proposed]
        return Response(OFFERED, agent_replies.offer(tree, feeling, obj), offered=decision.proposed,
                        candidates=(decision.proposed,))
    possible = possible_trees(recipes, scene)
    if decision.kind == DECLINE:
        return Response(DECLINED, agent_replies.decline(possible), candidates=tuple(t.skill for t in possible))
    if decision.kind == MISSING and decision.proposed is not None:
        tree = recipes[decision.proposed]
        missing = missing_instances(tree, scene)
        text = replies.missing_reply(tree, missing)
        if decision.policy == "calibrated" and decision.proposed in {s for s, _ in decision.missing}:
            text = f"I have no {decision.proposed} here. {text} {agent_replies.can_do(possible)}"
        return Response(MISSING_REPLY, text)
    trees = [recipes[s] for s in decision.candidates if s in recipes]
    if (decision.evidence or {}).get("form", {}).get("denied"):
        # "No, thanks." / "I'm not hungry": the person said what they do not want; asking again would nag.
        return Response(QUESTION, agent_replies.after_denial(trees), candidates=tuple(t.skill for t in trees))
    return Response(QUESTION, agent_replies.question(trees, feeling), candidates=tuple(t.skill for t in trees))


def accepted(skill: str, recipes: Mapping[str, SkillTree], feeling: str | None = None,
             obj: str | None = None) -> Response:
    """The reply when the person said yes to an offer (or named the skill): accept and start."""
    return Response(ACCEPT, replies.accept_reply(recipes[skill], feeling, obj), start=skill, candidates=(skill,))
