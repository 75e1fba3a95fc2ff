"""Shared test fixtures: running the CLI in-process, golden files, ../shared data."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

from htask.cli.main import run as run_cli

if TYPE_CHECKING:  # pragma: no cover
    from _approx_text import Tolerance

REPO = Path(__file__).resolve().parents[1]
GOLDEN_DIR = Path(__file__).resolve().parent / "golden"
SHARED = REPO.parent / "shared"
REGENERATE = os.environ.get("HTASK_REGENERATE_GOLDEN") == "1"


def _hypothesis_profile() -> None:
    """The property tests draw the same cases on every run unless ``HTASK_HYPOTHESIS_RANDOM=1``.

    A clean clone's CI must not turn red on a case no earlier run met; a search for new cases is a
    deliberate run (``HTASK_HYPOTHESIS_RANDOM=1 pytest tests/test_*_property.py``, or ``python -m
    bench.fuzz``), and what it finds becomes a test of its own.  Each test's ``@settings`` still sets its
    number of cases."""
    from hypothesis import settings

    settings.register_profile("repeatable", derandomize=True, database=None)
    settings.register_profile("search", derandomize=False)
    settings.load_profile("search" if os.environ.get("HTASK_HYPOTHESIS_RANDOM") == "1" else "repeatable")


_hypothesis_profile()


@dataclass
class CliResult:
    code: int
    stdout: str
    stderr: str


@pytest.fixture
def cli(capsys: pytest.CaptureFixture[str]):
    """Run ``htask ARGS...`` in this process; returns exit code, stdout and stderr."""

    def invoke(*args: str) -> CliResult:
        capsys.readouterr()
        code = run_cli([str(a) for a in args])
        out = capsys.readouterr()
        return CliResult(code, out.out, out.err)

    return invoke


@pytest.fixture
def golden():
    """Compare text with ``tests/golden/NAME``.

    ``make golden`` (HTASK_REGENERATE_GOLDEN=1) rewrites the files instead; the
    diff is then reviewed like code, never accepted blindly.
    """

    def check(name: str, actual: str, *, measured: bool | Tolerance = False) -> None:
        """``measured``: the text carries measurements, compared by :mod:`_approx_text` within a
        :class:`~_approx_text.Tolerance` (``True``: a physics run's, :data:`~_approx_text.PHYSICS`)."""
        path = GOLDEN_DIR / name
        if REGENERATE:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(actual, encoding="utf-8")
            return
        if not path.exists():
            pytest.fail(f"golden file {path.relative_to(REPO)} is missing; run `make golden` and review it")
        expected = path.read_text(encoding="utf-8")
        if measured:
            import json

            from _approx_text import PHYSICS, json_mismatch, mismatch

            tolerance = PHYSICS if measured is True else measured
            problem = (json_mismatch(json.loads(expected), json.loads(actual), tolerance) if name.endswith(".json")
                       else mismatch(expected, actual, tolerance))
            assert problem is None, f"output differs from {path.relative_to(REPO)}: {problem} (run `make golden`)"
            return
        assert actual == expected, f"output differs from {path.relative_to(REPO)} (run `make golden` to review)"

    return check


def shared_path(*parts: str) -> Path:
    """A file under ../shared, or skip the test when it is absent."""
    path = SHARED.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"../shared/{'/'.join(parts)} is not available")
    return path


# Built semantic-memory stores (session scope, cached in .pytest_cache): wordnet_store, conceptnet_store.
from ontology_fixtures import conceptnet_store, wordnet_store  # noqa: E402,F401
