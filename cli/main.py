"""Process entry point: runs the typer app and maps errors to exit codes.

This is the only place that turns exceptions into exit codes, so library code
can raise :class:`htask.core.errors.HtaskError` subclasses freely.
"""

from __future__ import annotations

import sys
import traceback

import typer

from htask.cli.app import GlobalOptions, load_commands
from htask.cli.output import error_line
from htask.core.errors import ExitCode, HtaskError, InvalidInput


def main(argv: list[str] | None = None) -> int:
    """Run htask with ``argv`` (default ``sys.argv[1:]``) and exit with its code."""
    code = run(sys.argv[1:] if argv is None else argv)
    sys.exit(code)


def run(argv: list[str]) -> int:
    """Run htask and return the exit code instead of exiting (used by tests)."""
    GlobalOptions.debug = "--debug" in argv
    app = load_commands()
    try:
        result = app(args=argv, prog_name="htask", standalone_mode=False)
    except HtaskError as exc:
        if GlobalOptions.debug:
            traceback.print_exc()
        if isinstance(exc, InvalidInput) and exc.diagnostics:
            for line in exc.diagnostics:
                sys.stderr.write(line + "\n")
        message = str(exc)
        if message:
            error_line(message)
        return int(exc.exit_code)
    except (typer.Abort, KeyboardInterrupt):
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
        return int(getattr(exc, "exit_code", ExitCode.USAGE))
    except BrokenPipeError:
        return int(ExitCode.OK)
    if isinstance(result, int):
        return result
    return int(ExitCode.OK)


if __name__ == "__main__":
    main()
