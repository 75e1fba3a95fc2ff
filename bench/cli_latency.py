"""Per-call latency of the commands a person types most, each in a fresh process.

    python -m bench.cli_latency [--runs N] [--store DIR]

Every row runs its command N times (default 10) after one warm-up run (which
builds the store or its caches if they are missing) and prints the median, the
fastest and the slowest wall time.  ``python -c pass`` runs in the same
session as the floor: what any Python process costs on this machine now.  The
goal (issue 14): ``say --robot none`` and ``analyze`` at most 1.0 s median on a
warm store, 0.5 s as the aim.

``PYTHONDONTWRITEBYTECODE`` (set on some CI machines) stops Python from
caching htask's compiled modules, so every process would compile them again
(about 0.15 s); the setup (``make setup``) compiles them once, as pip does for
an installed wheel, and the bench prints whether the variable is set.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

GOAL_S, AIM_S = 1.0, 0.5


def _commands(store: str | None) -> list[tuple[str, list[str]]]:
    htask = str(Path(sys.executable).with_name("htask"))
    where = ["--store", store] if store else []
    return [
        ("python -c pass (floor)", [sys.executable, "-c", "pass"]),
        ("htask --version", [htask, "--version"]),
        ('htask analyze "I am hungry"', [htask, "analyze", "I am hungry", *where]),
        ('htask say "I am thirsty" --robot none', [htask, "say", "I am thirsty", "--robot", "none", *where]),
        ("htask score", [htask, "score", *where]),
    ]


def _time(argv: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - started


def main(argv: list[str]) -> None:
    runs = int(argv[argv.index("--runs") + 1]) if "--runs" in argv else 10
    store = argv[argv.index("--store") + 1] if "--store" in argv else None
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"load average at start: {load:.2f}; {runs} runs per command after one warm-up; "
          f"PYTHONDONTWRITEBYTECODE {'set' if os.environ.get('PYTHONDONTWRITEBYTECODE') else 'unset'}")
    print(f"{'command':<42}{'median s':>10}{'min s':>8}{'max s':>8}  goal {GOAL_S} s (aim {AIM_S} s)")
    for label, command in _commands(store):
        _time(command)  # warm-up: store, caches and the OS file cache
        times = [_time(command) for _ in range(runs)]
        median = statistics.median(times)
        verdict = "" if "htask analyze" not in label and "--robot none" not in label else (
            "  ok" if median <= GOAL_S else "  OVER GOAL")
        print(f"{label:<42}{median:>10.2f}{min(times):>8.2f}{max(times):>8.2f}{verdict}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
