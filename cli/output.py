"""Where output goes: results to stdout, diagnostics to stderr, JSON as one document.

Every command that prints results takes ``--json``; with it, stdout carries
exactly one JSON document and nothing else (progress and notes go to stderr),
or, for ``htask chat``, one JSON document per line (JSON Lines).  JSON output
is always strict UTF-8: characters that cannot be encoded (lone surrogates,
which is how Python carries undecodable input bytes) are replaced with U+FFFD
and the replacement is reported on stderr.

Standard output is written through :class:`GuardedStdout` while a command
runs, so a full disk or a closed descriptor becomes one
:class:`~htask.core.errors.OutputError` line instead of a traceback.
"""

from __future__ import annotations

import errno
import json
import math
import os
import sys
from typing import Any, TextIO

from rich.console import Console

from htask.core.errors import OutputError, single_line
from htask.core.reading import clean_text

stdout = Console(soft_wrap=True, highlight=False)
stderr = Console(stderr=True, soft_wrap=True, highlight=False)


class StdoutGone(Exception):
    """The reader of stdout went away (EPIPE): stop quietly, as ``| head`` expects."""


class GuardedStdout:
    """A stand-in for ``sys.stdout`` that turns write failures into htask errors.

    EPIPE becomes :class:`StdoutGone` (exit quietly); any other ``OSError``
    (ENOSPC on ``/dev/full``, EBADF) becomes :class:`OutputError`.  Everything
    else (``isatty``, ``encoding``...) is the wrapped stream's.
    """

    def __init__(self, inner: TextIO) -> None:
        self.inner = inner
        self.replaced = 0  # lone surrogates replaced with U+FFFD in text output
        self.written = 0  # characters written: an error after a result must not add a second document


    def _guard(self, action: Any, *args: Any) -> Any:
        try:
            return action(*args)
        except BrokenPipeError:
            raise StdoutGone() from None
        except OSError as exc:
            if exc.errno == errno.EPIPE:
                raise StdoutGone() from None
            raise OutputError(f"cannot write to standard output: {exc.strerror or exc}") from None
        except ValueError as exc:  # "I/O operation on closed file"
            raise OutputError(f"cannot write to standard output: {exc}") from None

    def write(self, text: str) -> int:
        text, replaced = clean_text(text)  # undecodable input echoed back: always valid UTF-8 out
        self.replaced += replaced
        self.written += len(text)
        return self._guard(self.inner.write, text)

    def writelines(self, lines: Any) -> None:
        self._guard(self.inner.writelines, lines)

    def flush(self) -> None:
        self._guard(self.inner.flush)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


def drop_stdout(stream: TextIO) -> None:
    """After a failed write, point fd 1 at /dev/null so the interpreter's final flush cannot fail again."""
    try:
        if stream.fileno() == 1:
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, 1)
            os.close(null)
    except (OSError, ValueError, AttributeError):
        pass
    try:
        buffer = getattr(stream, "buffer", None)
        if buffer is not None:
            # Discard what is still buffered: it could not be written anyway.
            stream.flush()
    except (OSError, ValueError):
        pass


def _finite(value: Any) -> Any:
    """``value`` with every NaN or infinity replaced by None (JSON has no such numbers)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _finite(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(item) for item in value]
    return value


def json_text(document: Any, *, indent: int | None = 2) -> str:
    """``document`` as strict JSON that is valid UTF-8; replacements are reported on stderr.

    Python's ``json`` writes NaN and Infinity, which are not JSON; such numbers
    become ``null`` (and are reported), so every consumer can parse the output.
    """
    options: dict[str, Any] = {"indent": indent, "ensure_ascii": False, "sort_keys": False,
                               "separators": None if indent is not None else (",", ":")}
    try:
        text = json.dumps(document, allow_nan=False, **options)
    except ValueError:
        note("htask: note: numbers that are not finite are written as null in the JSON output")
        text = json.dumps(_finite(document), allow_nan=False, **options)
    text, replaced = clean_text(text)
    if replaced:
        note(f"htask: note: {replaced} undecodable character(s) replaced with U+FFFD in the JSON output")
    return text


def emit_json(document: Any) -> None:
    """Write ``document`` as one JSON document on stdout."""
    sys.stdout.write(json_text(document))
    sys.stdout.write("\n")
    sys.stdout.flush()


def emit_json_line(document: Any) -> None:
    """Write ``document`` as one line of JSON Lines on stdout, flushed at once (a turn as it happens)."""
    sys.stdout.write(json_text(document, indent=None))
    sys.stdout.write("\n")
    sys.stdout.flush()


def note(message: str) -> None:
    """A diagnostic for the person at the terminal (stderr, never stdout)."""
    stderr.print(clean_text(message)[0], markup=False, highlight=False)


def error_line(message: str) -> None:
    """The one-line error a failed command ends with (never raises: stderr may be gone too)."""
    try:
        sys.stderr.write(f"htask: error: {single_line(clean_text(message)[0])}\n")
        sys.stderr.flush()
    except (OSError, ValueError, AttributeError):
        pass
