"""A conversation about what the person wants: requests, clarifying questions, confirmations.

The paper's robot hears one remark and acts.  This state machine holds a
dialogue on the same pipeline:

* **idle** - a line is a request: the agent understands it, the policy
  decides, and the one dispatch (:func:`htask.agent.dispatch.respond`) words
  it.  Acting is immediate, or (with ``confirm``) offered first; an *offer*
  (one likely skill) waits for yes, no or "something else"; a vague request
  leads to a question naming the candidate skills; a request for an action
  no skill does is declined; a skill whose objects are missing is refused
  with the reason.
* **asking** - a line answers the question.  It may name a candidate skill
  ("tea, please", "the sandwich": its id, a word of its name, or one of its
  object categories, compared through the analysis lemmas) - or another skill,
  which is then checked like any choice, so a skill whose objects are missing
  is refused with the reason - say yes (when one skill was offered) or no
  ("no, never mind"), or be a new request altogether.
* **confirming** - yes starts the skill, no drops it, "something else" asks
  which of the other skills; anything else is taken as a new request.

Nothing here prints or knows about robots: the :class:`Agent` understands
and acts, and every answer comes back as :class:`Reply` values for the front
end (``htask chat``) to show.  Several requests follow one another in one
session; the state returns to idle after each.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from htask.agent import dispatch
from htask.agent import replies as agent_replies
from htask.recipes import replies

if TYPE_CHECKING:  # pragma: no cover
    from htask.agent.policy import Decision
    from htask.recipes.tree import SkillTree

IDLE = "idle"
ASKING = "asking"
CONFIRMING = "confirming"

YES_WORDS = frozenset({"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "please", "certainly", "absolutely",
                       "right", "correct", "go"})
NO_WORDS = frozenset({"no", "nope", "nah", "not", "never", "cancel", "stop", "don't", "dont", "nothing", "n't"})
NO_PHRASES = ("never mind", "nevermind", "forget it", "no thanks", "no thank you")
QUIT_WORDS = frozenset({"bye", "goodbye", "quit", "exit"})
ELSE_PHRASES = ("something else", "anything else", "something different", "another thing", "the other",
                "other one", "else")

_WORD = re.compile(r"[^\W\d_]+(?:'[^\W\d_]+)?")


class Agent(Protocol):
    """What the conversation needs from the rest of htask."""

    @property
    def recipes(self) -> Mapping[str, SkillTree]: ...

    def consider(self, text: str) -> Any:
        """Understand a request; the result has ``.decision`` and ``.feeling``."""
        ...

    def respond(self, decided: Any) -> dispatch.Response:
        """The one dispatch's reply to a considered request."""
        ...

    def decide_skill(self, skill: str) -> Decision:
        """The decision when the person named ``skill`` (checks the objects are there)."""
        ...

    def perform(self, skill: str, feeling: str | None, obj: str | None) -> Any:
        """Run the skill; the result has ``.success`` and ``.to_json()``."""
        ...

    def lemmas(self, text: str) -> list[str]:
        """The words of an answer, lower-cased, with the analysis' lemmas added."""
        ...


@dataclass
class Reply:
    """One thing the robot says (``kind``: accept, question, confirm, done, failed, missing, cancel, info)."""

    text: str
    kind: str
    skill: str | None = None
    data: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"kind": self.kind, "text": self.text, "skill": self.skill}
        doc.update(self.data)
        return doc


@dataclass
class Pending:
    """What an open question or offer is about."""

    candidates: tuple[str, ...]
    feeling: str | None
    obj: str | None
    utterance: str


def words_of(text: str) -> list[str]:
    return [w.lower() for w in _WORD.findall(text)]


def is_no(words: Sequence[str], text: str) -> bool:
    lowered = " ".join(words_of(text))
    return any(w in NO_WORDS for w in words) or any(p in lowered for p in NO_PHRASES)


def is_yes(words: Sequence[str]) -> bool:
    return any(w in YES_WORDS for w in words)


def is_else(text: str) -> bool:
    """"Something else", "the other one": the person wants another skill than the one offered."""
    lowered = " ".join(words_of(text))
    return any(p in lowered for p in ELSE_PHRASES)


def skill_vocabulary(tree: SkillTree) -> set[str]:
    """Words that name a skill in an answer: its id, the nouns of its name, its object categories."""
    names = {tree.skill.lower()}
    names.update(w for w in words_of(tree.name) if len(w) > 2 and w not in {"make", "the", "and"})
    names.update(c.lower() for c in tree.categories)
    return names


def match_skills(lemmas: Sequence[str], candidates: Sequence[str], recipes: Mapping[str, SkillTree]) -> list[str]:
    """The candidate skills an answer names (in candidate order)."""
    said = set(lemmas)
    return [s for s in candidates if s in recipes and skill_vocabulary(recipes[s]) & said]


class Conversation:
    """The dialogue state machine; feed it lines with :meth:`hear`."""

    def __init__(self, agent: Agent, *, confirm: bool = False) -> None:
        self.agent = agent
        self.confirm = confirm
        self.state = IDLE
        self.pending: Pending | None = None
        self.finished = False
        self.history: list[dict[str, Any]] = []

    # -- entry point

    def hear(self, line: str) -> list[Reply]:
        """The robot's replies to one line of the person's."""
        text = line.strip()
        if not text:
            return []
        words = words_of(text)
        if words and all(w in QUIT_WORDS for w in words):
            self.finished = True
            out = [Reply("Goodbye.", "info")]
        elif self.state == ASKING:
            out = self._answer(text, words)
        elif self.state == CONFIRMING:
            out = self._confirmation(text, words)
        else:
            out = self._request(text)
        self.history.append({"heard": text, "state": self.state, "replies": [r.to_json() for r in out]})
        return out

    # -- states

    def _request(self, text: str) -> list[Reply]:
        result = self.agent.consider(text)
        decision = result.decision
        feeling = getattr(result, "feeling", None)
        obj = getattr(getattr(result, "understanding", None), "choice", None)
        obj_name = getattr(obj, "chosen_object", None)
        info = {"decision": decision.to_json()}
        response = self.agent.respond(result)
        if response.kind == dispatch.ACCEPT and response.start is not None:
            return self._start_or_offer(response.start, feeling, obj_name, text, info)
        if response.kind == dispatch.OFFERED and response.offered is not None:
            self.pending = Pending((response.offered,), feeling, obj_name, text)
            self.state = CONFIRMING
            return [Reply(response.text, "offer", response.offered, info)]
        if response.kind in (dispatch.MISSING_REPLY, dispatch.DECLINED):
            self._reset()
            return [Reply(response.text, response.kind, None, info)]
        candidates = tuple(response.candidates)
        self.pending = Pending(candidates, feeling, obj_name, text)
        self.state = ASKING
        return [Reply(response.text, "question", None, {**info, "candidates": list(candidates)})]

    def _answer(self, text: str, words: list[str]) -> list[Reply]:
        assert self.pending is not None
        pending = self.pending
        lemmas = self.agent.lemmas(text)
        named = match_skills(lemmas, pending.candidates, self.agent.recipes)
        if not named:
            # A skill that was not offered (its objects may be missing): say so rather than guess.
            named = match_skills(lemmas, sorted(self.agent.recipes), self.agent.recipes)
        if len(named) == 1:
            return self._chosen(named[0], pending)
        if is_no(words, text) and not named:
            self._reset()
            return [Reply(replies.cancelled_reply(), "cancel")]
        if not named and is_yes(words) and len(pending.candidates) == 1:
            return self._chosen(pending.candidates[0], pending)
        if len(named) > 1:
            trees = [self.agent.recipes[s] for s in named]
            self.pending = Pending(tuple(named), pending.feeling, pending.obj, pending.utterance)
            return [Reply(agent_replies.question(trees, pending.feeling), "question", None, {"candidates": named})]
        # Not an answer: the person said something new.
        self._reset()
        return self._request(text)

    def _confirmation(self, text: str, words: list[str]) -> list[Reply]:
        assert self.pending is not None
        pending = self.pending
        skill = pending.candidates[0]
        if is_else(text):
            others = tuple(s for s in sorted(self.agent.recipes) if s != skill
                           and not self.agent.decide_skill(s).missing)
            self.pending = Pending(others, pending.feeling, pending.obj, pending.utterance)
            self.state = ASKING if others else IDLE
            trees = [self.agent.recipes[s] for s in others]
            return [Reply(agent_replies.question(trees, pending.feeling), "question", None, {"candidates": list(others)})]
        if is_no(words, text):
            self._reset()
            return [Reply(replies.declined_reply(self.agent.recipes[skill]), "cancel", skill)]
        if is_yes(words):
            self._reset()
            return self._perform(skill, pending.feeling, pending.obj)
        self._reset()
        return self._request(text)

    # -- helpers

    def _chosen(self, skill: str, pending: Pending) -> list[Reply]:
        decision = self.agent.decide_skill(skill)
        info = {"decision": decision.to_json()}
        if decision.skill is None:
            self._reset()
            return [Reply(replies.missing_reply(self.agent.recipes[skill], decision.missing), "missing", None, info)]
        return self._start_or_offer(skill, pending.feeling, pending.obj, pending.utterance, info)

    def _start_or_offer(self, skill: str, feeling: str | None, obj: str | None, text: str,
                        info: dict[str, Any]) -> list[Reply]:
        tree = self.agent.recipes[skill]
        accept = replies.accept_reply(tree, feeling, obj)
        if self.confirm:
            self.pending = Pending((skill,), feeling, obj, text)
            self.state = CONFIRMING
            return [Reply(replies.confirm_question(tree, accept), "confirm", skill, info)]
        self._reset()
        return self._perform(skill, feeling, obj, info)

    def _perform(self, skill: str, feeling: str | None, obj: str | None,
                 info: dict[str, Any] | None = None) -> list[Reply]:
        tree = self.agent.recipes[skill]
        out = [Reply(replies.accept_reply(tree, feeling, obj), "accept", skill, dict(info or {}))]
        execution = self.agent.perform(skill, feeling, obj)
        if execution is not None:
            ok = bool(execution.success)
            out.append(Reply(replies.outcome_reply(tree, ok, feeling, obj), "done" if ok else "failed", skill,
                             {"execution": execution.to_json()}))
        return out

    def _reset(self) -> None:
        self.state = IDLE
        self.pending = None
