"""Progress of long waits (store builds, downloads), drawn on stderr.

On a terminal, a rich bar per phase; in a log or a pipe, where a bar would
only appear at the end, one line when a phase starts and one when it ends.
"""

from __future__ import annotations

from typing import Any


class ProgressBar:
    """A rich progress bar on stderr, one task per build phase."""

    def __init__(self) -> None:
        from rich.progress import BarColumn, Progress, TaskProgressColumn, TextColumn, TimeElapsedColumn

        from htask.cli.output import stderr

        self._progress = Progress(
            TextColumn("{task.description:<10}"),
            BarColumn(),
            TaskProgressColumn(),
            TimeElapsedColumn(),
            console=stderr,
            transient=False,
        )
        self._tasks: dict[str, Any] = {}
        self._lines = not stderr.is_terminal
        self._finished: set[str] = set()

    def __enter__(self) -> ProgressBar:
        return self  # the bar appears with its first phase, so quick commands print nothing

    def __exit__(self, *exc: object) -> None:
        if self._tasks and not self._lines:
            self._progress.stop()

    def __call__(self, phase: str, done: float, total: float | None) -> None:
        if self._lines:
            self._line(phase, done, total)
            return
        task = self._tasks.get(phase)
        if task is None:
            if not self._tasks:
                self._progress.start()
            task = self._tasks[phase] = self._progress.add_task(phase, total=total)
        self._progress.update(task, completed=done, total=total)

    def _line(self, phase: str, done: float, total: float | None) -> None:
        from htask.cli.output import note

        if phase not in self._tasks:
            self._tasks[phase] = None
            note(f"{phase}: started")
        if total is not None and done >= total and phase not in self._finished:
            self._finished.add(phase)
            note(f"{phase}: done")


class StageNotes:
    """Reports long computations (``htask.core.progress``) as one line at their start and end, on stderr."""

    def __init__(self) -> None:
        self._started: dict[str, float] = {}

    def __call__(self, phase: str, done: float, total: float | None) -> None:
        import time

        from htask.cli.output import note

        if phase not in self._started:
            self._started[phase] = time.monotonic()
            note(f"{phase}: computing...")
        elif total is not None and done >= total:
            note(f"{phase}: done in {time.monotonic() - self._started.pop(phase):.1f} s")


def show_stages() -> None:
    """Route every long computation's progress to stderr for the rest of this command."""
    from htask.core import progress

    progress.install(StageNotes())
