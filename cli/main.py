"""Process entry point: runs the typer app and maps errors to exit codes.

This is the only place that turns exceptions into exit codes, so library code
can raise :class:`htask.core.errors.HtaskError` subclasses freely.
"""

from __future__ import annotations

import signal
import sys
import traceback
from typing import Any

import typer

from htask.cli.app import GlobalOptions, load_commands
from htask.cli.output import GuardedStdout, StdoutGone, drop_stdout, error_line, note
from htask.core.errors import ExitCode, HtaskError, InvalidInput, OutputError
from htask.core.reading import clean_text


def main(argv: list[str] | None = None) -> int:
    """Run htask with ``argv`` (default ``sys.argv[1:]``) and exit with its code."""
    code = run(sys.argv[1:] if argv is None else argv)
    sys.exit(code)


def run(argv: list[str]) -> int:
    """Run htask and return the exit code instead of exiting (used by tests).

    Standard output is guarded for the whole command (see
    :class:`htask.cli.output.GuardedStdout`): a closed stdout is refused before
    anything runs, a full one ends with one error line, a reader that went
    away (EPIPE) ends quietly with 0.
    """
    GlobalOptions.debug = "--debug" in argv
    if sys.stdout is None:
        error_line("standard output is closed; redirect it to a file or /dev/null")
        return int(ExitCode.FAILED)
    real = sys.stdout
    guarded = GuardedStdout(real)
    sys.stdout = guarded  # type: ignore[assignment]
    previous = _catch_interrupt()
    try:
        code = _run_guarded(argv)
        if _Interrupt.seen and code == ExitCode.INTERRUPTED:
            # typer turns KeyboardInterrupt into a silent exit 130; say why.
            error_line("interrupted")
        if guarded.replaced:
            note(f"htask: note: {guarded.replaced} undecodable character(s) replaced with U+FFFD in the output")
        try:
            guarded.flush()
        except StdoutGone:
            drop_stdout(real)
        except OutputError as exc:
            drop_stdout(real)
            error_line(str(exc))
            return int(exc.exit_code)
        return code
    finally:
        sys.stdout = real
        if previous is not None:
            signal.signal(signal.SIGINT, previous)


class _Interrupt:
    """Whether Ctrl-C arrived during this run (typer hides it behind a bare exit code 130)."""

    seen = False

    @classmethod
    def handler(cls, signum: int, frame: object) -> None:
        cls.seen = True
        raise KeyboardInterrupt


def _catch_interrupt() -> Any:
    """Install :meth:`_Interrupt.handler` for SIGINT unless SIGINT is ignored; return the old handler."""
    _Interrupt.seen = False
    try:
        current = signal.getsignal(signal.SIGINT)
        if current is signal.SIG_IGN:
            return None
        signal.signal(signal.SIGINT, _Interrupt.handler)
        return current
    except ValueError:  # not the main thread
        return None


def _run_guarded(argv: list[str]) -> int:
    app = load_commands()
    try:
        result = app(args=argv, prog_name="htask", standalone_mode=False)
    except StdoutGone:
        drop_stdout(sys.stdout.inner if isinstance(sys.stdout, GuardedStdout) else sys.stdout)
        return int(ExitCode.OK)
    except HtaskError as exc:
        if GlobalOptions.debug:
            traceback.print_exc()
        if isinstance(exc, OutputError):
            drop_stdout(sys.stdout.inner if isinstance(sys.stdout, GuardedStdout) else sys.stdout)
        diagnostics = exc.diagnostics if isinstance(exc, InvalidInput) else []
        for line in diagnostics:
            _stderr_line(line)
        message = str(exc)
        if message:
            error_line(message)
        if not isinstance(exc, OutputError):
            _json_error(argv, message, int(exc.exit_code), diagnostics)
        return int(exc.exit_code)
    except (typer.Abort, KeyboardInterrupt):
        _Interrupt.seen = False  # said here already
        error_line("interrupted")
        return int(ExitCode.INTERRUPTED)
    except typer.Exit as exc:
        return int(exc.exit_code)
    except typer.TyperException as exc:
        # typer's (vendored click) usage errors: it prints them itself, usage first.
        show = getattr(exc, "show", None)
        if callable(show):
            show()
        else:
            error_line(exc.format_message())
        code = int(getattr(exc, "exit_code", ExitCode.USAGE))
        _json_error(argv, exc.format_message(), code, [])
        return code
    except BrokenPipeError:
        return int(ExitCode.OK)
    except RuntimeError as exc:
        # RocksDB finds damage lazily too (a block that fails its checksum mid-query).
        if not str(exc).startswith(("Corruption", "IO error")) or GlobalOptions.debug:
            raise
        error_line(f"the semantic memory store is damaged ({' '.join(str(exc).split())[:200]}): "
                   "rebuild it with `htask ontology build`")
        return int(ExitCode.FAILED)
    if isinstance(result, int):
        return result
    return int(ExitCode.OK)


def _json_error(argv: list[str], message: str, code: int, diagnostics: list[str]) -> None:
    """Under ``--json``, the error as a JSON document on stdout too, so a program reading it gets one.

    The line on stderr stays for people; ``{"error": ..., "exit_code": ..., "diagnostics": [...]}``
    is what a script parses (one JSON line after the turns of ``chat --json``).
    """
    options = argv[: argv.index("--")] if "--" in argv else argv
    if "--json" not in options:
        return
    chat = "chat" in options
    if not chat and isinstance(sys.stdout, GuardedStdout) and sys.stdout.written:
        return  # the command printed its result document (a failed run's report): that one is the answer
    from htask.cli.output import emit_json, emit_json_line

    doc = {"error": message, "exit_code": code, "diagnostics": list(diagnostics)}
    try:
        (emit_json_line if chat else emit_json)(doc)
    except (OSError, ValueError, StdoutGone, OutputError):
        pass  # stdout itself is the problem; stderr has said it


def _stderr_line(line: str) -> None:
    try:
        sys.stderr.write(clean_text(line)[0] + "\n")
    except (OSError, ValueError, AttributeError):
        pass


if __name__ == "__main__":
    main()
