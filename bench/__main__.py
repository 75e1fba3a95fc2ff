"""Run every benchmark in this folder (``make bench`` / ``python -m bench``).

Each benchmark is a module here with a ``main(argv)`` function; they print their
own tables.  Benchmarks are measurements to report, never pass/fail tests.
Give module names to run only some: ``python -m bench spreading scoring``.
"""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path


def main(argv: list[str]) -> None:
    here = Path(__file__).parent
    names = argv or sorted(m.name for m in pkgutil.iter_modules([str(here)]) if not m.name.startswith("_"))
    for name in names:
        print(f"== bench.{name} ==", flush=True)
        importlib.import_module(f"bench.{name}").main([])


if __name__ == "__main__":
    main(sys.argv[1:])
