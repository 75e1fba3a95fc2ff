"""Where output goes: results to stdout, diagnostics to stderr, JSON as one document.

Every command that prints results takes ``--json``; with it, stdout carries
exactly one JSON document and nothing else (progress and notes go to stderr).
"""

from __future__ import annotations

import json
import sys
from typing import Any

from rich.console import Console

stdout = Console(soft_wrap=True, highlight=False)
stderr = Console(stderr=True, soft_wrap=True, highlight=False)


def emit_json(document: Any) -> None:
    """Write ``document`` as one JSON document on stdout."""
    sys.stdout.write(json.dumps(document, indent=2, ensure_ascii=False, sort_keys=False))
    sys.stdout.write("\n")
    sys.stdout.flush()


def note(message: str) -> None:
    """A diagnostic for the person at the terminal (stderr, never stdout)."""
    stderr.print(message, markup=False, highlight=False)


def error_line(message: str) -> None:
    """The one-line error a failed command ends with."""
    sys.stderr.write(f"htask: error: {message}\n")
    sys.stderr.flush()
