"""Rendering and ``htask say``: the text both commands print, and the command's whole path.

The decision and dialogue layer - :class:`Assistant`, its turns and the robot
runs - lives in :mod:`htask.agent.assistant`; this module only renders
(functions returning lines, so golden files can pin the text) and runs
``htask say`` from parsed options.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from htask.agent.assistant import LIBRARY_ROBOTS, ROBOTS, Assistant, Consideration, Execution, Turn, feeling_of
from htask.cli.options import check_choice
from htask.core.errors import UsageError

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.recipes.tree import SkillTree

__all__ = ["Assistant", "Consideration", "Execution", "LIBRARY_ROBOTS", "ROBOTS", "Turn", "feeling_of",
           "run_say", "turn_lines", "understanding_lines"]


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
    if d.probability is not None:
        ev = d.evidence or {}
        form = (ev.get("form") or {}).get("kind")
        lines.append(f"Calibrated P(the person wants {d.proposed}) = {d.probability:.2f} "
                     f"(form: {form}; named: {', '.join(ev.get('named', [])) or 'nothing'})")
    if d.skill is not None:
        lines.append(f"Decision: act - skill {d.skill} ({d.policy} policy)")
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
    skill = turn.started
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
    from htask.agent.policy import ASK_LOW, OFFER

    decision = turn.decision
    if decision is None or decision.kind not in (ASK_LOW, OFFER) or "conceptnet" in store_kind:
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
    policy: str | None = None,
    accept_offers: bool = False,
    runner: Callable[..., Execution] | None = None,
    recipe_dirs: Sequence[Path] = (),
) -> Turn:
    """The whole of ``htask say``: understand, decide, reply, act, and print; raises TaskFailed if the run fails.

    Skills and scenes come from ``recipe_dirs``, ``$HTASK_RECIPES`` and the user's
    config folder before the built-in ones (:mod:`htask.recipes.library`).
    """
    from htask.cli.commands.language import open_store
    from htask.cli.output import emit_json, note, stdout
    from htask.core.errors import TaskFailed
    from htask.ontology.analysis import clean_utterance
    from htask.recipes.library import load_library

    check_choice("robot", robot, ROBOTS)
    if robot == "none" and (gui or record is not None):
        raise UsageError("--gui and --record need --robot sim")
    clean_utterance(text)  # a bad utterance fails before the store is opened
    library = load_library(recipe_dirs, notify=note)
    the_scene = library.resolve_scene(scene)
    assistant = Assistant(the_scene, open_store(store), recipes=library.recipes, robot=robot, robots=robots, gui=gui,
                          record=record, seed=seed, measure=measure, policy=policy, runner=runner)
    if robot == "sim":
        note(f"the simulated Baxter ({'GUI' if gui else 'DIRECT'}) acts in scene {the_scene.name} if a skill is chosen")
    turn = assistant.say(text, explain=explain, accept_offers=accept_offers)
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
