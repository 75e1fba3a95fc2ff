"""What a run did, as data: the actions list and summary every front end shows.

``htask run --dry-run`` (fake robot), the PyBullet run and ``htask say`` all
build their ``--json`` document and their closing summary here, from the
executor's :class:`~htask.recipes.spreading.RunResult` and events, so the
three agree on field names and rounding.
"""

from __future__ import annotations

from typing import Any, Iterable, Sequence

from htask.recipes.events import Event
from htask.recipes.spreading import RunResult
from htask.recipes.team import Finished


def _t(seconds: float) -> float:
    return round(seconds, 6)


def action_record(finished: Finished) -> dict[str, Any]:
    """One ``actions`` entry; ``failure`` is the typed kind when it failed, else None."""
    return {
        "node": finished.action.node_id,
        "object": finished.action.obj,
        "robot": finished.robot,
        "start": _t(finished.start_s),
        "end": _t(finished.end_s),
        "success": finished.outcome.success,
        "failure": None if finished.outcome.success else (finished.outcome.failure or "failed"),
    }


def build_actions(finished: Iterable[Finished]) -> list[dict[str, Any]]:
    """Actions in the order they started (ties: the order they ended)."""
    ordered = sorted(enumerate(finished), key=lambda pair: (pair[1].start_s, pair[0]))
    return [action_record(f) for _, f in ordered]


def build_run_report(result: RunResult, events: Sequence[Event] | None = None) -> dict[str, Any]:
    """The ``--json`` document of a run: skill, success, actions and (optionally) events."""
    doc: dict[str, Any] = {
        "skill": result.skill,
        "success": result.success,
        "reason": result.reason,
        "robots": list(result.robots),
        "time": _t(result.time_s),
        "cycles": result.cycles,
        "actions": build_actions(result.finished),
    }
    if events is not None:
        doc["events"] = [e.to_dict() for e in events]
    return doc


def render_summary(report: dict[str, Any]) -> str:
    """A few lines for people: outcome, simulated time, and each action on its robot."""
    actions = report["actions"]
    ok = sum(1 for a in actions if a["success"])
    outcome = "succeeded" if report["success"] else f"failed ({report['reason']})"
    lines = [
        f"Summary: {report['skill']} {outcome} in {report['time']:.1f} s simulated, "
        f"{report['cycles']} ticks, {len(actions)} action(s), {ok} succeeded, robots {', '.join(report['robots'])}"
    ]
    width = max([len(a["object"]) for a in actions] or [0])
    node_w = max([len(a["node"]) for a in actions] or [0]) + 2
    for a in actions:
        result = "ok" if a["success"] else f"FAILED: {a['failure']}"
        lines.append(
            f"  {a['start']:>6.1f} - {a['end']:>6.1f} s  {a['robot']:<6} PicknPlace {a['object']:<{width}}  "
            f"{'(' + a['node'] + ')':<{node_w}}  {result}"
        )
    return "\n".join(lines)
