"""The one table of failure kinds: every word a run uses for why an action failed.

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

Besides the robot's kinds, the executor and the fake team have three words of
their own (:data:`RUN_FAILURE_KINDS`): ``infeasible`` (a team that names no
kind says no robot can do it), ``scripted_failure`` (the fake robot, told to
fail) and ``failed`` (an action that gave no reason).  Modules write the
constants below, never the strings.  The typed errors that carry a kind are in
:mod:`htask.core.errors`, which imports this table (this module imports nothing).
"""

from __future__ import annotations

UNREACHABLE = "unreachable"
NOT_FOUND = "not_found"
IK_FAILED = "ik_failed"
SLIPPED = "slipped"
KNOCKED_OVER = "knocked_over"
DISTURBED = "disturbed"
TIMEOUT = "timeout"

FAILURE_KINDS: dict[str, str] = {
    UNREACHABLE: "outside every arm's workspace, or no collision-free path reaches it",
    NOT_FOUND: "no camera sees the object",
    IK_FAILED: "no joint configuration or timing within the limits realises the motion",
    SLIPPED: "the grasp did not hold the object, or it ended off its target while upright",
    KNOCKED_OVER: "the object ended tipped over or off the table",
    DISTURBED: "the object moved away during the approach, another object moved, or the arms came too close",
    TIMEOUT: "the action did not finish within its step budget",
}
"""The robot's failure kinds: what a physics run's actions report."""

INFEASIBLE_KIND = "infeasible"
SCRIPTED_FAILURE = "scripted_failure"
FAILED = "failed"

RUN_FAILURE_KINDS: dict[str, str] = {
    INFEASIBLE_KIND: "no robot can do the action (the team named no kind)",
    SCRIPTED_FAILURE: "the fake robot was told to fail the action",
    FAILED: "the action failed without a reason",
}
"""The executor's and the fake team's own words."""

_OLDER_WORDS: dict[str, str] = {
    "object_not_found": NOT_FOUND,
    "slip": SLIPPED,
    "grasp_failed": SLIPPED,
    "placement": SLIPPED,
    "step_limit": TIMEOUT,
    "collision": UNREACHABLE,
    INFEASIBLE_KIND: UNREACHABLE,
    "trajectory_failed": IK_FAILED,
    "robot_error": IK_FAILED,
}


def failure_kind(kind: str | None) -> str | None:
    """``kind`` as an entry of :data:`FAILURE_KINDS` (None stays None; an unknown word is a bug)."""
    if kind is None or kind in FAILURE_KINDS:
        return kind
    mapped = _OLDER_WORDS.get(kind)
    if mapped is None:
        raise ValueError(f"failure kind {kind!r} is not in the failure table")
    return mapped
