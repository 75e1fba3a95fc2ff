"""Progress of long waits (store builds, downloads, robot runs), drawn on stderr.

On a terminal, a rich bar per phase; in a log or a pipe, where a bar would
only appear at the end, one line when a phase starts and one when it ends
(:class:`StageNotes`, which also reports the long computations of
:mod:`htask.core.progress`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.tree import SkillTree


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
        self._lines = StageNotes() if not stderr.is_terminal else None

    def __enter__(self) -> ProgressBar:
        return self  # the bar appears with its first phase, so quick commands print nothing

    def __exit__(self, *exc: object) -> None:
        if self._tasks and self._lines is None:
            self._progress.stop()

    def __call__(self, phase: str, done: float, total: float | None) -> None:
        if self._lines is not None:
            self._lines(phase, done, total)
            return
        task = self._tasks.get(phase)
        if task is None:
            if not self._tasks:
                self._progress.start()
            task = self._tasks[phase] = self._progress.add_task(phase, total=total)
        self._progress.update(task, completed=done, total=total)


class StageNotes:
    """Reports long computations (``htask.core.progress``) as one line at their start and end, on stderr."""

    def __init__(self) -> None:
        self._started: dict[str, float] = {}
        self._finished: set[str] = set()

    def __call__(self, phase: str, done: float, total: float | None) -> None:
        import time

        from htask.cli.output import note

        if phase in self._finished:
            if done:
                return  # a phase's last report can come twice; only a new start (0) opens it again
            self._finished.discard(phase)
        if phase not in self._started:
            self._started[phase] = time.monotonic()
            note(f"{phase}: computing...")
        if total is not None and done >= total:
            self._finished.add(phase)
            note(f"{phase}: done in {time.monotonic() - self._started.pop(phase):.1f} s")


def show_stages() -> None:
    """Route every long computation's progress to stderr for the rest of this command."""
    from htask.core import progress

    progress.install(StageNotes())


@contextmanager
def narrated_run(tree: SkillTree, title: str) -> Iterator[Callable[[Any], None]]:
    """An event callback that says what the robot is doing (:mod:`htask.cli.narration`) while a run lasts.

    On a terminal, a spinner whose text follows the robot's current actions and
    vanishes at the end; in a log or a pipe, one line each time an action starts,
    since a spinner there would only show when the run is over.
    """
    from htask.cli.narration import Narration
    from htask.cli.output import note, stderr

    if not stderr.is_terminal:
        yield Narration(tree, lambda line: note(f"{title}: {line}"), starts_only=True)
        return
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                  console=stderr, transient=True) as bar:
        task = bar.add_task(f"{title}: setting up the world")
        yield Narration(tree, lambda line: bar.update(task, description=f"{title}: {line}"))
