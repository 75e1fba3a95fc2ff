"""The one exception hierarchy of htask, and the exit code each kind maps to.

Library code raises these; only the CLI turns them into exit codes and one-line
messages, so that a user error never shows a traceback (``--debug`` shows it).
"""

from __future__ import annotations

from collections.abc import Sequence
from enum import IntEnum


class ExitCode(IntEnum):
    """Process exit codes shared by every command."""

    OK = 0
    FAILED = 1  # invalid input, or a task that ran and failed
    USAGE = 2  # the command line itself is wrong
    INTERRUPTED = 130  # Ctrl-C


class HtaskError(Exception):
    """Base of every error htask reports to a user."""

    exit_code: ExitCode = ExitCode.FAILED


class InvalidInput(HtaskError):
    """A file, utterance or value given by the user cannot be used.

    ``diagnostics`` holds one line per problem when the input is a file, each
    already formatted as ``path:line:col: error: message``.
    """

    def __init__(self, message: str, diagnostics: list[str] | None = None) -> None:
        super().__init__(message)
        self.diagnostics: list[str] = list(diagnostics or [])


class UsageError(HtaskError):
    """The command line is wrong (unknown option value, missing argument)."""

    exit_code = ExitCode.USAGE


def check_choice(option: str, value: str, choices: Sequence[str]) -> None:
    """One line for a value outside ``choices``: ``unknown measure 'x'; choose one of ...``."""
    if value not in choices:
        raise UsageError(f"unknown {option} '{value}'; choose one of {', '.join(choices)}")


class StoreError(HtaskError):
    """The semantic memory store is missing, corrupt, or cannot be built."""


class OutputError(HtaskError):
    """Standard output or an output file cannot be written (closed, full, a folder...)."""


class TaskFailed(HtaskError):
    """A skill ran and did not complete."""


class RobotError(HtaskError):
    """Base of typed robot failures the task tree can react to (OR falls back)."""

    kind: str = "robot_error"


class ObjectNotFound(RobotError):
    """Perception did not see the object's tag (out of range, out of view, absent)."""

    kind = "not_found"


class Unreachable(RobotError):
    """The target lies outside the arm's workspace."""

    kind = "unreachable"


class IKFailed(RobotError):
    """No joint configuration within the limits reaches the pose."""

    kind = "ik_failed"


class GraspSlipped(RobotError):
    """The object left the gripper during the motion."""

    kind = "slipped"


class StepLimitExceeded(RobotError):
    """A motion did not finish within its simulation-step budget."""

    kind = "timeout"


class PlacementError(RobotError):
    """The object did not end within tolerance of its target, or disturbed others."""

    kind = "slipped"
