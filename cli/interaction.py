"""Rendering and ``htask say``: the text both commands print, and the command's whole path.

The decision and dialogue layer - :class:`Assistant`, its turns and the robot
runs - lives in :mod:`htask.agent.assistant`; this module only renders
(functions returning lines, so golden files can pin the text) and runs
``htask say`` from parsed options.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from htask.agent.assistant import LIBRARY_ROBOTS, ROBOTS, Assistant, DecidedRemark, Execution, RemarkOutcome, feeling_of
from htask.cli.options import check_choice
from htask.core.errors import UsageError

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.recipes.report import RunReport
    from htask.recipes.scene import Scene
    from htask.recipes.tree import SkillTree

__all__ = ["Assistant", "DecidedRemark", "Execution", "LIBRARY_ROBOTS", "ROBOTS", "RemarkOutcome", "feeling_of",
           "compact_turn_lines", "run_say", "turn_lines", "understanding_lines"]

COLUMNS = 80
"""The width the default ``say`` output fits: a terminal's classic width, and a review diff's."""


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


def understanding_lines(turn: RemarkOutcome) -> list[str]:
    """Content words, score table, chosen object and skill with the paper's percentages, decision."""
    c = turn.decided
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
    return lines + decision_lines(turn)


def decision_lines(turn: RemarkOutcome) -> list[str]:
    """The decision, and the notes that come with it (both the compact and the full text end with these)."""
    d = turn.decision
    line = (f"Decision: act - skill {d.skill} ({d.policy} policy)" if d.skill is not None
            else f"Decision: {d.kind.replace('_', ' ')} - {d.reason}")
    return [line] + [f"  note: {n}" for n in turn.notes]


def execution_lines(turn: RemarkOutcome, tree: SkillTree | None) -> list[str]:
    """Fig. 5's stage-by-stage states and the execution summary."""
    from htask.recipes.report import render_summary
    from htask.recipes.stages import node_rows, render_stages, stages_from_events

    ex = turn.execution
    if ex is None or tree is None:
        return []
    report = ex.report
    rows = node_rows(tree)
    stages = stages_from_events(ex.events, rows, report.robots)
    lines = [f"Skill {tree.skill}: {tree.name} - robots {', '.join(report.robots)}", ""]
    lines.extend(render_stages(stages, rows, report.robots).splitlines())
    lines.extend(render_summary(report).splitlines())
    lines.extend(world_lines(report))
    return lines


def world_lines(report: RunReport) -> list[str]:
    """What the simulator saw move, and its limit checks; nothing for a run without a world (the fake team)."""
    from htask.recipes.report import render_world_account

    return [] if report.account is None else [render_world_account(report.account)]


def turn_lines(turn: RemarkOutcome, recipes: Mapping[str, SkillTree]) -> list[str]:
    """The whole text of ``htask say --verbose``."""
    skill = turn.started
    return _account(turn, understanding_lines(turn), execution_lines(turn, recipes.get(skill) if skill else None))


def _account(turn: RemarkOutcome, understood: list[str], run: list[str]) -> list[str]:
    """A turn's text in its order: what was understood, the explanation, the reply, the run, the outcome."""
    lines = list(understood)
    if turn.explanation is not None:
        lines.append("")
        lines.extend(turn.explanation.render())
    lines.append("")
    lines.append(f"Robot: {turn.reply}")
    if turn.execution is not None:
        lines.append("")
        lines.extend(run)
        if turn.outcome:
            lines.append("")
            lines.append(f"Robot: {turn.outcome}")
    return lines


def _fit(line: str, width: int = COLUMNS) -> list[str]:
    """``line`` wrapped to ``width`` columns, continuation lines indented under its first word."""
    if len(line) <= width:
        return [line]
    indent = " " * (len(line) - len(line.lstrip()) + 2)
    return textwrap.wrap(line, width, subsequent_indent=indent, break_on_hyphens=False) or [line]


def compact_understanding_lines(turn: RemarkOutcome) -> list[str]:
    """The few lines a person reads first: what was heard, the best match, the decision."""
    c = turn.decided
    u, d = c.understanding, c.decision
    words = ", ".join(f"{w.lemma} ({w.pos})" for w in u.analysis.words) or "none"
    lines = [f"Heard: {u.analysis.text}", f"Content words: {words}"]
    if u.unknown_words:
        lines.append(f"Not in the semantic memory: {', '.join(u.unknown_words)}")
    ch = u.choice
    if ch.chosen_object is not None:
        from htask.ontology.pipeline import CONTEXT_WORD

        source = "the remark" if ch.word == CONTEXT_WORD else f"'{ch.word}'"
        evidence = [f"{100 * ch.confidence:.1f}% of {source}"]
        if d.lift is not None:
            evidence.append(f"{d.lift:.1f}x chance")
        if d.probability is not None:
            evidence.append(f"P {d.probability:.2f}")
        lines.append(f"Best match: {ch.chosen_object.capitalize()} -> skill {ch.skill} ({', '.join(evidence)})")
    else:
        lines.append(f"Best match: none ({ch.reason})")
    return lines + decision_lines(turn)


def compact_execution_lines(turn: RemarkOutcome) -> list[str]:
    """One line per action and the outcome, without the stage tables (``--verbose`` has them)."""
    from htask.recipes.report import render_summary

    ex = turn.execution
    if ex is None:
        return []
    report = ex.report
    summary = render_summary(report).splitlines()
    return summary[1:] + summary[:1] + world_lines(report)


def compact_turn_lines(turn: RemarkOutcome) -> list[str]:
    """The default text of ``htask say``: every line within :data:`COLUMNS` columns."""
    run = []
    if turn.execution is not None:
        run = [f"Skill {turn.execution.skill} - robots {', '.join(turn.execution.robots)}:"] + compact_execution_lines(turn)
    return [fitted for line in _account(turn, compact_understanding_lines(turn), run) for fitted in _fit(line)]


# --------------------------------------------------------------------------- `htask say`


def weak_memory_hint(turn: RemarkOutcome, store_kind: str) -> str | None:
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


def narrated_sim(tree: SkillTree, forest: list[SkillTree], scene: Scene, robots: int, seed: int, gui: bool,
                 record: Path | None) -> Execution:
    """The PyBullet run of ``htask say``, saying on stderr what the arms are doing while it lasts."""
    from htask.agent.assistant import run_in_sim
    from htask.cli.progress import narrated_run

    with narrated_run(tree, f"{tree.skill} on {scene.name}") as narrate:
        return run_in_sim(tree, forest, scene, robots, seed, gui, record, on_event=narrate)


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
    verbose: bool = False,
) -> RemarkOutcome:
    """The whole of ``htask say``: understand, decide, reply, act, and print; raises TaskFailed if the run fails.

    The text is :func:`compact_turn_lines` (80 columns); ``verbose`` prints
    :func:`turn_lines` instead: the score table, the evidence and every stage.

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
    if runner is None and robot == "sim" and not as_json:
        runner = narrated_sim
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
        lines = turn_lines(turn, assistant.recipes) if verbose else compact_turn_lines(turn)
        for line in lines:
            stdout.print(line, markup=False, highlight=False)
    if turn.execution is not None and not turn.execution.success:
        raise TaskFailed(f"skill {turn.execution.skill} failed: {turn.execution.report.reason}")
    return turn
