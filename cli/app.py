"""The typer application: global options, and the registry of command modules.

Each module under :mod:`htask.cli.commands` owns one group of commands and
exposes ``register(app)``; adding a command never means editing another's file.
Heavy libraries (nltk, toppra, pybullet) are imported inside the commands that
need them so that ``htask --help`` and light commands start fast.
"""

from __future__ import annotations

import importlib
from importlib import metadata

import typer

COMMAND_MODULES = (
    "htask.cli.commands.recipes",
    "htask.cli.commands.run",
    "htask.cli.commands.ontology",
    "htask.cli.commands.language",
    "htask.cli.commands.say",
    "htask.cli.commands.chat",
)

app = typer.Typer(
    name="htask",
    help="Work out what a person wants from a vague remark, and have a simulated Baxter do it.",
    no_args_is_help=True,
    add_completion=True,  # --install-completion / --show-completion for bash, zsh, fish
    context_settings={"help_option_names": ["-h", "--help"]},
    pretty_exceptions_enable=False,
    rich_markup_mode="rich",
)


class GlobalOptions:
    """Options given before the command name; read by :func:`htask.cli.main.main`."""

    debug: bool = False


def _version_callback(value: bool) -> None:
    if value:
        typer.echo(f"htask {metadata.version('htask')}")
        raise typer.Exit()


@app.callback()
def _root(
    debug: bool = typer.Option(False, "--debug", help="Show full tracebacks for errors."),
    version: bool = typer.Option(
        False, "--version", callback=_version_callback, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """htask: hierarchical task selection from vague utterances."""
    GlobalOptions.debug = debug


def load_commands() -> typer.Typer:
    """Import every command module and let it register its commands."""
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:  # that command group is not written yet
                continue
            raise
        module.register(app)
    return app
