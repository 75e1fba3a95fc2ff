"""What the activation-spreading executor says while it runs: a stream of events.

The executor never prints.  Every change of a node's state (per robot), every
claim, start and end of an action is one :class:`Event`; tracing (JSONL),
the stage display (the paper's Fig. 5) and logging are consumers of that stream,
so adding a view never means touching the spreading code.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Callable, Iterable

Value = float | bool | str | None

SKILL_NODE = "skill"
"""Key of the SkillNode above all skills (tree nodes are keyed by their node id)."""

# Fields of per-robot node state (the paper's four, plus failure so fallback is visible).
LEVEL = "level"
POTENTIAL = "potential"
ACTIVE = "active"
DONE = "done"
FAILED = "failed"
STATE_FIELDS = (LEVEL, POTENTIAL, ACTIVE, DONE, FAILED)

# Team-wide fields (shared by every robot's copy, like the peer messages of the
# distributed architecture): who claimed a leaf, the leaf's run status, an OR's choice.
CLAIMED = "claimed"
STATUS = "status"
COMMITTED = "committed"
RUN = "run"  # node SKILL_NODE: "running" -> "succeeded" / "failed"

# Leaf run statuses.
PENDING = "pending"
RUNNING = "running"
SUCCEEDED = "succeeded"
FAILED_STATUS = "failed"


@dataclass(frozen=True)
class Event:
    """One change: ``field`` of ``node`` went from ``old`` to ``new`` at simulated ``time``.

    ``robot`` is the robot whose state copy changed, or the robot acting for
    team-wide fields; ``None`` where no robot is involved.  ``cycle`` is the
    executor tick the change happened in, so consumers can group stages.
    ``reason`` carries a failure kind (``unreachable``, ``infeasible``, ...).
    """

    node: str
    robot: str | None
    field: str
    old: Value
    new: Value
    time: float
    cycle: int = 0
    reason: str | None = None

    def to_dict(self) -> dict[str, Value | int]:
        doc: dict[str, Value | int] = {
            "cycle": self.cycle,
            "time": _round(self.time),
            "node": self.node,
            "robot": self.robot,
            "field": self.field,
            "old": _round(self.old),
            "new": _round(self.new),
        }
        if self.reason is not None:
            doc["reason"] = self.reason
        return doc


def _round(value: Value) -> Value:
    """Floats are rounded so that traces and golden files do not depend on the last ulp."""
    if isinstance(value, float) and not isinstance(value, bool):
        return round(value, 6)
    return value


EventConsumer = Callable[[Event], None]


class JsonlTrace:
    """Consumer writing one JSON object per event and line (``htask run --trace``)."""

    def __init__(self, stream: IO[str]) -> None:
        self._stream = stream

    def __call__(self, event: Event) -> None:
        self._stream.write(json.dumps(event.to_dict(), ensure_ascii=False))
        self._stream.write("\n")


def write_trace(events: Iterable[Event], path: Path) -> int:
    """Write ``events`` to ``path`` as JSONL; returns how many were written.

    Written whole or not at all (:func:`htask.core.writing.atomic_output`);
    a failure is an :class:`~htask.core.errors.OutputError`.
    """
    from htask.core.writing import atomic_output

    count = 0
    with atomic_output(Path(path), "the trace") as stream:
        trace = JsonlTrace(stream)
        for event in events:
            trace(event)
            count += 1
    return count


class LogEvents:
    """Consumer sending team-wide events (claims, starts, ends, OR choices) to ``logging``.

    Per-robot state changes go at DEBUG, so ordinary logs show what the robots did.
    """

    def __init__(self, logger: logging.Logger | None = None) -> None:
        self._log = logger or logging.getLogger("htask.executor")

    def __call__(self, event: Event) -> None:
        level = logging.DEBUG if event.field in STATE_FIELDS else logging.INFO
        self._log.log(
            level, "t=%.3f tick %d %s %s %s: %r -> %r%s", event.time, event.cycle, event.node,
            event.robot or "-", event.field, event.old, event.new, f" ({event.reason})" if event.reason else "",
        )
