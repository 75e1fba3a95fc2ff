"""One exclusive lock between processes: a ``flock`` on a lock file.

Two first runs started together must not both build a store or both download
into the same partial file; each takes the lock, and the second, once it has
it, finds the work done.  ``flock`` locks vanish with their process, so a
killed holder never leaves a stale lock behind.
"""

from __future__ import annotations

import os
from pathlib import Path


class ExclusiveLock:
    """``with ExclusiveLock(path):`` - wait until no other process holds ``path``, then hold it."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fd: int | None = None

    def __enter__(self) -> ExclusiveLock:
        import fcntl

        self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self._fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fcntl.flock(self._fd, fcntl.LOCK_EX)  # another process holds it: wait
        return self

    def __exit__(self, *exc: object) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing releases the lock
            self._fd = None
