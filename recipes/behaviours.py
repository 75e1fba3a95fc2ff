"""What each built-in node kind does in one spreading cycle: its gather and its spread.

A *gather* returns ``(done, failed, potential)`` for node ``i`` in one robot's
copy, from its children's (potentials and status go up); a *spread* hands node
``i``'s level to the children it chooses (levels go down).  The registry
(:mod:`htask.recipes.registry`) pairs each node kind with its two behaviours,
and the :class:`~htask.recipes.spreading.Spreader` calls whatever the registry
holds, so a new kind brings its own behaviours without an edit to the executor.
The SkillNode's pair (Algorithms 2 and 3) is here too, for the executor's own
root.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

from htask.recipes.events import COMMITTED, FAILED_STATUS, SUCCEEDED, Event
from htask.recipes.team import INFEASIBLE

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.spreading import RobotCopy, Spreader

Gathered = tuple[bool, bool, float]
"""(done, failed, potential) of one node in one robot's copy."""

Gather = Callable[["Spreader", "RobotCopy", int, float, int, list[Event]], Gathered]
Spread = Callable[["Spreader", "RobotCopy", int, list[float]], None]


def leaf_potential(cost_s: float) -> float:
    """Lower cost means higher potential; an infeasible action has none."""
    if cost_s == INFEASIBLE or cost_s != cost_s or cost_s < 0:
        return 0.0
    return 1.0 / (1.0 + cost_s)


def gather_leaf(sp: "Spreader", copy: "RobotCopy", i: int, time: float, tick: int, out: list[Event]) -> Gathered:
    status = sp.team.status[i]
    if status == SUCCEEDED:
        return True, False, 0.0
    if status == FAILED_STATUS:
        return False, True, 0.0
    if sp.inhibited(copy, i):
        return False, False, 0.0
    action = sp.flat.actions[i]
    assert action is not None
    return False, False, leaf_potential(sp.cost(copy.robot, action))


def gather_then(sp: "Spreader", copy: "RobotCopy", i: int, time: float, tick: int, out: list[Event]) -> Gathered:
    done_l, failed_l = copy.done, copy.failed
    for c in sp.flat.children[i]:
        if failed_l[c]:
            return False, True, 0.0
        if not done_l[c]:
            return False, False, copy.potential[c]  # the current step decides
    return True, False, 0.0


def gather_and(sp: "Spreader", copy: "RobotCopy", i: int, time: float, tick: int, out: list[Event]) -> Gathered:
    done_l, failed_l, pot_l = copy.done, copy.failed, copy.potential
    best = 0.0
    all_done = True
    for c in sp.flat.children[i]:
        if failed_l[c]:
            return False, True, 0.0
        if not done_l[c]:
            all_done = False
            if pot_l[c] > best:
                best = pot_l[c]  # what this robot could contribute next
    if all_done:
        return True, False, 0.0
    return False, False, best


def gather_or(sp: "Spreader", copy: "RobotCopy", i: int, time: float, tick: int, out: list[Event]) -> Gathered:
    done_l, failed_l, pot_l = copy.done, copy.failed, copy.potential
    team = sp.team
    kids = sp.flat.children[i]
    chosen = team.committed[i]
    if chosen is not None and failed_l[chosen]:
        # The chosen alternative failed and cannot recover: fall back.
        out.append(Event(sp.flat.keys[i], None, COMMITTED, sp.flat.keys[chosen], None, time, tick, "fallback"))
        team.committed[i] = chosen = None
    for c in kids:
        if done_l[c]:
            return True, False, 0.0
    if all(failed_l[c] for c in kids):
        return False, True, 0.0
    if chosen is not None:
        return False, False, pot_l[chosen]
    return False, False, max(pot_l[c] for c in kids if not failed_l[c])


def gather_skill(sp: "Spreader", copy: "RobotCopy", i: int, time: float, tick: int, out: list[Event]) -> Gathered:
    """Algorithm 3: the SkillNode takes its potential (and status) from the chosen skill only."""
    chosen = sp.flat.children[i][0]
    return copy.done[chosen], copy.failed[chosen], copy.potential[chosen]


def spread_leaf(sp: "Spreader", copy: "RobotCopy", i: int, level: list[float]) -> None:
    return None


def spread_then(sp: "Spreader", copy: "RobotCopy", i: int, level: list[float]) -> None:
    for c in sp.flat.children[i]:
        if not copy.done[c]:
            if not copy.failed[c] and not sp.inhibited(copy, c):
                level[c] = level[i]
            return  # strictly in order: only the first unfinished step


def spread_and(sp: "Spreader", copy: "RobotCopy", i: int, level: list[float]) -> None:
    lv = level[i]
    done_l, failed_l = copy.done, copy.failed
    for c in sp.flat.children[i]:
        if not done_l[c] and not failed_l[c] and not sp.inhibited(copy, c):
            level[c] = lv


def spread_or(sp: "Spreader", copy: "RobotCopy", i: int, level: list[float]) -> None:
    chosen = sp.team.committed[i]
    if chosen is None:
        best = -1.0
        for c in sp.flat.children[i]:
            if not copy.failed[c] and copy.potential[c] > best:
                best, chosen = copy.potential[c], c
    if chosen is not None and not sp.inhibited(copy, chosen):
        level[chosen] = level[i]


def spread_skill(sp: "Spreader", copy: "RobotCopy", i: int, level: list[float]) -> None:
    """Algorithm 2: the level goes only to the chosen skill's child."""
    level[sp.flat.children[i][0]] = level[i]
