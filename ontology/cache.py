"""The one way a store's derived caches are read, written and remembered.

A derived cache (the walk graph, the item fields, the chance background, the
synset pointer arrays) is a pure function of the store, named by the store's
manifest key (:mod:`htask.ontology.derived` names and prunes them).  So every
cache is loaded the same way, here: from this process's memo, else from its
file, else built and written; a file is written aside and renamed into place
whole, so a reader never sees half of one and two processes writing the same
cache both leave a good file.  An unreadable file is rebuilt, never an error.

Two layouts: one ``.npz`` of arrays, or (for the walk graph, whose arrays are
memory-mapped) a folder of ``.npy`` files.
"""

from __future__ import annotations

import os
import shutil
import zipfile
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Generic, TypeVar

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

    from htask.ontology.store import SemanticMemory

T = TypeVar("T")

_UNREADABLE = (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile)
"""What a damaged, truncated or foreign cache file raises when read."""


def _temporary(path: Path) -> Path:
    """Where ``path`` is written before it is renamed into place (``htask ontology gc`` removes
    leftovers: ``.tmp`` in the name)."""
    return path.with_name(f".{path.name}.{os.getpid()}.tmp")


def read_arrays(path: Path, names: Sequence[str]) -> dict[str, np.ndarray] | None:
    """The named arrays of the ``.npz`` at ``path``, loaded; None when it is missing or unreadable."""
    import numpy as np

    def load() -> dict[str, np.ndarray]:
        with np.load(path, allow_pickle=False) as data:
            return {name: data[name] for name in names}

    return _unless_unreadable(load) if path.exists() else None


def _unless_unreadable(load: Callable[[], T]) -> T | None:
    """``load()``, or None when the file it reads is damaged, truncated or foreign."""
    try:
        return load()
    except _UNREADABLE:
        return None


def write_arrays(path: Path, arrays: Mapping[str, Any]) -> None:
    """Write ``arrays`` as one ``.npz`` at ``path``, whole or not at all."""
    import numpy as np

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as handle:
            np.savez(handle, **{name: np.asarray(array) for name, array in arrays.items()})

    _write_whole(path, write)


def read_array_folder(path: Path, names: Sequence[str]) -> dict[str, np.ndarray] | None:
    """The named ``.npy`` arrays of the folder ``path``, memory-mapped (pages are read as they are touched)."""
    import numpy as np

    return _unless_unreadable(lambda: {name: np.load(path / f"{name}.npy", mmap_mode="r", allow_pickle=False)
                                       for name in names})


def write_array_folder(path: Path, arrays: Mapping[str, Any]) -> None:
    """Write ``arrays`` as a folder of ``.npy`` files at ``path``, renamed into place whole."""
    import numpy as np

    def write(tmp: Path) -> None:
        tmp.mkdir()
        for name, array in arrays.items():
            np.save(tmp / f"{name}.npy", np.asarray(array), allow_pickle=False)

    _write_whole(path, write)


def _write_whole(path: Path, write: Callable[[Path], None]) -> None:
    """``write`` into a temporary beside ``path``, then rename it into place; on failure nothing is left.

    A rename that fails because another process put the same cache there first
    (a folder cannot replace a folder) leaves theirs: it holds the same data.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temporary(path)
    remove(tmp)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException as exc:
        remove(tmp)
        if isinstance(exc, OSError) and path.exists():
            return
        raise


def remove(path: Path) -> None:
    """Delete a cache file or array folder (missing is fine)."""
    if path.is_dir():
        shutil.rmtree(path, ignore_errors=True)
    else:
        path.unlink(missing_ok=True)


class Memo(Generic[T]):
    """What this process has loaded, by cache path: a file never changes once written (its name
    carries the store's key), so a process that opens the same store again need not reread it.

    ``keep`` bounds how many are held (the walk graph is large: one at a time).
    """

    def __init__(self, keep: int | None = None) -> None:
        self.keep = keep
        self._held: dict[Path, T] = {}

    def get(self, path: Path) -> T | None:
        return self._held.get(path)

    def put(self, path: Path, value: T) -> None:
        if self.keep is not None and len(self._held) >= self.keep:
            self._held.clear()
        self._held[path] = value

    def clear(self) -> None:
        self._held.clear()


def load_derived(memory: SemanticMemory, locate: Callable[[], Path], read: Callable[[Path], T | None],
                 build: Callable[[], T], write: Callable[[T, Path], None], *, name: str | None = None,
                 memo: Memo[T] | None = None, usable: Callable[[T], bool] = lambda _: True) -> T:
    """A derived cache of ``memory``: from the open store (under ``name``), this process (``memo``),
    the file at ``locate()`` (when ``usable``), or built and written.

    ``locate`` is only called when the open store does not hold the cache
    already: a file's name hashes the store's key and joins the cache folder,
    about 40 microseconds, and a remark asks for the walk graph once per word.
    ``read`` returns None for a missing or unreadable file; ``build`` may take
    seconds (callers wrap it in a progress stage).
    """
    found = memory.cache.get(name) if name is not None else None
    if found is not None:
        return found
    path = locate()
    found = memo.get(path) if memo is not None else None
    if found is None:
        found = read(path)
        if found is None or not usable(found):
            found = build()
            write(found, path)
        if memo is not None:
            memo.put(path, found)
    if name is not None:
        memory.cache[name] = found
    return found
