"""``htask say TEXT``: from a remark to a skill (and, with a robot, to the robot doing it).

The understanding itself is one library call, :func:`htask.agent.choice.understand`;
the decision and the reply are :mod:`htask.agent` (one dispatch with ``htask chat``);
the whole end-to-end path - decision, reply, robot, stage display, explanation -
is :func:`htask.cli.interaction.run_say`; this module only parses options.
An offer ("Shall I make you a cup of tea?") is printed and nothing starts,
unless ``--yes`` accepts it.  ``--robot none`` stops after the decision; ``--robot sim``
(the default) has the PyBullet Baxter do the chosen skill in DIRECT mode.
"""

from __future__ import annotations

from pathlib import Path

import typer

from htask.cli.options import (check_display, check_measure, json_option, measure_option, policy_option,
                               recipes_option, robot_option, robots_option, scene_option, seed_option, store_option)


def say_command(
    text: str = typer.Argument(..., help="What the person said, e.g. \"I am thirsty\"."),
    robot: str = robot_option(),
    scene: str | None = scene_option(),
    measure: str = measure_option(),
    store: str | None = store_option(),
    as_json: bool = json_option(),
    robots: int = robots_option(),
    gui: bool = typer.Option(False, "--gui", help="Show the PyBullet window."),
    record: Path | None = typer.Option(None, "--record", help="Write an animated GIF of the run (fixed camera)."),
    seed: int = seed_option(),
    explain: bool = typer.Option(False, "--explain", help="Show the semantic paths linking the words to the chosen object."),
    policy: str = policy_option("calibrated (default: act, offer, ask, decline or missing, by the calibrated model), "
                                "paper (Algorithm 1 as published: always act on the best object) or lift."),
    yes: bool = typer.Option(False, "--yes", help="Accept an offer: start the skill the robot would offer."),
    recipes: list[Path] | None = recipes_option(),
    verbose: bool = typer.Option(False, "--verbose", "-v",
                                 help="Print the similarity table, the decision's evidence and every stage's node "
                                      "states (the paper's Fig. 5), not just the compact 80-column account."),
) -> None:
    """Understand a remark and act on it: content words, scores, the skill chosen, the reply, the robot's run."""
    from htask.cli.interaction import run_say

    from htask.agent.decision import check_policy

    check_measure(measure)  # the robot is checked by run_say, which the library calls too
    check_policy(policy)
    check_display(gui)
    if record is not None:
        from htask.core.writing import check_output_path

        check_output_path(record, "--record", (".gif",))  # before the run, not after it
    run_say(text, scene=scene, robot=robot, robots=robots, gui=gui, record=record, seed=seed, explain=explain,
            measure=measure, store=store, as_json=as_json, policy=policy, accept_offers=yes, recipe_dirs=recipes or [],
            verbose=verbose)


def register(app: typer.Typer) -> None:
    app.command("say")(say_command)
