"""The overlapped bulk load: same store as a plain load, and failures on either side stop both threads."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import pyoxigraph as ox
import pytest

from htask.ontology import bulk_loading


def _chunks(n: int) -> Iterator[str]:
    for i in range(n):
        yield f'<http://example.org/s{i}> <http://example.org/p{i % 3}> "o{i} \\u00e9" .\n'


def _writer_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name == "htask-ntriples-writer"]


def test_pieces_group_chunks_and_keep_every_line() -> None:
    made = list(bulk_loading.pieces(_chunks(10), per_piece=4))
    assert [piece.count(b"\n") for piece in made] == [4, 4, 2]
    assert b"".join(made).decode() == "".join(_chunks(10))


def test_overlapped_load_stores_what_a_plain_load_stores(tmp_path) -> None:
    plain, overlapped = ox.Store(str(tmp_path / "a")), ox.Store(str(tmp_path / "b"))
    plain.bulk_load("".join(_chunks(5000)).encode(), ox.RdfFormat.N_TRIPLES)
    bulk_loading.load_overlapped(overlapped, bulk_loading.pieces(_chunks(5000), per_piece=700), depth=1)
    assert len(overlapped) == 5000
    assert set(overlapped) == set(plain)


def test_a_failing_source_is_raised_in_the_loading_thread(tmp_path) -> None:
    def corrupt() -> Iterator[bytes]:
        yield b"<http://example.org/a> <http://example.org/b> <http://example.org/c> .\n"
        raise ValueError("row 2 is truncated")

    with pytest.raises(ValueError, match="row 2 is truncated"):
        bulk_loading.load_overlapped(ox.Store(str(tmp_path / "db")), corrupt())
    assert not _writer_threads()


def test_a_failing_load_stops_the_writer(tmp_path) -> None:
    written: list[int] = []

    def endless() -> Iterator[bytes]:
        i = 0
        while True:
            written.append(i)
            yield b"this is not N-Triples\n" if i == 3 else f"<http://example.org/{i}> <http://example.org/p> \"x\" .\n".encode()
            i += 1

    with pytest.raises(SyntaxError):
        bulk_loading.load_overlapped(ox.Store(str(tmp_path / "db")), endless(), depth=2)
    assert not _writer_threads()
    assert len(written) < 10  # it stopped within the queue's depth, instead of writing forever


def test_then_runs_its_action_in_order_while_earlier_pieces_still_load(tmp_path) -> None:
    order: list[str] = []

    def piece_source() -> Iterator[bytes]:
        for i in range(3):
            order.append(f"piece {i}")
            yield f"<http://example.org/{i}> <http://example.org/p> \"x\" .\n".encode()

    def action() -> None:
        order.append("action")

    import itertools

    db = ox.Store(str(tmp_path / "db"))
    bulk_loading.load_overlapped(db, itertools.chain(piece_source(), bulk_loading.then(action)))
    assert order == ["piece 0", "piece 1", "piece 2", "action"]
    assert len(db) == 3
