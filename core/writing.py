"""Output files written whole or not at all, and the checks made before a long run writes one.

``htask run --trace FILE`` and ``--record FILE`` write after a run that may
take minutes, so the path is checked first (:func:`check_output_path`: not a
folder, its folder exists, the right suffix), and the file is written through
:func:`atomic_output`: into a temporary file beside it that replaces the
target only when complete, so a full disk or an interrupt never leaves half a
file behind.  Targets that are not regular files (``/dev/null``, ``/dev/full``,
a FIFO with a reader) are written directly, since they cannot be replaced;
their failures are one :class:`~htask.core.errors.OutputError` line as well.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

from htask.core.errors import OutputError, UsageError


def check_output_path(path: Path, option: str, suffixes: tuple[str, ...] = ()) -> None:
    """:class:`UsageError` unless ``path`` can be the file ``option`` writes (checked before any work)."""
    if suffixes and path.suffix.lower() not in suffixes:
        raise UsageError(f"{option} {path}: the file name must end in {' or '.join(suffixes)}")
    if path.is_dir():
        raise UsageError(f"{option} {path}: is a folder; give a file name")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise UsageError(f"{option} {path}: the folder {parent} does not exist")
    if path.exists() and stat.S_ISREG(path.stat().st_mode) and not os.access(path, os.W_OK):
        raise UsageError(f"{option} {path}: the file is not writable")
    if not path.exists() and not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(f"{option} {path}: the folder {parent} is not writable")


def _is_special(path: Path) -> bool:
    try:
        return not stat.S_ISREG(os.stat(path).st_mode)
    except OSError:
        return False


@contextmanager
def atomic_output(path: Path, what: str = "file") -> Iterator[IO[str]]:
    """A UTF-8 text stream whose contents become ``path`` only if the block completes."""
    path = Path(path)
    try:
        if _is_special(path):
            flags = os.O_WRONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
            fd = os.open(path, flags)  # a FIFO without a reader fails here instead of blocking
            os.set_blocking(fd, True)
            with open(fd, "w", encoding="utf-8") as stream:
                yield stream
            return
        fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    except OSError as exc:
        raise OutputError(f"cannot write {what} {path}: {exc.strerror or exc}") from None
    tmp = Path(tmp_name)
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.fchmod(fd, 0o666 & ~mask)  # mkstemp's 0600 would outlive the rename
        with open(fd, "w", encoding="utf-8") as stream:
            yield stream
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OutputError(f"cannot write {what} {path}: {exc.strerror or exc}") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
