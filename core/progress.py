"""Progress of long computations, reported from any layer and shown by the CLI.

A first run computes things once per store (the walk graph, the background,
the item fields) deep inside the similarity code, seconds or minutes at a
time.  Those layers must not print, and must not know about terminals, so they
call :func:`stage` and the command line installs the one reporter that shows
it (:func:`install`); with none installed, reporting costs nothing.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

Reporter = Callable[[str, float, float | None], None]
"""``reporter(phase, done, total)``: the same signature as a store build's progress."""

_reporter: Reporter | None = None


def install(reporter: Reporter | None) -> Reporter | None:
    """Make ``reporter`` receive every stage from now on; returns the one it replaces."""
    global _reporter
    previous, _reporter = _reporter, reporter
    return previous


def report(phase: str, done: float, total: float | None) -> None:
    if _reporter is not None:
        _reporter(phase, done, total)


@contextmanager
def stage(phase: str, total: float | None = 1.0) -> Iterator[Callable[[float], None]]:
    """A stage that starts now and ends when the block does; the block may report its advance."""
    report(phase, 0, total)
    yield lambda done: report(phase, done, total)
    if total is not None:
        report(phase, total, total)
