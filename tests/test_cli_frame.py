"""The CLI frame: version, usage errors, and error-to-exit-code mapping."""

from __future__ import annotations

import subprocess
import sys

from htask.core.errors import ExitCode


def test_version(cli):
    result = cli("--version")
    assert result.code == 0
    assert result.stdout.startswith("htask ")


def test_unknown_command_is_a_usage_error(cli):
    result = cli("no-such-command")
    assert result.code == ExitCode.USAGE
    assert "No such command" in result.stderr


def test_console_script_help_runs():
    done = subprocess.run([sys.executable, "-m", "htask.cli.main", "--help"], capture_output=True, text=True)
    assert done.returncode == 0
    assert "Usage" in done.stdout


NO_JSON = {
    ("ontology", "export"): "its result is RDF in the serialisation --format names",
    ("ontology", "serve"): "it prints no result; it serves queries until stopped",
}
"""Commands without --json, and why: every other command that prints results takes it."""


def test_every_command_that_prints_results_takes_json():
    import typer

    from htask.cli.app import load_commands

    def walk(command, path=()):  # noqa: ANN001, ANN202
        if hasattr(command, "commands"):
            for name, sub in command.commands.items():
                yield from walk(sub, path + (name,))
        else:
            yield path, {opt for p in command.params for opt in p.opts}

    commands = dict(walk(typer.main.get_command(load_commands())))
    assert len(commands) > 10 and set(NO_JSON) <= set(commands)
    missing = [" ".join(path) for path, opts in commands.items() if "--json" not in opts and path not in NO_JSON]
    assert missing == []


def test_shared_options_are_defined_once():
    """--store, --measure and --scene read the same everywhere (htask.cli.options)."""
    import typer

    from htask.cli import options
    from htask.cli.app import load_commands

    root = typer.main.get_command(load_commands())  # the commands register themselves: alone, app has none

    def params(*path: str) -> dict:
        command = root
        for name in path:
            command = command.commands[name]  # type: ignore[attr-defined]
        return {p.opts[0]: p for p in command.params if p.opts}

    for path in (("say",), ("chat",), ("score",), ("ontology", "info"), ("ontology", "build")):
        store = params(*path)["--store"]
        assert store.envvar == "HTASK_STORE" and store.help == options.STORE_HELP, path
        assert "--json" in params(*path), path
    for path in (("say",), ("chat",), ("score",)):
        measure = params(*path)["--measure"]
        assert measure.default == options.DEFAULT_MEASURE and measure.help == options.MEASURE_HELP, path
