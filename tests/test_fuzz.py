"""The fuzz suite (issue 15): random and adversarial input into every reader and command, in-process.

Each target (see :mod:`bench.fuzz`) must return a valid result or htask's own
one-line error for every case; an unexpected exception, a traceback, an exit
code other than 0 or 1, or invalid JSON fails the test with the shrunk input.
The number of cases per target is fixed (``EXAMPLES``, scaled by
``HTASK_FUZZ_SCALE``) so the whole suite stays near two minutes on CI;
``python -m bench.fuzz --minutes N`` runs the same targets for longer.

The suite draws its cases from a fixed seed (``HTASK_FUZZ_SEED``, default 0),
so a run of the suite is repeatable and a clean clone's CI cannot turn red on
a case that no earlier run met; the search for new cases is the bench's job
(a random seed each run), and every case it finds becomes a test of its own.
"""

from __future__ import annotations

import os

import pytest

from bench import fuzz

SCALE = float(os.environ.get("HTASK_FUZZ_SCALE", "1"))
SEED = int(os.environ.get("HTASK_FUZZ_SEED", "0"))
EXAMPLES = {  # about 120 s in all on two shared cores, store targets included
    "recipe_bytes": 300, "scene_bytes": 300, "recipe_tree": 150, "scene_doc": 120, "analyze_text": 100,
    "say": 60, "score": 40, "chat": 25,
}
TARGETS = {target.name: target for target in fuzz.targets()}


def _run(name: str) -> None:
    target = TARGETS[name]
    before = target.counts["cases"]
    fuzz.property_of(target, max(1, int(EXAMPLES[name] * SCALE)), seed=SEED)()
    assert target.counts["cases"] > before  # the target really ran


@pytest.mark.parametrize("name", [n for n, t in TARGETS.items() if not t.needs_store])
def test_fuzz_readers(name):
    _run(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", [n for n, t in TARGETS.items() if t.needs_store])
def test_fuzz_commands(name, request):
    from _store_access import store_location

    fuzz.STORE["location"] = store_location(request, "wordnet")
    _run(name)


def test_a_broken_target_is_caught():
    """The harness itself: an unexpected exception in a target fails the property."""
    target = fuzz.Target("broken", lambda data: fuzz._refused(KeyError("x")), (fuzz.st.binary(max_size=4),))
    with pytest.raises(fuzz.Failure, match="unexpected KeyError"):
        fuzz.property_of(target, 5)()


def test_the_targets_inputs_leave_no_folder_behind() -> None:
    """The folder the targets write their inputs to goes with the process that made it."""
    import subprocess
    import sys
    from pathlib import Path

    code = "from bench import fuzz; fuzz._file(b'x', 'input.yaml'); print(fuzz.work_folder())"
    out = subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1],
                         capture_output=True, text=True, check=True)
    folder = Path(out.stdout.strip())
    assert folder.is_absolute() and folder.name.startswith("htask-fuzz-") and not folder.exists()
