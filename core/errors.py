"""The one exception hierarchy of htask, and the exit code each kind maps to.

Library code raises these; only the CLI turns them into exit codes and one-line
messages, so that a user error never shows a traceback (``--debug`` shows it).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from enum import IntEnum

from htask.core.failures import (
    DISTURBED,
    IK_FAILED,
    KNOCKED_OVER,
    NOT_FOUND,
    SLIPPED,
    TIMEOUT,
    UNREACHABLE,
)

# Characters that would break a diagnostic's one line, or hide part of it on a
# terminal: C0/C1 controls (newline, carriage return, escape ...) and the Unicode
# line and paragraph separators.
_LINE_BREAKERS = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029]")


def single_line(text: str) -> str:
    """``text`` with every control or line-breaking character written as an escape (``\\n``, ``\\x1b``).

    Diagnostics quote what the user's file holds (a YAML scalar may span lines),
    and a quoted newline must not split the one ``path:line:col`` line a tool reads.
    """
    return _LINE_BREAKERS.sub(lambda m: repr(m.group())[1:-1], text)


class ExitCode(IntEnum):
    """Process exit codes shared by every command."""

    OK = 0
    FAILED = 1  # invalid input, or a task that ran and failed
    USAGE = 2  # the command line itself is wrong
    INTERRUPTED = 130  # Ctrl-C, or SIGTERM while a server runs


class HtaskError(Exception):
    """Base of every error htask reports to a user."""

    exit_code: ExitCode = ExitCode.FAILED


class InvalidInput(HtaskError):
    """A file, utterance or value given by the user cannot be used.

    ``diagnostics`` holds one line per problem when the input is a file, each
    already formatted as ``path:line:col: error: message``.
    """

    def __init__(self, message: str, diagnostics: list[str] | None = None) -> None:
        super().__init__(single_line(message))
        self.diagnostics: list[str] = [single_line(line) for line in diagnostics or []]


class UsageError(HtaskError):
    """The command line is wrong (unknown option value, missing argument)."""

    exit_code = ExitCode.USAGE


def check_choice(option: str, value: str, choices: Sequence[str]) -> None:
    """One line for a value outside ``choices``: ``unknown measure 'x'; choose one of ...``."""
    if value not in choices:
        raise UsageError(f"unknown {option} '{value}'; choose one of {', '.join(choices)}")


class Terminated(HtaskError):
    """The process was told to stop (SIGTERM) while it ran something it must not leave running (a server)."""

    exit_code = ExitCode.INTERRUPTED


class StoreError(HtaskError):
    """The semantic memory store is missing, corrupt, or cannot be built."""


class OutputError(HtaskError):
    """Standard output or an output file cannot be written (closed, full, a folder...)."""


class TaskFailed(HtaskError):
    """A skill ran and did not complete."""


class RobotError(HtaskError):
    """Base of typed robot failures the task tree can react to (OR falls back)."""

    kind: str = "robot_error"  # an older word: failure_kind maps it onto the table (ik_failed)


class ObjectNotFound(RobotError):
    """Perception did not see the object's tag (out of range, out of view, absent)."""

    kind = NOT_FOUND


class Unreachable(RobotError):
    """The target lies outside the arm's workspace."""

    kind = UNREACHABLE


class IKFailed(RobotError):
    """No joint configuration within the limits reaches the pose."""

    kind = IK_FAILED


class GraspSlipped(RobotError):
    """The object left the gripper during the motion."""

    kind = SLIPPED


class StepLimitExceeded(RobotError):
    """A motion did not finish within its simulation-step budget."""

    kind = TIMEOUT


class PlacementError(RobotError):
    """The object did not end within tolerance of its target, or disturbed others."""

    kind = SLIPPED


class KnockedOver(RobotError):
    """The object ended tipped over or off the table (judged on the true world state)."""

    kind = KNOCKED_OVER


class Disturbed(RobotError):
    """Another object moved more than the tolerance, or the arms came too close."""

    kind = DISTURBED


class Misplaced(RobotError):
    """The object ended upright but away from its target, or not on its support."""

    kind = SLIPPED


class ObjectMoved(RobotError):
    """The object moved farther than the approach can follow: look again and plan anew."""

    kind = DISTURBED
