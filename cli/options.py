"""The command-line options several commands share, defined once.

``htask say``, ``chat``, ``score`` and the ``ontology`` commands take the same
``--store``, ``--measure``, ``--scene`` and ``--json``; defining each here
keeps their names, defaults, environment variable and help text the same
everywhere, and ``check_choice`` gives every command the same one-line error
for a value outside a fixed set.  Each factory returns a fresh
``typer.Option`` (typer reads it as a parameter default).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import typer

from htask.core.errors import UsageError
from htask.ontology.similarity import DEFAULT_MEASURE, MEASURE_HELP, MEASURES

STORE_HELP = "Store directory or SPARQL endpoint URL (default: $HTASK_STORE, else the user cache dir)."
SCENE_HELP = "Scene file or built-in scene name (default table-1)."
ROBOT_HELP = "sim: the simulated Baxter does it, in PyBullet DIRECT mode (default); none: stop after choosing."


def store_option() -> Any:
    return typer.Option(None, "--store", envvar="HTASK_STORE", help=STORE_HELP)


def measure_option() -> Any:
    return typer.Option(DEFAULT_MEASURE, "--measure", help=MEASURE_HELP)


def scene_option(help: str = SCENE_HELP) -> Any:  # noqa: A002 - typer's own keyword
    return typer.Option(None, "--scene", help=help)


def json_option(help: str = "Print one JSON document.") -> Any:  # noqa: A002
    return typer.Option(False, "--json", help=help)


def robot_option() -> Any:
    return typer.Option("sim", "--robot", help=ROBOT_HELP)


def robots_option() -> Any:
    return typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2.")


def seed_option() -> Any:
    return typer.Option(0, "--seed", help="Seed of the simulated perception noise.")


def check_choice(option: str, value: str, choices: Sequence[str]) -> None:
    """One line for a value outside ``choices``: ``unknown measure 'x'; choose one of ...``."""
    if value not in choices:
        raise UsageError(f"unknown {option} '{value}'; choose one of {', '.join(choices)}")


def check_measure(measure: str) -> None:
    check_choice("measure", measure, MEASURES)
