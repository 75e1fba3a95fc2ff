"""The end-to-end path shared by ``htask say``, ``htask chat`` and the benches: remark -> decision -> reply -> robot.

One :class:`Assistant` holds what stays fixed for a session - the scene, the
open store, the recipes, the policy and its calibration, the robot settings -
and answers remarks with :class:`RemarkOutcome` values.  ``say`` makes one turn;
``chat`` drives :class:`htask.agent.conversation.Conversation` with the
assistant as its agent; both go through one dispatch
(:func:`htask.agent.dispatch.respond`) and one run path (:meth:`Assistant.perform`).

Robots: ``none`` stops after the decision; ``sim`` runs the chosen skill on
the PyBullet Baxter in DIRECT mode (``gui`` opens a window, ``record`` writes
a GIF), through :mod:`htask.robot.sim_run`; ``fake`` runs it on the scripted
fake team (no physics; library and tests only).  ``runner`` replaces the
robot run altogether (a test or a bench that simulates each skill once):
it is called as ``runner(tree, forest, scene, robots, seed, gui, record)``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.core.errors import UsageError

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.explain import Explanation
    from htask.ontology.pipeline import Understanding
    from htask.agent.decision import DecisionModel
    from htask.agent.dispatch import Response
    from htask.agent.policy import Decision, Thresholds
    from htask.ontology.store import SemanticMemory
    from htask.recipes.events import Event
    from htask.recipes.report import RunReport
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree

ROBOTS = ("sim", "none")
LIBRARY_ROBOTS = ROBOTS + ("fake",)


@dataclass
class Execution:
    """A finished run: its typed report (built from the events alone), and the events behind the stage display."""

    skill: str
    report: RunReport
    events: list[Event]
    robots: tuple[str, ...]

    @property
    def success(self) -> bool:
        return self.report.success

    def to_json(self) -> dict[str, Any]:
        """The ``htask run --json`` document of the run."""
        return self.report.to_json()


@dataclass
class DecidedRemark:
    """A request understood and decided, before anything moves."""

    understanding: Understanding
    decision: Decision
    feeling: str | None


@dataclass
class RemarkOutcome:
    """Everything one remark led to (``htask say``)."""

    decided: DecidedRemark
    reply: str
    execution: Execution | None = None
    outcome: str | None = None
    explanation: Explanation | None = None
    notes: list[str] = field(default_factory=list)
    response_kind: str = ""  # the dispatch's reply kind: accept, offer, question, decline, missing
    started: str | None = None  # the skill started (an accepted offer included)

    @property
    def decision(self) -> Decision:
        return self.decided.decision

    def to_json(self) -> dict[str, Any]:
        u = self.decided.understanding
        doc = u.to_json()
        doc["skill"] = self.started  # null unless the robot starts a skill
        doc["decision"] = self.decision.to_json()
        doc["reply"] = self.reply
        doc["reply_kind"] = self.response_kind
        doc["execution"] = None if self.execution is None else self.execution.to_json()
        doc["outcome_reply"] = self.outcome
        if self.explanation is not None:
            doc["explanation"] = self.explanation.to_json()
        return doc


COPULAS = frozenset({
    "am", "is", "are", "was", "were", "be", "been", "being", "'m", "'re", "'s",
    "feel", "feels", "felt", "feeling", "get", "gets", "got", "getting", "seem", "seems", "seemed",
    "look", "looks", "sound", "sounds", "become", "becomes", "became", "grow", "grows", "grew",
})
"""Verb forms that make the adjective after them describe a state ("I am thirsty", "it is cold")."""


def feeling_of(understanding: Understanding) -> str | None:
    """The state the person described - a predicative adjective, as said ("thirsty") - or None.

    Only an adjective that complements a copula counts (adverbs such as
    "really" may sit between), so "I am thirsty" and "It is cold outside" give
    a feeling to repeat back, while "I bought a new bicycle" does not make
    the robot say "You sound new".
    """
    tokens = understanding.analysis.tokens
    adjectives = {w.text for w in understanding.analysis.words if w.pos == "a"}
    for i, token in enumerate(tokens):
        if token.text not in adjectives or not token.tag.startswith("JJ"):
            continue
        j = i - 1
        while j >= 0 and tokens[j].tag.startswith("RB"):
            j -= 1
        if j >= 0 and tokens[j].text.lower() in COPULAS:
            return token.text.lower()
    return None


class Assistant:
    """Understands remarks and acts on them, for one scene, store, policy and robot setting."""

    def __init__(
        self,
        scene: Scene,
        memory: SemanticMemory,
        *,
        recipes: Mapping[str, SkillTree] | None = None,
        robot: str = "sim",
        robots: int = 2,
        gui: bool = False,
        record: Path | None = None,
        seed: int = 0,
        measure: str | None = None,
        thresholds: Thresholds | None = None,
        policy: str | None = None,
        model: DecisionModel | None = None,
        runner: Callable[..., Execution] | None = None,
    ) -> None:
        from htask.agent.decision import DEFAULT_POLICY, check_policy, load_model
        from htask.agent.policy import load_thresholds
        from htask.ontology.similarity import DEFAULT_MEASURE, Scorer
        from htask.recipes.loader import load_builtin_recipes

        if robot not in LIBRARY_ROBOTS:
            raise UsageError(f"unknown robot '{robot}'; choose one of {', '.join(ROBOTS)}")
        if robots not in (1, 2):
            raise UsageError(f"--robots must be 1 or 2, got {robots}")
        self.policy = policy or DEFAULT_POLICY
        check_policy(self.policy)
        self.scene = scene
        self.memory = memory
        self._recipes = dict(recipes if recipes is not None else load_builtin_recipes())
        self.robot = robot
        self.robots = robots
        self.gui = gui
        self.record = record
        self.seed = seed
        self.measure = measure or DEFAULT_MEASURE
        self.scorer = Scorer(memory, self.measure)  # kept: a chat scores the same items every turn
        self.thresholds = thresholds or load_thresholds(self.measure, memory.manifest)
        self.model = model if model is not None else load_model(self.measure, memory.manifest)
        self.runner = runner
        self.runs = 0

    @property
    def recipes(self) -> Mapping[str, SkillTree]:
        return self._recipes

    # -- understanding and deciding

    def consider(self, text: str) -> DecidedRemark:
        from htask.agent.decision import decide
        from htask.ontology.objects import skill_uses
        from htask.agent.choice import understand

        u = understand(text, self.scene, self.memory, scorer=self.scorer, uses=skill_uses(self._recipes))
        d = decide(u, self.scene, self._recipes, self.thresholds, self.model, self.policy)
        return DecidedRemark(u, d, feeling_of(u))

    def respond(self, c: DecidedRemark) -> Response:
        """The one dispatch (:func:`htask.agent.dispatch.respond`) for a considered remark."""
        from htask.agent.dispatch import respond

        return respond(c.decision, self._recipes, self.scene, c.feeling, c.understanding.choice.chosen_object)

    def decide_skill(self, skill: str) -> Decision:
        from htask.agent.policy import decide_skill

        return decide_skill(skill, self.scene, self._recipes)

    def lemmas(self, text: str) -> list[str]:
        """An answer's words and lemmas ("sandwiches" -> "sandwich"), for matching skill names."""
        from htask.agent.conversation import words_of
        from htask.ontology.analysis import analyze

        found = words_of(text)
        try:
            analysis = analyze(text)
        except Exception:  # noqa: BLE001 - an answer that cannot be analysed still has its words
            return found
        for word in analysis.words:
            found.extend([word.lemma, *word.terms])
        return list(dict.fromkeys(found))

    # -- acting: the one run path

    def perform(self, skill: str, feeling: str | None = None, obj: str | None = None) -> Execution | None:
        """Run ``skill`` on the configured robot (or ``runner``); None for ``--robot none``."""
        if self.robot == "none":
            return None
        tree = self._recipes[skill]
        forest = list(self._recipes.values())
        record = self.record
        if record is not None and self.runs:
            record = record.with_name(f"{record.stem}-{self.runs + 1}{record.suffix}")
        self.runs += 1
        if self.runner is not None:
            return self.runner(tree, forest, self.scene, self.robots, self.seed, self.gui, record)
        if self.robot == "fake":
            return _run_fake(tree, forest, self.robots)
        return run_in_sim(tree, forest, self.scene, self.robots, self.seed, self.gui, record)

    # -- one remark, end to end

    def say(self, text: str, *, explain: bool = False, accept_offers: bool = False) -> RemarkOutcome:
        """Consider ``text``, reply, and act when the reply starts a skill (an offer too, with ``accept_offers``)."""
        from htask.agent.dispatch import OFFERED, accepted
        from htask.recipes import replies

        c = self.consider(text)
        response = self.respond(c)
        obj = c.understanding.choice.chosen_object
        if response.kind == OFFERED and accept_offers and response.offered is not None:
            response = accepted(response.offered, self._recipes, c.feeling, obj)
        turn = RemarkOutcome(c, response.text, response_kind=response.kind)
        if response.start is not None:
            turn.started = response.start
            turn.execution = self.perform(response.start, c.feeling, obj)
            if turn.execution is not None:
                turn.outcome = replies.outcome_reply(self._recipes[response.start], turn.execution.success,
                                                     c.feeling, obj)
        turn.notes.extend(c.decision.notes)
        if explain:
            from htask.ontology.explain import explain as explain_paths

            turn.explanation = explain_paths(self.memory, c.understanding)
        return turn


# --------------------------------------------------------------------------- robots


def _run_fake(tree: SkillTree, forest: list[SkillTree], robots: int) -> Execution:
    from htask.recipes.spreading import Executor
    from htask.robot.fake import FakeTeam

    team = FakeTeam(robots)
    events: list[Event] = []
    result = Executor(forest, team, skill=tree.skill).run(events.append)
    return Execution(tree.skill, result.report, events, tuple(result.robots))


def run_in_sim(tree: SkillTree, forest: list[SkillTree], scene: Scene, robots: int, seed: int,
               gui: bool, record: Path | None, on_event: Callable[[Event], None] | None = None) -> Execution:
    """The PyBullet run behind ``--robot sim``: the one sim run path of every front end; ``on_event`` sees each
    executor event as it happens (the CLI narrates with it)."""
    from htask.robot.sim_run import run_skill_in_sim

    run = run_skill_in_sim(tree, forest, scene, robots=robots, seed=seed, gui=gui, record=record, on_event=on_event)
    return Execution(tree.skill, run.run_report, list(run.events), tuple(run.result.robots))
