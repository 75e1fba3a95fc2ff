"""``htask say TEXT``: from a remark to a skill (and, with a robot, to the robot doing it).

The understanding itself is one library call, :func:`htask.ontology.pipeline.understand`;
this module only parses options and prints.  ``--robot none`` stops after the
choice.  ``--robot sim`` (the PyBullet Baxter) is wired in by the end-to-end
issue: the place is :func:`_act`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import typer

from htask.cli.output import emit_json
from htask.core.errors import UsageError

if TYPE_CHECKING:
    from htask.ontology.pipeline import Understanding

ROBOTS = ("none", "sim")


def _act(robot: str, understanding: "Understanding") -> None:
    """Hand the chosen skill to a robot.  Only ``none`` exists so far."""
    if robot == "sim":
        raise UsageError("--robot sim: the simulator path is not wired into `say` yet; use --robot none")


def _show(u: "Understanding") -> None:
    from htask.cli.output import stdout

    stdout.print(f"Heard: {u.analysis.text}", markup=False)
    words = ", ".join(
        f"{w.text} ({w.lemma}, {w.pos})" + (f" -> {u.terms[w.lemma]}" if u.terms.get(w.lemma, w.lemma) != w.lemma else "")
        for w in u.analysis.words
    )
    stdout.print(f"Content words: {words or 'none'}", markup=False)
    if u.unknown_words:
        stdout.print(f"Not in the semantic memory: {', '.join(u.unknown_words)}", markup=False)
    for word, row in u.percentages().items():
        if not row:
            continue
        ranked = sorted(row.items(), key=lambda kv: -kv[1])[:3]
        stdout.print(f"  {word}: " + ", ".join(f"{item.capitalize()} {pct:.2f}%" for item, pct in ranked), markup=False)
    c = u.choice
    if c.skill is None:
        stdout.print(f"No skill chosen: {c.reason}.", markup=False)
    else:
        stdout.print(f"[bold]Skill: {c.skill}[/bold] (object {c.chosen_object}, {100 * c.confidence:.2f}% of '{c.word}')")
        if c.skipped:
            stdout.print(f"  skipped (used by no skill): {', '.join(c.skipped)}", markup=False)


def say_command(
    text: str = typer.Argument(..., help="What the person said, e.g. \"I am thirsty\"."),
    robot: str = typer.Option("none", "--robot", help="none: stop after choosing the skill; sim: the simulated Baxter."),
    scene: str | None = typer.Option(None, "--scene", help="Scene file or built-in scene name (default table-1)."),
    measure: str = typer.Option("jaccard", "--measure", help="jaccard (default), weighted-jaccard or ppr."),
    store: str | None = typer.Option(None, "--store", help="Store directory or SPARQL endpoint URL."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Understand a remark: content words, their scores against the scene's objects, the skill chosen."""
    from htask.cli.commands.language import open_store
    from htask.ontology.analysis import clean_utterance
    from htask.ontology.pipeline import understand
    from htask.ontology.similarity import MEASURES
    from htask.recipes.scene import resolve_scene

    if robot not in ROBOTS:
        raise UsageError(f"unknown robot '{robot}'; choose one of {', '.join(ROBOTS)}")
    if measure not in MEASURES:
        raise UsageError(f"unknown measure '{measure}'; choose one of {', '.join(MEASURES)}")
    if robot == "sim":
        _act(robot, None)  # type: ignore[arg-type] - refuses before any work
    clean_utterance(text)  # a bad utterance fails before the store is opened
    the_scene = resolve_scene(scene)
    memory = open_store(store)
    u = understand(text, the_scene, memory, measure=measure)
    if as_json:
        emit_json(u.to_json())
    else:
        _show(u)
    _act(robot, u)


def register(app: typer.Typer) -> None:
    app.command("say")(say_command)
