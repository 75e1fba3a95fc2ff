"""The one table of robot failure kinds, and the typed errors the oracle adds to core.errors.

Why one table: the task tree, ``--json`` and ``python -m bench.random_scenes``
all speak about failures, and before this every module had its own word
(``slip``, ``step_limit``, ``placement``, ``collision``, ...), while planning
failures had none at all ("no robot can do 0.x").  Every failure an action
reports carries one of :data:`FAILURE_KINDS`; :func:`failure_kind` maps the
older words onto it, so nothing outside this table reaches a report.

Kinds (what a person would say went wrong):

* ``unreachable``: the object or its destination is outside every arm's
  workspace, or no collision-free path reaches it;
* ``not_found``: no camera sees the object (absent, removed, hidden);
* ``ik_failed``: in reach, but no joint configuration or timing within the
  limits realises the motion;
* ``slipped``: the grasp did not hold the object, or it ended away from its
  target although upright (it slid in or out of the hand);
* ``knocked_over``: the object ended tipped over (not upright) or off the table;
* ``disturbed``: the object moved away while the hand approached it (after the
  second look), another object moved more than the tolerance, or the arms came
  closer than their clearance;
* ``timeout``: the action did not finish within its step budget.
"""

from __future__ import annotations

from htask.core.errors import RobotError

FAILURE_KINDS: dict[str, str] = {
    "unreachable": "outside every arm's workspace, or no collision-free path reaches it",
    "not_found": "no camera sees the object",
    "ik_failed": "no joint configuration or timing within the limits realises the motion",
    "slipped": "the grasp did not hold the object, or it ended off its target while upright",
    "knocked_over": "the object ended tipped over or off the table",
    "disturbed": "the object moved away during the approach, another object moved, or the arms came too close",
    "timeout": "the action did not finish within its step budget",
}

_OLDER_WORDS: dict[str, str] = {
    "object_not_found": "not_found",
    "slip": "slipped",
    "grasp_failed": "slipped",
    "placement": "slipped",
    "step_limit": "timeout",
    "collision": "unreachable",
    "infeasible": "unreachable",
    "trajectory_failed": "ik_failed",
    "robot_error": "ik_failed",
}


def failure_kind(kind: str | None) -> str | None:
    """``kind`` as an entry of :data:`FAILURE_KINDS` (None stays None; an unknown word is a bug)."""
    if kind is None or kind in FAILURE_KINDS:
        return kind
    mapped = _OLDER_WORDS.get(kind)
    if mapped is None:
        raise ValueError(f"failure kind {kind!r} is not in the failure table")
    return mapped


class KnockedOver(RobotError):
    """The object ended tipped over or off the table (judged on the true world state)."""

    kind = "knocked_over"


class Disturbed(RobotError):
    """Another object moved more than the tolerance, or the arms came too close."""

    kind = "disturbed"


class Misplaced(RobotError):
    """The object ended upright but away from its target, or not on its support."""

    kind = "slipped"


class ObjectMoved(RobotError):
    """The object moved farther than the approach can follow: look again and plan anew."""

    kind = "disturbed"
