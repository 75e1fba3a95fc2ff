"""The command-line options several commands share, defined once.

``htask say``, ``chat``, ``score`` and the ``ontology`` commands take the same
``--store``, ``--measure``, ``--scene`` and ``--json``; defining each here
keeps their names, defaults, environment variable and help text the same
everywhere.  ``check_choice`` (from :mod:`htask.core.errors`) and
``check_measure`` (from :mod:`htask.ontology.similarity`, which the scorer
uses too) are re-exported so that a command checks a value before opening a
store, with the same one-line error as the library.  Each factory returns a fresh
``typer.Option`` (typer reads it as a parameter default).
"""

from __future__ import annotations

from typing import Any

import typer

from htask.core.errors import check_choice
from htask.ontology.similarity import DEFAULT_MEASURE, MEASURE_HELP, check_measure

__all__ = ["check_choice", "check_measure", "json_option", "measure_option", "robot_option", "robots_option",
           "check_display", "policy_option", "recipes_option", "scene_option", "seed_option", "store_option", "DEFAULT_MEASURE", "MEASURE_HELP", "STORE_HELP"]

STORE_HELP = "Store directory or SPARQL endpoint URL (default: $HTASK_STORE, else the user cache dir)."
SCENE_HELP = "Scene file or built-in scene name (default table-1)."
ROBOT_HELP = "sim: the simulated Baxter does it, in PyBullet DIRECT mode (default); none: stop after choosing."


RECIPES_HELP = ("A folder of your own recipes (and scenes/), searched before $HTASK_RECIPES, the config folder "
                "and the built-in skills; repeatable.")


def recipes_option() -> Any:
    return typer.Option(None, "--recipes", help=RECIPES_HELP, file_okay=False)


def store_option() -> Any:
    return typer.Option(None, "--store", envvar="HTASK_STORE", help=STORE_HELP)


def _choices(values: tuple[str, ...] | list[str]) -> str:
    """The help's placeholder for a choice: ``[ppr|jaccard|...]`` (checked by :func:`check_choice`, one line)."""
    return "[" + "|".join(values) + "]"


def measure_option() -> Any:
    from htask.ontology.similarity import MEASURES

    return typer.Option(DEFAULT_MEASURE, "--measure", help=MEASURE_HELP, metavar=_choices(MEASURES))


def scene_option(help: str = SCENE_HELP) -> Any:  # noqa: A002 - typer's own keyword
    return typer.Option(None, "--scene", help=help)


def json_option(help: str = "Print one JSON document.") -> Any:  # noqa: A002
    return typer.Option(False, "--json", help=help)


def robot_option() -> Any:
    return typer.Option("sim", "--robot", help=ROBOT_HELP, metavar=_choices(["sim", "none"]))


def policy_option(help: str) -> Any:  # noqa: A002 - typer's own keyword
    return typer.Option("calibrated", "--policy", help=help, metavar=_choices(["calibrated", "paper", "lift"]))


def check_display(gui: bool) -> None:
    """A usage error for ``--gui`` where no display is reachable (PyBullet would only print 'cannot connect')."""
    import os

    if gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        from htask.core.errors import UsageError

        raise UsageError("--gui needs a display, and DISPLAY is not set; leave out --gui to run without a window")


def robots_option() -> Any:
    return typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2.")


def seed_option() -> Any:
    return typer.Option(0, "--seed", min=0, max=2**32 - 1, help="Seed of the simulated perception noise.")
