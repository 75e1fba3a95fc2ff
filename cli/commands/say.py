"""``htask say TEXT``: from a remark to a skill (and, with a robot, to the robot doing it).

The understanding itself is one library call, :func:`htask.ontology.pipeline.understand`;
the whole end-to-end path - policy, reply, robot, stage display, explanation -
is :func:`htask.cli.interaction.run_say`, shared with ``htask chat``; this module
only parses options.  ``--robot none`` stops after the decision; ``--robot sim``
(the default) has the PyBullet Baxter do the chosen skill in DIRECT mode.
"""

from __future__ import annotations

from pathlib import Path

import typer

from htask.core.errors import UsageError
from htask.ontology.similarity import DEFAULT_MEASURE, MEASURE_HELP

ROBOTS = ("none", "sim")


def say_command(
    text: str = typer.Argument(..., help="What the person said, e.g. \"I am thirsty\"."),
    robot: str = typer.Option("sim", "--robot", help="sim: the simulated Baxter does it (default); none: stop after choosing."),
    scene: str | None = typer.Option(None, "--scene", help="Scene file or built-in scene name (default table-1)."),
    measure: str = typer.Option(DEFAULT_MEASURE, "--measure", help=MEASURE_HELP),
    store: str | None = typer.Option(None, "--store", help="Store directory or SPARQL endpoint URL."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
    robots: int = typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2."),
    gui: bool = typer.Option(False, "--gui", help="Show the PyBullet window."),
    record: Path | None = typer.Option(None, "--record", help="Write an animated GIF of the run (fixed camera)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the simulated perception noise."),
    explain: bool = typer.Option(False, "--explain", help="Show the semantic paths linking the words to the chosen object."),
) -> None:
    """Understand a remark and act on it: content words, scores, the skill chosen, the reply, the robot's run."""
    from htask.cli.interaction import run_say
    from htask.ontology.similarity import MEASURES

    if robot not in ROBOTS:
        raise UsageError(f"unknown robot '{robot}'; choose one of {', '.join(ROBOTS)}")
    if measure not in MEASURES:
        raise UsageError(f"unknown measure '{measure}'; choose one of {', '.join(MEASURES)}")
    run_say(text, scene=scene, robot=robot, robots=robots, gui=gui, record=record, seed=seed, explain=explain,
            measure=measure, store=store, as_json=as_json)


def register(app: typer.Typer) -> None:
    app.command("say")(say_command)
