"""The end-to-end path shared by ``htask say`` and ``htask chat``: remark -> decision -> reply -> robot.

One :class:`Assistant` holds what stays fixed for a session - the scene, the
open store, the recipes, the policy thresholds, the robot settings - and
answers remarks with :class:`Turn` values.  ``say`` makes one turn; ``chat``
drives :class:`htask.ontology.conversation.Conversation` with the assistant as
its agent, so both commands choose, refuse, reply and act identically.

Robots: ``none`` stops after the decision; ``sim`` runs the chosen skill on
the PyBullet Baxter in DIRECT mode (``gui`` opens a window, ``record`` writes
a GIF), through :mod:`htask.robot.sim_run`; ``fake`` runs it on the scripted
fake team (no physics; library and tests only).

Rendering lives here too, as functions returning lines, so that the text of
both commands is the same and golden files can pin it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.cli.options import check_choice
from htask.core.errors import UsageError

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.explain import Explanation
    from htask.ontology.pipeline import Understanding
    from htask.ontology.policy import Decision, Thresholds
    from htask.ontology.store import SemanticMemory
    from htask.recipes.events import Event
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree

ROBOTS = ("sim", "none")
LIBRARY_ROBOTS = ROBOTS + ("fake",)


@dataclass
class Execution:
    """A finished run: the ``htask run --json`` document, and the events behind the stage display."""

    skill: str
    report: dict[str, Any]
    events: list[Event]
    robots: tuple[str, ...]

    @property
    def success(self) -> bool:
        return bool(self.report.get("success"))

    def to_json(self) -> dict[str, Any]:
        return self.report


@dataclass
class Consideration:
    """A request understood and decided, before anything moves."""

    understanding: Understanding
    decision: Decision
    feeling: str | None


@dataclass
class Turn:
    """Everything one remark led to (``htask say``)."""

    consideration: Consideration
    reply: str
    execution: Execution | None = None
    outcome: str | None = None
    explanation: Explanation | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def decision(self) -> Decision:
        return self.consideration.decision

    def to_json(self) -> dict[str, Any]:
        u = self.consideration.understanding
        doc = u.to_json()
        doc["skill"] = self.decision.skill  # null unless the robot acts
        doc["decision"] = self.decision.to_json()
        doc["reply"] = self.reply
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
    """Understands remarks and acts on them, for one scene, store and robot setting."""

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
    ) -> None:
        from htask.ontology.policy import load_thresholds
        from htask.ontology.similarity import DEFAULT_MEASURE, Scorer
        from htask.recipes.loader import load_builtin_recipes

        if robot not in LIBRARY_ROBOTS:
            raise UsageError(f"unknown robot '{robot}'; choose one of {', '.join(ROBOTS)}")
        if robots not in (1, 2):
            raise UsageError(f"--robots must be 1 or 2, got {robots}")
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
        self.runs = 0

    @property
    def recipes(self) -> Mapping[str, SkillTree]:
        return self._recipes

    # -- understanding and deciding

    def consider(self, text: str) -> Consideration:
        from htask.ontology.objects import skill_uses
        from htask.ontology.pipeline import understand
        from htask.ontology.policy import decide

        u = understand(text, self.scene, self.memory, scorer=self.scorer, uses=skill_uses(self._recipes))
        return Consideration(u, decide(u, self.scene, self._recipes, self.thresholds), feeling_of(u))

    def decide_skill(self, skill: str) -> Decision:
        from htask.ontology.policy import decide_skill

        return decide_skill(skill, self.scene, self._recipes)

    def lemmas(self, text: str) -> list[str]:
        """An answer's words and lemmas ("sandwiches" -> "sandwich"), for matching skill names."""
        from htask.ontology.analysis import analyze
        from htask.ontology.conversation import words_of

        found = words_of(text)
        try:
            analysis = analyze(text)
        except Exception:  # noqa: BLE001 - an answer that cannot be analysed still has its words
            return found
        for word in analysis.words:
            found.extend([word.lemma, *word.terms])
        return list(dict.fromkeys(found))

    # -- acting

    def perform(self, skill: str, feeling: str | None = None, obj: str | None = None) -> Execution | None:
        """Run ``skill`` on the configured robot; None for ``--robot none``."""
        if self.robot == "none":
            return None
        tree = self._recipes[skill]
        forest = list(self._recipes.values())
        record = self.record
        if record is not None and self.runs:
            record = record.with_name(f"{record.stem}-{self.runs + 1}{record.suffix}")
        self.runs += 1
        if self.robot == "fake":
            return _run_fake(tree, forest, self.robots)
        return _run_sim(tree, forest, self.scene, self.robots, self.seed, self.gui, record)

    # -- one remark, end to end

    def say(self, text: str, *, explain: bool = False) -> Turn:
        from htask.ontology import policy
        from htask.recipes import replies

        c = self.consider(text)
        d = c.decision
        obj = c.understanding.choice.chosen_object
        if d.kind == policy.ACT and d.skill is not None:
            tree = self._recipes[d.skill]
            turn = Turn(c, replies.accept_reply(tree, c.feeling, obj))
            turn.execution = self.perform(d.skill, c.feeling, obj)
            if turn.execution is not None:
                turn.outcome = replies.outcome_reply(tree, turn.execution.success, c.feeling, obj)
        elif d.kind == policy.MISSING and d.proposed is not None:
            turn = Turn(c, replies.missing_reply(self._recipes[d.proposed], d.missing))
        else:
            trees = [self._recipes[s] for s in d.candidates if s in self._recipes]
            turn = Turn(c, replies.question(trees, c.feeling))
        turn.notes.extend(d.notes)
        if explain:
            from htask.ontology.explain import explain as explain_paths

            turn.explanation = explain_paths(self.memory, c.understanding)
        return turn


# --------------------------------------------------------------------------- robots


def _run_fake(tree: SkillTree, forest: list[SkillTree], robots: int) -> Execution:
    from htask.recipes.report import build_run_report
    from htask.recipes.spreading import Executor
    from htask.robot.fake import FakeTeam

    team = FakeTeam(robots)
    events: list[Event] = []
    result = Executor(forest, team, skill=tree.skill).run(events.append)
    return Execution(tree.skill, build_run_report(result), events, tuple(result.robots))


def _run_sim(tree: SkillTree, forest: list[SkillTree], scene: Scene, robots: int, seed: int,
             gui: bool, record: Path | None) -> Execution:
    from htask.robot.sim_run import run_skill_in_sim

    run = run_skill_in_sim(tree, forest, scene, robots=robots, seed=seed, gui=gui, record=record)
    return Execution(tree.skill, run.report, list(run.events), tuple(run.result.robots))


# --------------------------------------------------------------------------- rendering


def score_table_lines(understanding: Understanding) -> list[str]:
    """The scene's items against the content words, in the paper's Table 1 layout."""
    from htask.cli.commands.language import format_table
    from htask.ontology.similarity import ScoreRow, ScoreTable, best_item

    rows: dict[str, dict[str, float | None]] = {}
    for pair in understanding.pairs:
        rows.setdefault(pair.word, {})[pair.item] = pair.score
    table = ScoreTable(
        understanding.measure,
        understanding.items,
        tuple(
            ScoreRow(word, scores, best_item(scores), unknown=all(v is None for v in scores.values()))
            for word, scores in rows.items()
        ),
    )
    return format_table(table, rich=False)


def understanding_lines(turn: Turn) -> list[str]:
    """Content words, score table, chosen object and skill with the paper's percentages, decision."""
    c = turn.consideration
    u, d = c.understanding, c.decision
    words = ", ".join(
        f"{w.text} ({w.lemma}, {w.pos})" + (f" -> {u.terms[w.lemma]}" if u.terms.get(w.lemma, w.lemma) != w.lemma else "")
        for w in u.analysis.words
    )
    lines = [f"Heard: {u.analysis.text}", f"Content words: {words or 'none'}"]
    if u.unknown_words:
        lines.append(f"Not in the semantic memory: {', '.join(u.unknown_words)}")
    lines.append("")
    lines.extend(score_table_lines(u))
    lines.append("")
    percentages = u.percentages()
    for word, row in percentages.items():
        if row and any(v > 0 for v in row.values()):
            ranked = sorted(row.items(), key=lambda kv: (-kv[1], kv[0]))
            lines.append(f"  {word}: " + ", ".join(f"{item.capitalize()} {pct:.2f}%" for item, pct in ranked))
    ch = u.choice
    if ch.chosen_object is not None:
        lines.append(f"Chosen object: {ch.chosen_object.capitalize()} ({100 * ch.confidence:.2f}% of '{ch.word}', "
                     f"score {ch.score:.4f}) -> skill {ch.skill}")
        if ch.skipped:
            lines.append(f"  skipped (used by no skill): {', '.join(ch.skipped)}")
    else:
        lines.append(f"Chosen object: none ({ch.reason})")
    scores = ", ".join(f"{s} {v:.4f}" for s, v in sorted(d.skill_scores.items(), key=lambda kv: (-kv[1], kv[0])))
    if scores:
        lines.append(f"Best score per skill: {scores}" + (f" (runner-up ratio {d.ratio:.2f})" if d.ratio is not None else ""))
    if d.lift is not None and d.min_lift is not None:
        lines.append(f"Lift of {d.proposed}: {d.lift:.2f} times chance (acts from {d.min_lift:.2f})")
    if d.skill is not None:
        lines.append(f"Decision: act - skill {d.skill}")
    else:
        lines.append(f"Decision: {d.kind.replace('_', ' ')} - {d.reason}")
    lines.extend(f"  note: {n}" for n in turn.notes)
    return lines


def execution_lines(turn: Turn, tree: SkillTree | None) -> list[str]:
    """Fig. 5's stage-by-stage states and the execution summary."""
    from htask.recipes.report import render_summary
    from htask.recipes.stages import node_rows, render_stages, stages_from_events

    ex = turn.execution
    if ex is None or tree is None:
        return []
    rows = node_rows(tree)
    stages = stages_from_events(ex.events, rows, ex.robots)
    lines = [f"Skill {tree.skill}: {tree.name} - robots {', '.join(ex.robots)}", ""]
    lines.extend(render_stages(stages, rows, ex.robots).splitlines())
    lines.extend(render_summary(ex.report).splitlines())
    if "moved_objects" in ex.report:  # the simulator's own account of the world
        moved = ", ".join(ex.report["moved_objects"]) or "none"
        lines.append(f"Moved objects: {moved}; joint limit violations: {ex.report.get('limit_violations', 0)}")
    return lines


def turn_lines(turn: Turn, recipes: Mapping[str, SkillTree]) -> list[str]:
    """The whole text of ``htask say``."""
    lines = understanding_lines(turn)
    if turn.explanation is not None:
        lines.append("")
        lines.extend(turn.explanation.render())
    lines.append("")
    lines.append(f"Robot: {turn.reply}")
    skill = turn.decision.skill
    if turn.execution is not None:
        lines.append("")
        lines.extend(execution_lines(turn, recipes.get(skill) if skill else None))
        if turn.outcome:
            lines.append("")
            lines.append(f"Robot: {turn.outcome}")
    return lines


# --------------------------------------------------------------------------- `htask say`


def weak_memory_hint(turn: Turn, store_kind: str) -> str | None:
    """A note when the robot asks for want of evidence and the store has no ConceptNet to give it more.

    WordNet alone ties everyday needs ("hungry") to the table's objects
    only weakly (docs/similarity-eval.md); ConceptNet's common sense is what
    the paper's memory had.
    """
    from htask.ontology.policy import ASK_LOW

    decision = turn.decision
    if decision is None or decision.kind != ASK_LOW or "conceptnet" in store_kind:
        return None
    return ("note: this semantic memory is WordNet only, which ties everyday needs to objects weakly; "
            "ConceptNet knows more (htask ontology fetch-conceptnet, then htask ontology build --conceptnet FILE)")


def run_say(
    text: str,
    *,
    scene: str | None = None,
    robot: str = "sim",
    robots: int = 2,
    gui: bool = False,
    record: Path | None = None,
    seed: int = 0,
    explain: bool = False,
    measure: str | None = None,
    store: str | None = None,
    as_json: bool = False,
) -> Turn:
    """The whole of ``htask say``: understand, decide, reply, act, and print; raises TaskFailed if the run fails."""
    from htask.cli.commands.language import open_store
    from htask.cli.output import emit_json, note, stdout
    from htask.core.errors import TaskFailed
    from htask.ontology.analysis import clean_utterance
    from htask.recipes.scene import resolve_scene

    check_choice("robot", robot, ROBOTS)
    if robot == "none" and (gui or record is not None):
        raise UsageError("--gui and --record need --robot sim")
    clean_utterance(text)  # a bad utterance fails before the store is opened
    the_scene = resolve_scene(scene)
    assistant = Assistant(the_scene, open_store(store), robot=robot, robots=robots, gui=gui, record=record,
                          seed=seed, measure=measure)
    if robot == "sim":
        note(f"the simulated Baxter ({'GUI' if gui else 'DIRECT'}) acts in scene {the_scene.name} if a skill is chosen")
    turn = assistant.say(text, explain=explain)
    hint = weak_memory_hint(turn, assistant.thresholds.store)
    if hint:
        note(hint)
    if record is not None and turn.execution is not None:
        note(f"wrote the run's animation to {record}")
    if as_json:
        emit_json(turn.to_json())
    else:
        for line in turn_lines(turn, assistant.recipes):
            stdout.print(line, markup=False, highlight=False)
    if turn.execution is not None and not turn.execution.success:
        raise TaskFailed(f"skill {turn.execution.skill} failed: {turn.execution.report.get('reason')}")
    return turn
