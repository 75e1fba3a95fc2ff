"""What the activation-spreading executor says while it runs: a stream of events.

The executor never prints.  Every change of a node's state (per robot), every
claim, start and end of an action is one :class:`Event`; tracing (JSONL),
the stage display (the paper's Fig. 5) and logging are consumers of that stream,
so adding a view never means touching the spreading code.

Events are also the only way a run's outcome leaves it: the run's start carries
a :class:`RunStarted` (skill, robots), each action's end carries its
:class:`~htask.recipes.team.Finished` (outcome, message, details), and a physics
run closes with one :data:`ACCOUNT` event carrying the world's
:class:`WorldAccount` (moved objects, limit checks, times).
:class:`htask.recipes.report.RunReport` is built from this stream alone.
A payload is for consumers in the process; :meth:`Event.to_dict` (the trace
and the ``events`` of ``--json``) writes the change only.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Callable, Iterable, Union

from htask.recipes.team import Finished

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
ACCOUNT = "account"
"""Field of the one event a physics run closes with (node SKILL_NODE, payload a
:class:`WorldAccount`): what the world says happened.  It is not a state change,
so traces and the ``events`` of ``--json`` leave it out (:func:`traced`)."""

# Leaf run statuses.
PENDING = "pending"
RUNNING = "running"
SUCCEEDED = "succeeded"
FAILED_STATUS = "failed"


@dataclass(frozen=True)
class RunStarted:
    """Payload of the run's first event: which skill runs, on which robots."""

    skill: str
    robots: tuple[str, ...]


@dataclass(frozen=True)
class WorldAccount:
    """Payload of a physics run's :data:`ACCOUNT` event: the simulator's own account of the run.

    ``moved_objects`` comes from ground truth (an object whose centre shifted
    more than the disturbance tolerance); ``faults`` and ``recording`` are None
    when the run had none.
    """

    moved_objects: tuple[str, ...]
    limit_violations: int
    sim_time_s: float
    wall_time_s: float
    arm_proximity_events: int
    min_arm_distance_m: float | None
    faults: tuple[tuple[str, float], ...] | None = None
    recording: tuple[int, float] | None = None


Payload = Union[RunStarted, Finished, WorldAccount]


@dataclass(frozen=True)
class Event:
    """One change: ``field`` of ``node`` went from ``old`` to ``new`` at simulated ``time``.

    ``robot`` is the robot whose state copy changed, or the robot acting for
    team-wide fields; ``None`` where no robot is involved.  ``tick`` is the
    executor tick the change happened in, so consumers can group stages
    (written ``"cycle"`` in traces and ``--json``, the format's name for it).
    ``reason`` carries a failure kind (``unreachable``, ``infeasible``, ...).
    ``payload`` carries what the change means beyond its value (module docstring).
    """

    node: str
    robot: str | None
    field: str
    old: Value
    new: Value
    time: float
    tick: int = 0
    reason: str | None = None
    payload: Payload | None = field(default=None, compare=False)

    def to_dict(self) -> dict[str, Value | int]:
        doc: dict[str, Value | int] = {
            "cycle": self.tick,  # the trace format's key for the tick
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


def traced(events: Iterable[Event]) -> list[Event]:
    """The state changes among ``events``: what a trace and ``--json``'s ``events`` list."""
    return [event for event in events if event.field != ACCOUNT]


class JsonlTrace:
    """Consumer writing one JSON object per event and line (``htask run --trace``)."""

    def __init__(self, stream: IO[str]) -> None:
        self._stream = stream

    def __call__(self, event: Event) -> None:
        if event.field == ACCOUNT:
            return  # not a state change (see traced)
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
        for event in traced(events):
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
            level, "t=%.3f tick %d %s %s %s: %r -> %r%s", event.time, event.tick, event.node,
            event.robot or "-", event.field, event.old, event.new, f" ({event.reason})" if event.reason else "",
        )
