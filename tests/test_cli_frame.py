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
