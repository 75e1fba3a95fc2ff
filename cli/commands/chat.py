"""``htask chat``: a terminal conversation with the robot, one line at a time.

Lines come from standard input, so a conversation can be piped in
(``printf 'I need something\\ntea, please\\n' | htask chat --robot none``).
The prompt goes to stderr and the robot's replies to stdout; end of input
ends the session.  A bad line (control characters, too long, undecodable) is
answered with one error line on stderr and the conversation goes on; lines
are read with a bound (:func:`htask.core.reading.read_user_line`).  With
``--json`` every turn is printed as it happens, one JSON document per line
(JSON Lines: a ``session`` line, then ``turn`` and ``error`` lines).  The prompt
is shown only on a terminal.  The dialogue itself is
:class:`htask.agent.conversation.Conversation`; understanding, deciding and acting
are :class:`htask.agent.assistant.Assistant`, the same as ``htask say``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from htask.cli.options import (check_choice, check_measure, json_option, measure_option, policy_option,
                               recipes_option, robot_option, robots_option, scene_option, seed_option, store_option)
from htask.cli.output import emit_json_line, error_line, note
from htask.core.errors import HtaskError, InvalidInput
from htask.core.reading import read_user_line

PROMPT = "you> "
ROBOT = "robot> "


def chat_command(
    scene: str | None = scene_option(),
    robot: str = robot_option(),
    robots: int = robots_option(),
    confirm: bool = typer.Option(False, "--confirm", help="Ask before starting a skill."),
    seed: int = seed_option(),
    measure: str = measure_option(),
    store: str | None = store_option(),
    as_json: bool = json_option("Print each turn as it happens, one JSON document per line (JSON Lines)."),
    policy: str = policy_option("calibrated (default), paper or lift: as for htask say."),
    recipes: list[Path] | None = recipes_option(),
) -> None:
    """Talk to the robot: requests, its questions and your answers, several requests per session."""
    from htask.cli.commands.language import open_store
    from htask.cli.interaction import ROBOTS, Assistant
    from htask.cli.output import stderr, stdout
    from htask.agent.conversation import Conversation
    from htask.recipes.report import render_summary, report_from_json
    from htask.recipes.library import load_library

    check_choice("robot", robot, ROBOTS)
    check_measure(measure)
    from htask.agent.decision import check_policy

    check_policy(policy)
    if sys.stdin is None:
        raise InvalidInput("standard input is closed: pipe the lines in, or run chat in a terminal")
    library = load_library(recipes or [], notify=note)
    the_scene = library.resolve_scene(scene)
    assistant = Assistant(the_scene, open_store(store), recipes=library.recipes, robot=robot, robots=robots, seed=seed,
                          measure=measure, policy=policy)
    talk = Conversation(assistant, confirm=confirm)
    interactive = sys.stdin.isatty()
    if interactive and not as_json:
        stderr.print("Say something to the robot (Ctrl-D to end).", markup=False)
    if as_json:
        emit_json_line({"kind": "session", "scene": the_scene.name, "robot": robot, "confirm": confirm})
    while not talk.finished:
        if interactive and not as_json:  # a prompt in a pipe would only garble the output
            stderr.print(PROMPT, end="", markup=False)
        try:
            line, problem = read_user_line(sys.stdin)
        except (OSError, ValueError) as exc:
            raise InvalidInput(f"cannot read standard input: {getattr(exc, 'strerror', None) or exc}") from None
        if line is None:
            if interactive and not as_json:
                stderr.print("", markup=False)
            break
        if problem is not None:
            error_line(problem)
            if not line:  # too long: skipped
                if as_json:
                    emit_json_line({"kind": "error", "heard": None, "error": problem})
                continue
        heard = len(talk.history)
        try:
            replies = talk.hear(line)
        except HtaskError as exc:  # one bad line is answered, and the conversation goes on
            error_line(str(exc))
            if as_json:
                emit_json_line({"kind": "error", "heard": line, "error": str(exc)})
            continue
        if as_json:
            if len(talk.history) > heard:
                extra = {"note": problem} if problem else {}
                emit_json_line({"kind": "turn", **talk.history[-1], **extra})
            continue
        for reply in replies:
            stdout.print(ROBOT + reply.text, markup=False)
            execution = reply.data.get("execution")
            if execution is not None:
                for text in render_summary(report_from_json(execution)).splitlines():
                    stdout.print("       " + text, markup=False)


def register(app: typer.Typer) -> None:
    app.command("chat")(chat_command)
