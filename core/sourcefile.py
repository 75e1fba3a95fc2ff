"""Load a YAML file users write, keeping where every value came from.

Recipes and scenes are validated completely before anything is built from them
(the BehaviorTree.CPP rule), and every problem is reported as
``path:line:col: error: message``.  To do that the validator needs the source
position of each key and value, which plain ``yaml.safe_load`` throws away.

Safety: the bytes are read through :mod:`htask.core.reading` (regular files
only, size-capped, strict UTF-8, no control characters); nesting is refused
while composing, and every scalar is checked for type and range.  YAML
anchors/aliases are refused outright.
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

from htask.core import reading
from htask.core.errors import single_line
from htask.core.reading import MAX_DEPTH, MAX_FILE_BYTES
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
        return single_line(f"{self.path}:{self.position.line}:{self.position.col}: {self.severity}: {self.message}")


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
    """Turns composed YAML nodes into plain Python values, recording positions.

    Only plain values come out: str, int, float, bool, None, list and dict.
    Every scalar is checked here (tag, range, characters), so no caller ever
    sees a date, a 5,000-digit integer, an infinity or a lone surrogate.
    """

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
        if len(pointer) > MAX_DEPTH:
            raise self.fail(node, f"document is nested more than {MAX_DEPTH} levels deep")
        self.values[pointer] = _position(node.start_mark)
        if isinstance(node, yaml.MappingNode):
            if node.tag != _MAP_TAG:
                raise self.fail(node, f"YAML tag {node.tag!r} is not allowed in htask files")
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
            if node.tag != _SEQ_TAG:
                raise self.fail(node, f"YAML tag {node.tag!r} is not allowed in htask files")
            return [self.convert(item, pointer + (index,)) for index, item in enumerate(node.value)]
        return self._scalar(node)

    def _scalar(self, node: yaml.ScalarNode) -> Any:
        if node.tag not in _SCALAR_TAGS:
            raise self.fail(node, f"YAML tag {node.tag!r} is not allowed in htask files (quote the value to make it text)")
        if node.tag == _INT_TAG:
            why = reading.check_integer(node.value)
            if why is not None:
                raise self.fail(node, why)
        try:
            value = self._scalar_loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise self.fail(node, f"cannot read value: {exc.problem}") from None
        except (ValueError, OverflowError, TypeError, IndexError):
            kind = node.tag.rsplit(":", 1)[-1]
            raise self.fail(node, f"cannot read value: {_shown(node.value)} is not a valid {kind}") from None
        if isinstance(value, bool) or value is None:
            return value
        if isinstance(value, int):
            why = reading.check_int_value(value)
        elif isinstance(value, float):
            why = reading.check_float(value)
        elif isinstance(value, str):
            why = _text_problem(value)
        else:  # pragma: no cover - the tag check above admits nothing else
            why = f"unsupported value of type {type(value).__name__}"
        if why is not None:
            raise self.fail(node, why)
        return value


_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"
_INT_TAG = "tag:yaml.org,2002:int"
_SCALAR_TAGS = frozenset(f"tag:yaml.org,2002:{name}" for name in ("str", "int", "float", "bool", "null"))


def _shown(text: str) -> str:
    """A scalar's text for a message: repr, cut short, never a lone surrogate."""
    cleaned, _ = reading.clean_text(text)
    return repr(cleaned if len(cleaned) <= 40 else cleaned[:37] + "...")


def _text_problem(value: str) -> str | None:
    """Why a string value (after YAML escapes such as \\0 or \\ud800) is refused, or None."""
    try:
        reading.check_characters(value, "")
    except reading.UnreadableInput as exc:
        return f"text value contains {exc.problem.replace(' is not allowed', '')}, which is not allowed"
    return None


class _NoAliasComposer(yaml.SafeLoader):
    """A SafeLoader that refuses anchors and aliases before expanding anything, and deep nesting while composing.

    PyYAML composes recursively (one Python frame per level), so the depth is
    counted on the way down and the document refused at ``MAX_DEPTH`` levels,
    long before the interpreter's recursion limit.  Dates are not resolved
    implicitly (YAML 1.2 has no timestamp type): ``2001-13-45`` is text.
    """

    yaml_implicit_resolvers = {
        first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:timestamp"]
        for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }

    _htask_path = ""
    _htask_depth = 0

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
        if self._htask_depth > MAX_DEPTH:
            raise SourceError(Diagnostic(self._htask_path, _position(event.start_mark),
                                         f"document is nested more than {MAX_DEPTH} levels deep"))
        self._htask_depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._htask_depth -= 1


def parse_yaml(text: str, path: str) -> SourceDocument:
    """Parse ``text`` (the contents of ``path``) into a :class:`SourceDocument`.

    Raises :class:`SourceError` for syntax errors, aliases, oversized input,
    refused characters, nesting and values (see :mod:`htask.core.reading`).
    A leading byte-order mark is dropped, as :func:`read_yaml` does.
    """
    if len(text) > MAX_FILE_BYTES or len(text.encode("utf-8", errors="replace")) > MAX_FILE_BYTES:
        raise SourceError(Diagnostic(path, Position(1, 1), f"file is larger than {MAX_FILE_BYTES} bytes"))
    if text.startswith("\ufeff"):
        text = text[1:]
    try:
        reading.check_characters(text, path)
    except reading.UnreadableInput as exc:
        raise _source_error(exc) from None
    try:
        loader = _NoAliasComposer(text)
        loader._htask_path = path
        try:
            node = loader.get_single_node()
        finally:
            loader.dispose()
    except SourceError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "invalid YAML"
        raise SourceError(Diagnostic(path, _position(mark), f"YAML syntax: {problem}")) from None
    except yaml.YAMLError as exc:
        raise SourceError(Diagnostic(path, Position(1, 1), f"YAML syntax: {exc}")) from None
    if node is None:
        return SourceDocument(path, None, {(): Position(1, 1)}, {})
    converter = _Converter(path)
    data = converter.convert(node, ())
    return SourceDocument(path, data, converter.values, converter.keys)


def _source_error(exc: reading.UnreadableInput) -> SourceError:
    return SourceError(Diagnostic(exc.source, Position(exc.line, exc.col), exc.problem))


def read_yaml(path: Path | str) -> SourceDocument:
    """Read and parse a user YAML file through the reading layer; any refusal becomes a :class:`SourceError`."""
    shown = str(path)
    try:
        text = reading.read_text(path, MAX_FILE_BYTES)
    except reading.UnreadableInput as exc:
        raise _source_error(exc) from None
    return parse_yaml(text, shown)
