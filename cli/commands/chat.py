"""``htask chat``: a terminal conversation with the robot, one line at a time.

Lines come from standard input, so a conversation can be piped in
(``printf 'I need something\\ntea, please\\n' | htask chat --robot none``).
The prompt goes to stderr and the robot's replies to stdout; end of input
ends the session.  The dialogue itself is
:class:`htask.agent.conversation.Conversation`; understanding, deciding and acting
are :class:`htask.agent.assistant.Assistant`, the same as ``htask say``.
"""

from __future__ import annotations

import sys

import typer

from htask.cli.options import (check_choice, check_measure, json_option, measure_option, robots_option,
                               scene_option, seed_option, store_option)
from htask.cli.output import emit_json

PROMPT = "you> "
ROBOT = "robot> "


def chat_command(
    scene: str | None = scene_option(),
    robot: str = typer.Option("sim", "--robot", help="sim: the simulated Baxter (DIRECT mode); none: no robot."),
    robots: int = robots_option(),
    confirm: bool = typer.Option(False, "--confirm", help="Ask before starting a skill."),
    seed: int = seed_option(),
    measure: str = measure_option(),
    store: str | None = store_option(),
    as_json: bool = json_option("At the end, print the whole conversation as one JSON document."),
    policy: str = typer.Option("calibrated", "--policy", help="calibrated (default), paper or lift: as for htask say."),
) -> None:
    """Talk to the robot: requests, its questions and your answers, several requests per session."""
    from htask.cli.commands.language import open_store
    from htask.cli.interaction import ROBOTS, Assistant
    from htask.cli.output import stderr, stdout
    from htask.agent.conversation import Conversation
    from htask.recipes.report import render_summary
    from htask.recipes.scene import resolve_scene

    check_choice("robot", robot, ROBOTS)
    check_measure(measure)
    from htask.agent.decision import check_policy

    check_policy(policy)
    the_scene = resolve_scene(scene)
    assistant = Assistant(the_scene, open_store(store), robot=robot, robots=robots, seed=seed, measure=measure,
                          policy=policy)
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
