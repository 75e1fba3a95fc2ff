"""``htask chat`` survives bad lines: each is answered with one error line and the next is answered too.

Lines are read with a bound (a gigabyte without a newline costs a few
kilobytes), undecodable bytes become U+FFFD, and ``--json`` prints every turn
as it happens (JSON Lines), errors included.
"""

from __future__ import annotations

import io
import json

import pytest

from htask.core import reading


def test_read_line_is_bounded_and_skips_the_rest():
    class Counting(io.BytesIO):
        largest = 0

        def readline(self, size: int = -1) -> bytes:  # type: ignore[override]
            assert size > 0, "an unbounded readline"
            line = super().readline(size)
            Counting.largest = max(Counting.largest, len(line))
            return line

    stream = Counting(b"x" * 1_000_000 + b"\nnext\n")
    assert reading.read_line(stream, limit=100) == (b"x" * 100, True)
    assert reading.read_line(stream, limit=100) == (b"next", False)
    assert reading.read_line(stream, limit=100) == (None, False)
    assert Counting.largest <= 1 << 16


def test_read_user_line_replaces_undecodable_bytes():
    stream = io.TextIOWrapper(io.BytesIO(b"tea \xff please\r\n" + b"y" * 50 + b"\nlast"), encoding="utf-8")
    assert reading.read_user_line(stream, limit=20) == ("tea \ufffd please", "1 undecodable byte(s) in the line replaced with U+FFFD")
    assert reading.read_user_line(stream, limit=20) == ("", "the line is longer than 20 bytes; it was skipped")
    assert reading.read_user_line(stream, limit=20) == ("last", None)
    assert reading.read_user_line(stream, limit=20) == (None, None)
    text = io.StringIO("z" * 30 + "\nok\n")  # a text stream (no .buffer) is bounded the same way
    assert reading.read_user_line(text, limit=20)[1] == "the line is longer than 20 characters; it was skipped"
    assert reading.read_user_line(text, limit=20) == ("ok", None)


@pytest.fixture
def chat_bytes(cli, request, monkeypatch):
    from _store_access import store_location

    location = store_location(request, "wordnet")

    def run(data: bytes, *options: str):
        monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(data), encoding="utf-8"))
        return cli("chat", "--robot", "none", "--store", location, *options)

    return run


BAD_LINES = {
    "control_characters": b"\x01\x02\x03\x07\x1b",
    "over_1000_characters": b"tea " * 300,
    "over_the_line_bound": b"x" * (reading.MAX_LINE_BYTES + 10),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(BAD_LINES))
def test_a_bad_line_is_answered_and_the_next_line_too(chat_bytes, case):
    # --policy paper always acts on the best object, so the answer to the next line does not hang on calibration
    result = chat_bytes(BAD_LINES[case] + b"\nI want to make a sandwich\n", "--policy", "paper")
    assert result.code == 0, result.stderr
    assert "Traceback" not in result.stderr
    errors = [line for line in result.stderr.splitlines() if "htask: error:" in line]
    assert len(errors) == 1
    assert "robot> I'll make you a sandwich." in result.stdout


@pytest.mark.slow
def test_json_lines_carry_every_turn_and_the_errors(chat_bytes):
    data = b"\x01\x02\n" + b"I want to make a sandwich \xff\n" + b"q" * (reading.MAX_LINE_BYTES + 1) + b"\nbye\n"
    result = chat_bytes(data, "--json")
    assert result.code == 0, result.stderr
    result.stdout.encode("utf-8")  # valid UTF-8 throughout
    lines = [json.loads(line) for line in result.stdout.splitlines()]
    assert [line["kind"] for line in lines] == ["session", "error", "turn", "error", "turn"]
    assert lines[2]["replies"][0]["skill"] == "sandwich"
    assert "\ufffd" in lines[2]["heard"] and "undecodable" in lines[2]["note"]
    assert "longer than" in lines[3]["error"]
    assert lines[4]["replies"][0]["text"] == "Goodbye."
