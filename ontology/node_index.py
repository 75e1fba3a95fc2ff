"""IRI <-> row number of a walk graph's nodes, read straight from memory-mapped arrays.

A walk graph has three quarters of a million nodes.  As a Python dict their
index costs 0.4 s to build and 0.15 s more to split out of the cache file in
every process, though a remark looks up a handful of IRIs.  Here the IRIs stay
one UTF-8 blob with an offsets array (row ``i`` is ``blob[offsets[i]:offsets[i+1]]``)
and a permutation that sorts them, so a lookup is a binary search of about
twenty comparisons, and nothing is decoded that is not asked for.  UTF-8 byte
order is code point order, so the permutation is the order of ``sorted(iris)``.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np


class NodeIndex(Mapping[str, int]):
    """A read-only ``{iri: row}`` over (blob, offsets, sorted order) arrays."""

    def __init__(self, blob: np.ndarray, offsets: np.ndarray, order: np.ndarray) -> None:
        import numpy as np

        # Plain ndarray views of the (memory-mapped) arrays: still no copy, but an element or a
        # slice of a np.memmap goes through Python-level hooks, ten times slower per lookup.
        self.blob, self.offsets, self.order = np.asarray(blob), np.asarray(offsets), np.asarray(order)
        self._size = len(offsets) - 1
        # The binary search reads them through memoryviews (still no copy): an element is a plain int
        # and a slice's bytes one C call, where numpy's scalars and slices cost about five times more.
        self._blob_view = memoryview(np.ascontiguousarray(self.blob, dtype=np.uint8)).cast("B")
        self._offsets_view = memoryview(np.ascontiguousarray(self.offsets, dtype=np.int64)).cast("B").cast("q")
        self._order_view = memoryview(np.ascontiguousarray(self.order, dtype=np.int64)).cast("B").cast("q")

    @classmethod
    def from_names(cls, names: list[str]) -> NodeIndex:
        """The arrays for ``names`` (row ``i`` is ``names[i]``)."""
        import numpy as np

        encoded = [n.encode("utf-8") for n in names]
        offsets = np.zeros(len(encoded) + 1, dtype=np.int64)
        offsets[1:] = np.cumsum([len(e) for e in encoded])
        blob = np.frombuffer(b"".join(encoded), dtype=np.uint8) if encoded else np.zeros(0, dtype=np.uint8)
        order = np.array(sorted(range(len(encoded)), key=encoded.__getitem__), dtype=np.int64)
        return cls(blob, offsets, order)

    def _bytes(self, row: int) -> bytes:
        offsets = self._offsets_view
        return self._blob_view[offsets[row]:offsets[row + 1]].tobytes()

    def name(self, row: int) -> str:
        """The IRI of row ``row``."""
        return self._bytes(row).decode("utf-8")

    def get(self, iri: str, default: int | None = None) -> int | None:  # type: ignore[override]
        key = iri.encode("utf-8")
        blob, offsets, order = self._blob_view, self._offsets_view, self._order_view
        low, high = 0, self._size
        while low < high:
            middle = (low + high) // 2
            row = order[middle]
            if blob[offsets[row]:offsets[row + 1]].tobytes() < key:
                low = middle + 1
            else:
                high = middle
        if low < self._size and self._bytes(order[low]) == key:
            return order[low]
        return default

    def __getitem__(self, iri: str) -> int:
        row = self.get(iri)
        if row is None:
            raise KeyError(iri)
        return row

    def __contains__(self, iri: object) -> bool:
        return isinstance(iri, str) and self.get(iri) is not None

    def __len__(self) -> int:
        return self._size

    def __iter__(self) -> Iterator[str]:
        """IRIs in row order (decodes every one: for whole-graph work, not per remark)."""
        text = self.blob.tobytes()
        offsets = self.offsets.tolist()
        return (text[offsets[i]:offsets[i + 1]].decode("utf-8") for i in range(self._size))
