"""The README's first command on an empty cache: wall time in all, and per stage.

    python -m bench.first_run [--text "I am hungry"] [--keep DIR]

Runs ``htask say TEXT`` (the PyBullet Baxter included) with ``HTASK_CACHE``
pointing at a new empty folder, so it fetches ConceptNet 4, builds the store,
computes the walk graph and the chance background, and acts, exactly as on a
fresh machine (only the virtual environment is already there).  Each stage's
time comes from the one-line progress the command prints on stderr when it is
not a terminal (``<stage>: done in N s``); the rest of the wall time is
process start, scoring, the decision and the simulation.  The load average is
printed beside it: on a shared machine it says how much the numbers mean.
Issue 14 asks for at most 90 s in all.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

GOAL_S = 90.0
_DONE = re.compile(r"^(?P<stage>.+?): done in (?P<seconds>[0-9.]+) s$")


def stages_of(stderr: str) -> list[tuple[str, float]]:
    """(stage, seconds) for every '<stage>: done in N s' line, in order."""
    found = []
    for line in stderr.splitlines():
        match = _DONE.match(line.strip())
        if match:
            found.append((match["stage"], float(match["seconds"])))
    return found


def run(text: str, cache: Path) -> tuple[float, subprocess.CompletedProcess[str]]:
    htask = str(Path(sys.executable).with_name("htask"))
    env = {**os.environ, "HTASK_CACHE": str(cache)}
    env.pop("HTASK_STORE", None)
    started = time.perf_counter()
    done = subprocess.run([htask, "say", text], env=env, capture_output=True, text=True)
    return time.perf_counter() - started, done


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--text", default="I am hungry")
    parser.add_argument("--keep", type=Path, help="Use (and keep) this empty folder as the cache.")
    args = parser.parse_args(argv)
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="htask-first-run-") as scratch:
        cache = args.keep or Path(scratch)
        wall, done = run(args.text, cache)
    staged = stages_of(done.stderr)
    print(f"htask say {args.text!r} on an empty cache: {wall:.1f} s wall (goal {GOAL_S:.0f} s), exit {done.returncode}; "
          f"load average {load_before:.2f} before, {os.getloadavg()[0]:.2f} after")
    for stage, seconds in staged:
        print(f"  {seconds:7.1f} s  {stage}")
    print(f"  {wall - sum(s for _, s in staged):7.1f} s  the rest: process start, scoring, decision, simulation")
    reply = [line for line in done.stdout.splitlines() if line.startswith("Robot: ")]
    print("  replies: " + " / ".join(reply) if reply else "  no reply (see stderr)")
    if done.returncode != 0:
        sys.stderr.write(done.stderr[-2000:])
    return done.returncode


if __name__ == "__main__":
    raise SystemExit(main())
