"""The one reading layer: every byte a user hands htask is bounded here before any parser sees it.

Parsers (PyYAML, JSON, the tokenizer) are written for friendly input; a
hostile file can make them read forever (``/dev/zero``, a FIFO), recurse
until the interpreter gives up, or hand back values no caller expects (lone
surrogates, NUL bytes).  So the rules live in one place and every reader uses
them:

* **Files**: regular files only (a FIFO, a device or a folder is refused
  without blocking: the file is opened non-blocking and checked with
  ``fstat`` before a byte is read), and at most ``limit + 1`` bytes are read,
  so an oversized file is refused after reading one byte past the limit.
* **Encoding**: strict UTF-8.  One UTF-8 byte-order mark at the very start is
  accepted and dropped; a UTF-16/32 mark, or U+FEFF anywhere else, is
  refused.  Control characters other than tab, newline and carriage return
  (NUL included) are refused with their line and column.
* **Text from the command line or a terminal** (already decoded by Python,
  which maps undecodable bytes to lone surrogates): :func:`clean_text`
  replaces those with U+FFFD and says how many it replaced, so output built
  from it is always valid UTF-8.
* **Lines from a stream** (``htask chat``): :func:`read_line` reads at most
  ``limit + 1`` bytes of a line and skips the rest, so a gigabyte without a
  newline costs a bounded amount of memory.

Nesting depth and scalar ranges are checked while a YAML document is composed
(:mod:`htask.core.sourcefile` uses :data:`MAX_DEPTH`, :func:`check_integer`
and :func:`check_float` from here).
"""

from __future__ import annotations

import math
import os
import re
import stat
from typing import BinaryIO

from htask.core.errors import InvalidInput

MAX_FILE_BYTES = 1_000_000
"""The largest recipe or scene file read (the built-in ones are under 10 kB)."""

MAX_DEPTH = 64
"""Deepest nesting of mappings and lists accepted in a user file."""

MAX_INT_DIGITS = 30
"""Integers with more digits are refused before Python converts them (5,000 digits is slow, 4,301 an error)."""

INT_LIMIT = 2**63
"""Integers must lie strictly between -INT_LIMIT and INT_LIMIT (every consumer fits them in a float or C long)."""

MAX_LINE_BYTES = 4096
"""The longest line :func:`read_line` returns whole."""

UTF8_BOM = b"\xef\xbb\xbf"
_OTHER_BOMS = ((b"\x00\x00\xfe\xff", "UTF-32"), (b"\xff\xfe\x00\x00", "UTF-32"),
               (b"\xfe\xff", "UTF-16"), (b"\xff\xfe", "UTF-16"))

# Characters refused in files: C0 controls but tab/LF/CR, DEL, C1 controls but NEL,
# U+FEFF (past the start), U+FFFE/U+FFFF, and lone surrogates.  This is YAML's own
# printable set, so PyYAML never meets a character it would reject without a position.
_REFUSED = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x84\x86-\x9f\ufeff\ufffe\uffff\ud800-\udfff]")
_SURROGATE = re.compile("[\ud800-\udfff]")


class UnreadableInput(InvalidInput):
    """An input refused before parsing; ``line`` and ``col`` (1-based) say where, when known."""

    def __init__(self, source: str, message: str, line: int = 1, col: int = 1) -> None:
        super().__init__(f"{source}: {message}")
        self.source = source
        self.problem = message
        self.line = line
        self.col = col


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a pipe (FIFO)"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bounded(path: str | os.PathLike[str], limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of the regular file at ``path``, refusing anything else or anything over ``limit`` bytes.

    Opened with ``O_NONBLOCK`` so that a FIFO with no writer cannot block the
    open; ``fstat`` on the open descriptor (not the path) decides, so the file
    cannot be swapped between the check and the read.
    """
    shown = os.fspath(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        raise UnreadableInput(shown, f"cannot read file: {exc.strerror or exc}") from None
    except ValueError as exc:  # an embedded NUL in the path itself
        raise UnreadableInput(shown.replace("\0", "\\0"), f"cannot read file: {exc}") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise UnreadableInput(shown, f"cannot read file: it is {_kind(mode)}, not a regular file")
        chunks: list[bytes] = []
        left = limit + 1
        while left > 0:
            try:
                chunk = os.read(fd, min(left, 1 << 20))
            except OSError as exc:
                raise UnreadableInput(shown, f"cannot read file: {exc.strerror or exc}") from None
            if not chunk:
                break
            chunks.append(chunk)
            left -= len(chunk)
    finally:
        os.close(fd)
    raw = b"".join(chunks)
    if len(raw) > limit:
        raise UnreadableInput(shown, f"file is larger than {limit} bytes")
    return raw


def line_col(text: str, index: int) -> tuple[int, int]:
    """1-based line and column of character ``index`` in ``text``."""
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1


def _describe(char: str) -> str:
    if char == "\0":
        return "a NUL byte"
    if char == "\ufeff":
        return "a byte-order mark (U+FEFF) after the start of the file"
    if "\ud800" <= char <= "\udfff":
        return f"a lone surrogate (U+{ord(char):04X})"
    return f"the control character U+{ord(char):04X}"


def decode_strict(raw: bytes, source: str) -> str:
    """``raw`` as text under the rules in the module docstring; :class:`UnreadableInput` saying where not."""
    for bom, name in _OTHER_BOMS:
        if raw.startswith(bom):
            raise UnreadableInput(source, f"file is {name} (byte-order mark); save it as UTF-8")
    if raw.startswith(UTF8_BOM):
        raw = raw[len(UTF8_BOM):]
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        good = raw[:exc.start].decode("utf-8")
        line, col = line_col(good, len(good))
        raise UnreadableInput(source, f"file is not valid UTF-8 (byte 0x{raw[exc.start]:02x})", line, col) from None
    check_characters(text, source)
    return text


def check_characters(text: str, source: str) -> None:
    """Refuse control characters, lone surrogates and stray BOMs in ``text``, with their line and column."""
    bad = _REFUSED.search(text)
    if bad is not None:
        line, col = line_col(text, bad.start())
        raise UnreadableInput(source, f"{_describe(bad.group())} is not allowed", line, col)


def read_text(path: str | os.PathLike[str], limit: int = MAX_FILE_BYTES) -> str:
    """A bounded, strictly decoded user text file (:func:`read_bounded` then :func:`decode_strict`)."""
    return decode_strict(read_bounded(path, limit), os.fspath(path))


def has_surrogates(text: str) -> bool:
    return _SURROGATE.search(text) is not None


def clean_text(text: str) -> tuple[str, int]:
    """``text`` with every lone surrogate replaced by U+FFFD, and how many were replaced.

    Python decodes command-line arguments and undecodable input with
    ``surrogateescape``; such a string cannot be written as UTF-8, so it is
    cleaned once where it enters, and the caller reports the count.
    """
    cleaned, count = _SURROGATE.subn("\ufffd", text)
    return cleaned, count


def check_integer(digits: str) -> str | None:
    """Why the YAML integer text ``digits`` is refused, or None (checked before converting it)."""
    body = digits.lstrip("+-").replace("_", "")
    if len(body) > MAX_INT_DIGITS:
        return f"integer of {len(body)} digits is out of range"
    return None


def check_int_value(value: int) -> str | None:
    """Why the integer ``value`` is refused, or None."""
    if not -INT_LIMIT < value < INT_LIMIT:
        return "integer is out of range (at most 19 digits)"
    return None


def check_float(value: float) -> str | None:
    """Why the number ``value`` is refused (infinite or not a number), or None."""
    if not math.isfinite(value):
        return f"number {value!r} is not finite"
    return None


def read_line(stream: BinaryIO, limit: int = MAX_LINE_BYTES) -> tuple[bytes | None, bool]:
    """One line of ``stream`` (without its newline) and whether it was longer than ``limit`` bytes.

    Returns ``(None, False)`` at end of input.  A long line is cut at ``limit``
    bytes and the rest of it is read and dropped in bounded pieces, so memory
    stays bounded whatever the input.
    """
    line = stream.readline(limit + 1)
    if not line:
        return None, False
    if line.endswith(b"\n"):
        return line[:-1].rstrip(b"\r"), False
    if len(line) <= limit:
        return line, False  # the last line, without a newline
    while True:
        rest = stream.readline(1 << 16)
        if not rest or rest.endswith(b"\n"):
            break
    return line[:limit], True


def read_user_line(stream: object, limit: int = MAX_LINE_BYTES) -> tuple[str | None, str | None]:
    """One line typed or piped by a person: ``(text, problem)``; ``(None, None)`` at end of input.

    Reads bytes from ``stream.buffer`` when there is one (bounded by
    :func:`read_line`), else text from a text stream (tests pass
    ``io.StringIO``), bounded the same way in characters.  Undecodable bytes
    become U+FFFD; ``problem`` then says so, or says the line was too long
    and skipped (``text`` is then ``""``).
    """
    buffer = getattr(stream, "buffer", None)
    if buffer is not None:
        raw, too_long = read_line(buffer, limit)
        if raw is None:
            return None, None
        if too_long:
            return "", f"the line is longer than {limit} bytes; it was skipped"
        text, replaced = clean_text(raw.decode("utf-8", "surrogateescape"))
    else:
        line = stream.readline(limit + 1)  # type: ignore[attr-defined]
        if not line:
            return None, None
        if not line.endswith("\n") and len(line) > limit:
            while True:
                rest = stream.readline(1 << 16)  # type: ignore[attr-defined]
                if not rest or rest.endswith("\n"):
                    break
            return "", f"the line is longer than {limit} characters; it was skipped"
        text, replaced = clean_text(line.rstrip("\r\n"))
    if replaced:
        return text, f"{replaced} undecodable byte(s) in the line replaced with U+FFFD"
    return text, None
