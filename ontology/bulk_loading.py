"""Feed N-Triples text into Oxigraph while the next piece is still being written.

A build's time splits about evenly between Python, which writes the triples
(NLTK's parse of WordNet, ConceptNet's rows, the walk graph's tap), and
Oxigraph's bulk loader, which parses and indexes them in Rust.  The loader
releases the interpreter lock, so the two can run at once on two cores:
here a second thread writes the pieces and this one loads them.  The order of
the pieces, and so the store, is the same as a one-thread load.
"""

from __future__ import annotations

import itertools
import queue
import threading
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    import pyoxigraph

_END = object()
_WAIT_S = 0.1  # how often a blocked writer checks whether the loader gave up
_ABANDON_S = 2.0  # after a failed load, how long to wait for a writer busy with other work


def pieces(chunks: Iterator[str], per_piece: int) -> Iterator[bytes]:
    """``per_piece`` chunks at a time, as UTF-8 bytes.

    One bulk load of everything buffers over a gigabyte inside Oxigraph;
    pieces of a few hundred thousand triples keep the peak well under that at
    the same speed (each piece becomes its own sorted files, merged by RocksDB
    later).
    """
    while True:
        piece = "".join(itertools.islice(chunks, per_piece))
        if not piece:
            return
        yield piece.encode("utf-8")


def then(action: Callable[[], None]) -> Iterator[bytes]:
    """No pieces; ``action`` runs when the writer reaches this point of the stream.

    Put last, it does Python work while Oxigraph still loads the pieces queued
    before it: the two overlap as the writing and loading do.
    """
    action()
    yield from ()


def load_overlapped(db: pyoxigraph.Store, made: Iterator[bytes], depth: int = 2) -> None:
    """Bulk-load every piece of ``made``, producing them in a second thread.

    At most ``depth`` pieces wait between the threads, which bounds memory.
    An exception in the writer (a corrupt source) is raised here, as it would
    be without the thread; an exception here (a full disk, Ctrl-C) stops the
    writer at its next piece before this returns.
    """
    import pyoxigraph as ox

    waiting: queue.Queue[object] = queue.Queue(maxsize=depth)
    stop = threading.Event()
    failures: list[BaseException] = []

    def hand_over(item: object) -> bool:
        while not stop.is_set():
            try:
                waiting.put(item, timeout=_WAIT_S)
                return True
            except queue.Full:
                continue
        return False

    def write() -> None:
        try:
            for piece in made:
                if not hand_over(piece):
                    return
        except BaseException as exc:  # handed to the loading thread, which raises it
            failures.append(exc)
        hand_over(_END)

    writer = threading.Thread(target=write, name="htask-ntriples-writer", daemon=True)
    writer.start()
    loaded = False
    try:
        while True:
            item = waiting.get()
            if item is _END:
                break
            db.bulk_load(item, ox.RdfFormat.N_TRIPLES)
        loaded = True
    finally:
        stop.set()
        # A writer between pieces stops at once; one inside a long step (a ``then`` action)
        # is left to finish alone after a failure, a daemon that holds nothing of the store.
        writer.join(None if loaded else _ABANDON_S)
    if failures:
        raise failures[0]
