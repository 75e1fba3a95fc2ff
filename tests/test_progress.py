"""Progress of long computations: reported from the ontology layer, shown by the CLI as lines."""

from __future__ import annotations

import pytest

from htask.cli.progress import StageNotes
from htask.core import progress


def test_stages_reach_the_installed_reporter_only() -> None:
    seen: list[tuple[str, float, float | None]] = []
    with progress.stage("nobody listens"):
        pass  # no reporter: nothing happens, nothing fails
    previous = progress.install(lambda *event: seen.append(event))
    try:
        with progress.stage("walk graph", total=4) as advance:
            advance(2)
    finally:
        progress.install(previous)
    assert seen == [("walk graph", 0, 4), ("walk graph", 2, 4), ("walk graph", 4, 4)]


def test_stage_notes_print_a_line_at_start_and_end(capsys: pytest.CaptureFixture[str]) -> None:
    notes = StageNotes()
    notes("background", 0, 1)
    notes("background", 0.5, 1)
    notes("background", 1, 1)
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 2
    assert lines[0].endswith("background: computing...")
    assert "background: done in" in lines[1] and lines[1].endswith(" s")


def test_a_phase_reported_done_twice_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    notes = StageNotes()
    for done in (0, 5, 10, 10):  # a build reports its last count again after its loop
        notes("WordNet", done, 10)
    notes("WordNet", 0, 10)  # a new start opens it again
    lines = capsys.readouterr().err.strip().splitlines()
    assert [line.split(": ", 2)[-1].split(" in ")[0] for line in lines] == ["computing...", "done", "computing..."]
