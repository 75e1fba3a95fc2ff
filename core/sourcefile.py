"""Load a YAML file users write, keeping where every value came from.

Recipes and scenes are validated completely before anything is built from them
(the BehaviorTree.CPP rule), and every problem is reported as
``path:line:col: error: message``.  To do that the validator needs the source
position of each key and value, which plain ``yaml.safe_load`` throws away.

Safety: the file is size-capped, and YAML anchors/aliases are refused outright.
An alias bomb ("billion laughs") only explodes when aliases are expanded; the
composer shares alias nodes, so composing is linear in the file size, and we
stop at the first alias before any expansion happens.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

import yaml

MAX_FILE_BYTES = 1_000_000
MAX_NODES = 200_000

Pointer = tuple[str | int, ...]
"""Path of a value inside the document: mapping keys and sequence indexes."""


@dataclass(frozen=True)
class Position:
    line: int  # 1-based
    col: int  # 1-based


@dataclass(frozen=True)
class Diagnostic:
    """One problem in a user file, printable as one line."""

    path: str
    position: Position
    message: str
    severity: str = "error"

    def __str__(self) -> str:
        return f"{self.path}:{self.position.line}:{self.position.col}: {self.severity}: {self.message}"


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """A ' (did you mean ...?)' suffix for a misspelt key or value, or ''."""
    close = difflib.get_close_matches(str(word), sorted(set(choices)), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


@dataclass
class SourceDocument:
    """A parsed YAML document plus the positions of its keys and values."""

    path: str
    data: Any
    value_positions: dict[Pointer, Position] = field(default_factory=dict)
    key_positions: dict[Pointer, Position] = field(default_factory=dict)

    def where(self, pointer: Pointer, *, key: bool = False) -> Position:
        """Position of the value (or its key) at ``pointer``; falls back to the nearest parent."""
        table = self.key_positions if key else self.value_positions
        probe = tuple(pointer)
        while probe:
            if probe in table:
                return table[probe]
            if probe in self.value_positions:
                return self.value_positions[probe]
            probe = probe[:-1]
        return self.value_positions.get((), Position(1, 1))

    def error(self, pointer: Pointer, message: str, *, key: bool = False) -> Diagnostic:
        return Diagnostic(self.path, self.where(pointer, key=key), message)


class SourceError(Exception):
    """The file cannot be parsed at all; carries the one diagnostic saying why."""

    def __init__(self, diagnostic: Diagnostic) -> None:
        super().__init__(str(diagnostic))
        self.diagnostic = diagnostic


def _position(mark: yaml.Mark | None) -> Position:
    if mark is None:
        return Position(1, 1)
    return Position(mark.line + 1, mark.column + 1)


class _Converter:
    """Turns composed YAML nodes into plain Python values, recording positions."""

    def __init__(self, path: str) -> None:
        self.path = path
        self.values: dict[Pointer, Position] = {}
        self.keys: dict[Pointer, Position] = {}
        self.count = 0
        self._scalar_loader = yaml.SafeLoader("")

    def fail(self, node: yaml.Node, message: str) -> SourceError:
        return SourceError(Diagnostic(self.path, _position(node.start_mark), message))

    def convert(self, node: yaml.Node, pointer: Pointer) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise self.fail(node, f"document has more than {MAX_NODES} nodes")
        if len(pointer) > 64:
            raise self.fail(node, "document is nested more than 64 levels deep")
        self.values[pointer] = _position(node.start_mark)
        if isinstance(node, yaml.MappingNode):
            result: dict[Any, Any] = {}
            for key_node, value_node in node.value:
                if not isinstance(key_node, yaml.ScalarNode):
                    raise self.fail(key_node, "mapping keys must be plain scalars")
                key = self._scalar(key_node)
                if key in result:
                    raise self.fail(key_node, f"duplicate key '{key}'")
                child = pointer + (key,)
                self.keys[child] = _position(key_node.start_mark)
                result[key] = self.convert(value_node, child)
            return result
        if isinstance(node, yaml.SequenceNode):
            return [self.convert(item, pointer + (index,)) for index, item in enumerate(node.value)]
        return self._scalar(node)

    def _scalar(self, node: yaml.ScalarNode) -> Any:
        try:
            return self._scalar_loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise self.fail(node, f"cannot read value: {exc.problem}") from None


class _NoAliasComposer(yaml.SafeLoader):
    """A SafeLoader that refuses anchors and aliases before expanding anything."""

    def compose_node(self, parent, index):  # type: ignore[no-untyped-def]
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise SourceError(
                Diagnostic(self._htask_path, _position(event.start_mark),
                           "YAML aliases ('*name') are not allowed in htask files")
            )
        event = self.peek_event()
        anchor = getattr(event, "anchor", None)
        if anchor is not None:
            raise SourceError(
                Diagnostic(self._htask_path, _position(event.start_mark),
                           "YAML anchors ('&name') are not allowed in htask files")
            )
        return super().compose_node(parent, index)


def parse_yaml(text: str, path: str) -> SourceDocument:
    """Parse ``text`` (the contents of ``path``) into a :class:`SourceDocument`.

    Raises :class:`SourceError` for syntax errors, aliases and oversized input.
    """
    if len(text.encode("utf-8", errors="replace")) > MAX_FILE_BYTES:
        raise SourceError(Diagnostic(path, Position(1, 1), f"file is larger than {MAX_FILE_BYTES} bytes"))
    loader = _NoAliasComposer(text)
    loader._htask_path = path  # type: ignore[attr-defined]
    try:
        node = loader.get_single_node()
    except SourceError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "invalid YAML"
        raise SourceError(Diagnostic(path, _position(mark), f"YAML syntax: {problem}")) from None
    except yaml.YAMLError as exc:
        raise SourceError(Diagnostic(path, Position(1, 1), f"YAML syntax: {exc}")) from None
    finally:
        loader.dispose()
    if node is None:
        return SourceDocument(path, None, {(): Position(1, 1)}, {})
    converter = _Converter(path)
    data = converter.convert(node, ())
    return SourceDocument(path, data, converter.values, converter.keys)


def read_yaml(path: Path | str) -> SourceDocument:
    """Read and parse a user YAML file; unreadable files become a :class:`SourceError`."""
    shown = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise SourceError(Diagnostic(shown, Position(1, 1), f"cannot read file: {exc.strerror}")) from None
    if len(raw) > MAX_FILE_BYTES:
        raise SourceError(Diagnostic(shown, Position(1, 1), f"file is larger than {MAX_FILE_BYTES} bytes"))
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SourceError(Diagnostic(shown, Position(1, 1), f"file is not UTF-8 (byte {exc.start})")) from None
    return parse_yaml(text, shown)
