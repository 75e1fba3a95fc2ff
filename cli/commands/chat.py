"""``htask chat``: a terminal conversation with the robot, one line at a time.

Lines come from standard input, so a conversation can be piped in
(``printf 'I need something\\ntea, please\\n' | htask chat --robot none``).
The prompt goes to stderr and the robot's replies to stdout; end of input
ends the session.  The dialogue itself is
:class:`htask.ontology.conversation.Conversation`; understanding and acting
are :class:`htask.cli.interaction.Assistant`, the same as ``htask say``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from htask.cli.output import emit_json
from htask.core.errors import UsageError
from htask.ontology.similarity import DEFAULT_MEASURE, MEASURE_HELP

PROMPT = "you> "
ROBOT = "robot> "


def chat_command(
    scene: str | None = typer.Option(None, "--scene", help="Scene file or built-in scene name (default table-1)."),
    robot: str = typer.Option("sim", "--robot", help="sim: the simulated Baxter (DIRECT mode); none: no robot."),
    robots: int = typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2."),
    confirm: bool = typer.Option(False, "--confirm", help="Ask before starting a skill."),
    seed: int = typer.Option(0, "--seed", help="Seed of the simulated perception noise."),
    measure: str = typer.Option(DEFAULT_MEASURE, "--measure", help=MEASURE_HELP),
    store: str | None = typer.Option(None, "--store", help="Store directory or SPARQL endpoint URL."),
    as_json: bool = typer.Option(False, "--json", help="At the end, print the whole conversation as one JSON document."),
) -> None:
    """Talk to the robot: requests, its questions and your answers, several requests per session."""
    from htask.cli.commands.language import open_store
    from htask.cli.interaction import ROBOTS, Assistant
    from htask.cli.output import stderr, stdout
    from htask.ontology.conversation import Conversation
    from htask.ontology.similarity import MEASURES
    from htask.recipes.report import render_summary
    from htask.recipes.scene import resolve_scene

    if robot not in ROBOTS:
        raise UsageError(f"unknown robot '{robot}'; choose one of {', '.join(ROBOTS)}")
    if measure not in MEASURES:
        raise UsageError(f"unknown measure '{measure}'; choose one of {', '.join(MEASURES)}")
    the_scene = resolve_scene(scene)
    assistant = Assistant(the_scene, open_store(store), robot=robot, robots=robots, seed=seed, measure=measure)
    talk = Conversation(assistant, confirm=confirm)
    interactive = sys.stdin.isatty()
    if interactive and not as_json:
        stderr.print("Say something to the robot (Ctrl-D to end).", markup=False)
    while not talk.finished:
        if not as_json:
            stderr.print(PROMPT, end="", markup=False)
        line = sys.stdin.readline()
        if not line:
            if not as_json:
                stderr.print("", markup=False)
            break
        for reply in talk.hear(line):
            if as_json:
                continue
            stdout.print(ROBOT + reply.text, markup=False)
            execution = reply.data.get("execution")
            if execution is not None:
                for text in render_summary(execution).splitlines():
                    stdout.print("       " + text, markup=False)
    if as_json:
        emit_json({"scene": the_scene.name, "robot": robot, "confirm": confirm, "turns": talk.history})


def register(app: typer.Typer) -> None:
    app.command("chat")(chat_command)
