"""What a run did, as data: the typed :class:`RunReport` every front end shows.

``htask run --dry-run`` (fake robot), the PyBullet run and ``htask say`` all
build their ``--json`` document and their closing summary from a
:class:`RunReport`, and a :class:`RunReport` is built from the executor's event
stream alone (:meth:`RunReport.from_events`): the run's start names the skill
and robots, each action's end carries its outcome, the run's end its success,
and a physics run's closing ``account`` event the world's own account.  So the
dry run and the physics run agree on field names and rounding, and a renderer
knows what kind of run it shows from :attr:`RunReport.account`, not from keys.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable, Mapping

from htask.core.failures import FAILED as FAILED_KIND
from htask.recipes.events import (
    RUN,
    SKILL_NODE,
    SUCCEEDED,
    Event,
    RunStarted,
    WorldAccount,
    traced,
)
from htask.recipes.team import Finished


def _t(seconds: float) -> float:
    return round(seconds, 6)


def plain(value: Any) -> Any:
    """``value`` as plain JSON values: numpy scalars and arrays become Python ones, tuples lists,
    infinities and NaN None (duck-typed on ``tolist``, so ``recipes`` needs no numpy)."""
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return plain(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value


@dataclass(frozen=True)
class ActionRecord:
    """One action that ended: where, by whom, when, and how (``failure`` is the typed kind)."""

    node: str
    obj: str
    robot: str
    start_s: float
    end_s: float
    success: bool
    failure: str | None
    message: str = ""
    details: Mapping[str, Any] | None = None

    @classmethod
    def from_finished(cls, finished: Finished) -> ActionRecord:
        outcome = finished.outcome
        return cls(finished.action.node_id, finished.action.obj, finished.robot, finished.start_s,
                   finished.end_s, outcome.success, None if outcome.success else (outcome.failure or FAILED_KIND),
                   outcome.message, dict(outcome.details))

    @property
    def arm(self) -> str:
        """The arm that did it: the robot, or the arm a one-robot team chose."""
        return str((self.details or {}).get("arm", self.robot))

    @property
    def placement_error_m(self) -> float | None:
        return (self.details or {}).get("placement_error_m")

    def to_json(self, physics: bool) -> dict[str, Any]:
        doc: dict[str, Any] = {
            "node": self.node, "object": self.obj, "robot": self.robot, "start": _t(self.start_s),
            "end": _t(self.end_s), "success": self.success, "failure": self.failure,
        }
        if physics:
            doc.update({"placement_error_m": self.placement_error_m, "arm": self.arm,
                        "duration_s": _t(self.end_s - self.start_s), "message": self.message,
                        "details": plain(self.details or {})})
        return doc


@dataclass(frozen=True)
class RunReport:
    """A run as the ``--json`` document and the summary show it.

    ``account`` is the world's account of a physics run (None for the dry run);
    ``events`` are kept only when the document lists them.
    """

    skill: str
    success: bool
    reason: str | None
    robots: tuple[str, ...]
    time_s: float
    ticks: int
    actions: tuple[ActionRecord, ...]
    account: WorldAccount | None = None
    events: tuple[Event, ...] | None = None

    @classmethod
    def from_events(cls, events: Iterable[Event], *, keep_events: bool = False) -> RunReport:
        """The report of the run that emitted ``events`` (all of them, in order)."""
        events = list(events)
        started = next((e.payload for e in events if isinstance(e.payload, RunStarted)), None)
        end = next((e for e in reversed(events) if e.node == SKILL_NODE and e.field == RUN
                    and e.old is not None), None)
        if started is None or end is None:
            raise ValueError("the events hold no whole run (no start or no end)")
        ended = [e.payload for e in events if isinstance(e.payload, Finished)]
        order = sorted(range(len(ended)), key=lambda i: (ended[i].start_s, i))  # by start; ties: as they ended
        account = next((e.payload for e in reversed(events) if isinstance(e.payload, WorldAccount)), None)
        return cls(started.skill, end.new == SUCCEEDED, end.reason, started.robots, end.time, end.tick,
                   tuple(ActionRecord.from_finished(ended[i]) for i in order), account,
                   tuple(traced(events)) if keep_events else None)

    @property
    def succeeded(self) -> int:
        return sum(1 for a in self.actions if a.success)

    def to_json(self) -> dict[str, Any]:
        physics = self.account is not None
        doc: dict[str, Any] = {
            "skill": self.skill,
            "success": self.success,
            "reason": self.reason,
            "robots": list(self.robots),
            "time": _t(self.time_s),
            "cycles": self.ticks,  # the document's key for the executor's ticks
            "actions": [a.to_json(physics) for a in self.actions],
        }
        if self.events is not None:
            doc["events"] = [e.to_dict() for e in self.events]
        if self.account is not None:
            doc.update(_account_json(self.account))
        return doc


def _account_json(account: WorldAccount) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "moved_objects": list(account.moved_objects),
        "limit_violations": account.limit_violations,
        "sim_time_s": _t(account.sim_time_s),
        "wall_time_s": round(account.wall_time_s, 3),
        "arm_proximity_events": account.arm_proximity_events,
    }
    if account.faults is not None:
        doc["faults"] = [{"fault": fault, "fired_at_s": _t(at)} for fault, at in account.faults]
    distance = account.min_arm_distance_m
    doc["min_arm_distance_m"] = round(distance, 4) if distance is not None and math.isfinite(distance) else None
    if account.recording is not None:
        frames, playing_s = account.recording
        doc["recording"] = {"frames": frames, "playing_time_s": round(playing_s, 3)}
    return doc


def report_from_json(doc: Mapping[str, Any]) -> RunReport:
    """A report read back from its ``--json`` document (what ``htask chat`` is handed), for rendering."""
    actions = tuple(ActionRecord(a["node"], a["object"], a["robot"], a["start"], a["end"], a["success"],
                                 a["failure"], a.get("message", ""), a.get("details")) for a in doc["actions"])
    account = None
    if "moved_objects" in doc:  # parsing the document, whose physics fields are optional
        faults = doc.get("faults")
        recording = doc.get("recording")
        account = WorldAccount(
            tuple(doc["moved_objects"]), doc["limit_violations"], doc["sim_time_s"], doc.get("wall_time_s", 0.0),
            doc["arm_proximity_events"], doc["min_arm_distance_m"],
            None if faults is None else tuple((f["fault"], f["fired_at_s"]) for f in faults),
            None if recording is None else (recording["frames"], recording["playing_time_s"]))
    return RunReport(doc["skill"], doc["success"], doc["reason"], tuple(doc["robots"]), doc["time"],
                     doc["cycles"], actions, account)


def render_summary(report: RunReport) -> str:
    """A few lines for people: outcome, simulated time, and each action on its robot."""
    actions = report.actions
    outcome = "succeeded" if report.success else f"failed ({report.reason})"
    lines = [
        f"Summary: {report.skill} {outcome} in {_t(report.time_s):.1f} s simulated, "
        f"{report.ticks} ticks, {len(actions)} action(s), {report.succeeded} succeeded, "
        f"robots {', '.join(report.robots)}"
    ]
    width = max([len(a.obj) for a in actions] or [0])
    node_w = max([len(a.node) for a in actions] or [0]) + 2
    for a in actions:
        result = "ok" if a.success else f"FAILED: {a.failure}"
        lines.append(
            f"  {_t(a.start_s):>6.1f} - {_t(a.end_s):>6.1f} s  {a.robot:<6} PicknPlace {a.obj:<{width}}  "
            f"{'(' + a.node + ')':<{node_w}}  {result}"
        )
    return "\n".join(lines)


def render_world_account(account: WorldAccount) -> str:
    """The simulator's own account of the world, in one line."""
    moved = ", ".join(account.moved_objects) or "none"
    return f"Moved objects: {moved}; joint limit violations: {account.limit_violations}"
