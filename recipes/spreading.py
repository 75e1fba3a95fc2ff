"""Activation spreading over THEN / AND / OR task trees, one state copy per robot.

This is the hierarchical task architecture the paper builds on (Nicolescu and
Feil-Seifer's distributed THEN/AND/OR networks), with the paper's SkillNode on
top.  Every node keeps, for every robot, four values:

* **activation level** - top-down: how strongly the parent wants this node run;
* **activation potential** - bottom-up: how well this robot could do it now
  (for a leaf ``1 / (1 + estimated cost)``, zero when infeasible);
* **active** - the level is above :data:`ACTIVATION_THRESHOLD`;
* **done** - the node has completed (and **failed**, so fallback is visible).

Robots share a few team-wide facts, the peer messages of the distributed
architecture: which robot claimed a leaf (a claimed leaf is never run by another
robot), each leaf's run status, and which alternative an OR committed to.

One spreading *cycle* for one robot is: potentials and status up (leaves first),
levels down (root first), then every node's ``active`` flag.  Doing the upward
pass first means an OR chooses with this cycle's potentials instead of last
cycle's; the result is what a synchronous message round would converge to.

The :class:`Executor` is a sealed tick loop (in the style of py_trees): each
tick applies the actions that ended, spreads, and lets free robots claim the
active leaf with the highest potential.  It reports only :class:`Event` objects;
it never prints.  The number of ticks is bounded, so a run always ends.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Iterator, Sequence

from htask.core.errors import UsageError
from htask.core.failures import FAILED as FAILED_KIND
from htask.core.failures import INFEASIBLE_KIND
from htask.recipes.events import (
    ACTIVE,
    CLAIMED,
    COMMITTED,
    DONE,
    FAILED,
    FAILED_STATUS,
    LEVEL,
    PENDING,
    POTENTIAL,
    RUN,
    RUNNING,
    SKILL_NODE,
    STATUS,
    SUCCEEDED,
    Event,
    EventConsumer,
    RunStarted,
)
from htask.recipes import behaviours as bh
from htask.recipes import registry as reg
from htask.recipes.report import RunReport
from htask.recipes.tree import SkillTree, TaskNode
from htask.recipes.team import INFEASIBLE, Finished, PickAndPlace, RobotTeam

ROOT_LEVEL = 1.0
"""Activation level the SkillNode gives the chosen skill (Algorithm 2)."""

ACTIVATION_THRESHOLD = 0.5
"""A node is active when its level is above this."""

SKILL = "skill"
"""Kind name of the SkillNode in :class:`FlatTree` (tree nodes use NodeKind values)."""


# --------------------------------------------------------------------------- structure


@dataclass(frozen=True)
class FlatTree:
    """The SkillNode and the chosen skill's tree, as index arrays (preorder).

    Index 0 is the SkillNode; index 1 the chosen skill's root.  The other skills
    hang under the SkillNode too, but Algorithm 2 gives them no level and
    Algorithm 3 reads no potential from them, so they stay dormant and are not
    laid out here: a cycle costs the chosen tree only.
    """

    skill: str
    skills: tuple[str, ...]
    keys: tuple[str, ...]
    kinds: tuple[str, ...]
    parents: tuple[int, ...]
    children: tuple[tuple[int, ...], ...]
    actions: tuple[PickAndPlace | None, ...]
    labels: tuple[str, ...]
    depths: tuple[int, ...]
    index: dict[str, int] = field(default_factory=dict)

    @property
    def size(self) -> int:
        return len(self.keys)

    @property
    def leaves(self) -> tuple[int, ...]:
        return tuple(i for i, a in enumerate(self.actions) if a is not None)

    @classmethod
    def build(cls, tree: SkillTree, skills: Sequence[str] | None = None) -> "FlatTree":
        keys: list[str] = [SKILL_NODE]
        kinds: list[str] = [SKILL]
        parents: list[int] = [-1]
        children: list[list[int]] = [[]]
        actions: list[PickAndPlace | None] = [None]
        labels: list[str] = ["SkillNode"]
        depths: list[int] = [0]

        # Iterative preorder, so 10,000-node trees never meet the recursion limit.
        stack: list[tuple[TaskNode, int, int]] = [(tree.root, 0, 1)]
        while stack:
            node, parent, depth = stack.pop()
            i = len(keys)
            keys.append(node.node_id)
            kinds.append(node.kind.value)
            parents.append(parent)
            children.append([])
            children[parent].append(i)
            actions.append(node.action if node.is_leaf else None)
            labels.append(node.label)
            depths.append(depth)
            for child in reversed(node.children):
                stack.append((child, i, depth + 1))
        index = {k: i for i, k in enumerate(keys)}
        if len(index) != len(keys):
            raise UsageError(f"skill {tree.skill!r} has duplicate node ids")
        return cls(
            skill=tree.skill,
            skills=tuple(skills) if skills else (tree.skill,),
            keys=tuple(keys),
            kinds=tuple(kinds),
            parents=tuple(parents),
            children=tuple(tuple(c) for c in children),
            actions=tuple(actions),
            labels=tuple(labels),
            depths=tuple(depths),
            index=index,
        )


@dataclass
class RobotCopy:
    """One robot's copy of every node's state (lists indexed like :class:`FlatTree`)."""

    robot: str
    level: list[float]
    potential: list[float]
    active: list[bool]
    done: list[bool]
    failed: list[bool]

    @classmethod
    def fresh(cls, robot: str, size: int) -> "RobotCopy":
        return cls(robot, [0.0] * size, [0.0] * size, [False] * size, [False] * size, [False] * size)


@dataclass
class TeamState:
    """Facts every robot's copy shares: claims, leaf run status, OR commitments."""

    claimed: list[str | None]
    status: list[str]
    committed: list[int | None]

    @classmethod
    def fresh(cls, size: int) -> "TeamState":
        return cls([None] * size, [PENDING] * size, [None] * size)


CostFn = Callable[[str, PickAndPlace], float]


# --------------------------------------------------------------------------- behaviours


class Spreader:
    """Per-node behaviours and one spreading cycle over every robot's copy.

    Kept apart from the tick loop so that a cycle can be measured on its own
    (``python -m bench.spreading``) and reasoned about without a robot.
    """

    def __init__(
        self,
        flat: FlatTree,
        robots: Sequence[str],
        cost: CostFn,
        *,
        threshold: float = ACTIVATION_THRESHOLD,
        root_level: float = ROOT_LEVEL,
    ) -> None:
        self.flat = flat
        self.robots = tuple(robots)
        self.cost = cost
        self.threshold = threshold
        self.root_level = root_level
        self.copies = {r: RobotCopy.fresh(r, flat.size) for r in self.robots}
        self.team = TeamState.fresh(flat.size)
        self._order = tuple(range(flat.size))
        self._reverse = tuple(reversed(self._order))
        # What each node does is its kind's registry entry (the SkillNode's is the executor's own).
        self.types = tuple(None if k == SKILL else reg.node_type(k) for k in flat.kinds)
        self._gather = tuple(bh.gather_skill if t is None else t.gather for t in self.types)
        self._spread = tuple(bh.spread_skill if t is None else t.spread for t in self.types)

    # One cycle ---------------------------------------------------------------

    def cycle(self, time: float, tick: int) -> list[Event]:
        """Spread once for every robot; returns the changes as events."""
        out: list[Event] = []
        for robot in self.robots:
            self._cycle_one(self.copies[robot], time, tick, out)
        return out

    def _cycle_one(self, copy: RobotCopy, time: float, tick: int, out: list[Event]) -> None:
        keys = self.flat.keys
        robot = copy.robot
        # Potentials and status up: children before parents (reverse preorder).
        for i in self._reverse:
            done, failed, pot = self._gather[i](self, copy, i, time, tick, out)
            if done != copy.done[i]:
                out.append(Event(keys[i], robot, DONE, copy.done[i], done, time, tick))
                copy.done[i] = done
            if failed != copy.failed[i]:
                out.append(Event(keys[i], robot, FAILED, copy.failed[i], failed, time, tick))
                copy.failed[i] = failed
            if pot != copy.potential[i]:
                out.append(Event(keys[i], robot, POTENTIAL, copy.potential[i], pot, time, tick))
                copy.potential[i] = pot
        # Levels down: the SkillNode's level comes from the skill choice (Algorithm 1).
        new_level = [0.0] * self.flat.size
        new_level[0] = self.root_level
        for i in self._order:
            if new_level[i] > 0.0 and not (copy.done[i] or copy.failed[i]):
                self._spread[i](self, copy, i, new_level)
        # Update every node.
        level, active, threshold = copy.level, copy.active, self.threshold
        for i in self._order:
            lv = new_level[i]
            if lv != level[i]:
                out.append(Event(keys[i], robot, LEVEL, level[i], lv, time, tick))
                level[i] = lv
            act = lv > threshold
            if act != active[i]:
                out.append(Event(keys[i], robot, ACTIVE, active[i], act, time, tick))
                active[i] = act

    # Helpers the behaviours share -------------------------------------------

    def inhibited(self, copy: RobotCopy, i: int) -> bool:
        """A leaf another robot claimed gets no level in this robot's copy."""
        owner = self.team.claimed[i]
        return owner is not None and owner != copy.robot


# --------------------------------------------------------------------------- tick loop


@dataclass(frozen=True)
class RunResult:
    """How a run ended.  ``report`` is built from the run's events (:meth:`RunReport.from_events`)."""

    skill: str
    success: bool
    reason: str | None
    ticks: int
    time_s: float
    robots: tuple[str, ...]
    report: RunReport


def _outcome_events(events: Sequence[Event]) -> list[Event]:
    """The events a :class:`RunReport` reads: those with a payload and the run's own (node SKILL_NODE)."""
    return [e for e in events if e.payload is not None or e.node == SKILL_NODE]


def _pick_skill(skills: SkillTree | Sequence[SkillTree], skill: str | None) -> tuple[SkillTree, tuple[str, ...]]:
    forest = [skills] if isinstance(skills, SkillTree) else list(skills)
    if not forest:
        raise UsageError("no skills to run")
    names = tuple(t.skill for t in forest)
    if skill is None:
        if len(forest) != 1:
            raise UsageError("several skills given; say which one to run")
        return forest[0], names
    for tree in forest:
        if tree.skill == skill:
            return tree, names
    raise UsageError(f"unknown skill {skill!r} (known: {', '.join(sorted(names))})")


class Executor:
    """Runs one skill of a skill forest on a :class:`RobotTeam` by activation spreading.

    ``Executor(tree_or_forest, team, skill="tea").run()`` runs to the end;
    ``.events()`` yields every :class:`Event` as it happens; ``.tick()`` runs one
    tick.  Each tick: apply the actions that ended, spread (every robot's copy),
    fail active leaves no robot can do, and let free robots claim the active
    leaf with the highest potential, re-spreading after each claim so that the
    other copies see it at once.  Ticks are capped by ``max_ticks``.
    """

    def __init__(
        self,
        skills: SkillTree | Sequence[SkillTree],
        team: RobotTeam,
        *,
        skill: str | None = None,
        max_ticks: int | None = None,
        threshold: float = ACTIVATION_THRESHOLD,
        root_level: float = ROOT_LEVEL,
    ) -> None:
        tree, names = _pick_skill(skills, skill)
        self.tree = tree
        self.team = team
        self.flat = FlatTree.build(tree, names)
        self.robots = tuple(team.robots)
        if not self.robots:
            raise UsageError("the robot team has no robots")
        self._costs: dict[tuple[str, str], float] = {}
        self.spreader = Spreader(self.flat, self.robots, self._cost, threshold=threshold, root_level=root_level)
        leaves = len(self.flat.leaves)
        # Every tick but the first and last ends at least one action, and a leaf runs once.
        self.max_ticks = max_ticks if max_ticks is not None else 2 * leaves + 4
        self._tick = 0
        self._finished: list[Finished] = []
        self._outcomes: list[Event] = []  # earlier ticks' events that a RunReport reads (_outcome_events)
        self._result: RunResult | None = None

    # Costs are asked once per robot, leaf and tick: the world may change between ticks.
    def _cost(self, robot: str, action: PickAndPlace) -> float:
        key = (robot, action.node_id)
        cost = self._costs.get(key)
        if cost is None:
            cost = self._costs[key] = float(self.team.estimate_cost(robot, action))
        return cost

    @property
    def result(self) -> RunResult | None:
        return self._result

    @property
    def over(self) -> bool:
        return self._result is not None

    def _root_state(self) -> tuple[bool, bool]:
        copy = self.spreader.copies[self.robots[0]]
        return copy.done[0], copy.failed[0]

    def _any_busy(self) -> bool:
        return any(self.team.busy(r) for r in self.robots)

    def tick(self) -> list[Event]:
        """Run one tick; returns its events (none once the run is over)."""
        if self._result is not None:
            return []
        self._tick += 1
        tick = self._tick
        self._costs.clear()
        out: list[Event] = []
        if tick == 1:
            out.append(Event(SKILL_NODE, None, RUN, None, RUNNING, self.team.now_s, tick,
                             payload=RunStarted(self.tree.skill, self.robots)))
        elif tick > self.max_ticks:
            self._end(False, f"tick limit {self.max_ticks} reached", tick - 1, out)
            return out
        elif self._any_busy():
            self._apply(self.team.advance(), tick, out)
        self._propagate(tick, out)
        done, failed = self._root_state()
        if not self._any_busy():
            if done:
                self._end(True, None, tick, out)
            elif failed:
                self._end(False, self._failure_reason(), tick, out)
            else:
                self._end(False, "no robot can continue", tick, out)
        self._outcomes.extend(_outcome_events(out))
        return out

    def events(self) -> Iterator[Event]:
        while self._result is None:
            yield from self.tick()

    def run(self, *consumers: EventConsumer) -> RunResult:
        for event in self.events():
            for consume in consumers:
                consume(event)
        assert self._result is not None
        return self._result

    # Tick parts ---------------------------------------------------------------

    def _apply(self, finished: list[Finished], tick: int, out: list[Event]) -> None:
        team = self.spreader.team
        for f in finished:
            i = self.flat.index.get(f.action.node_id)
            if i is None or team.status[i] != RUNNING or team.claimed[i] != f.robot:
                raise UsageError(f"robot {f.robot} reported an action the executor did not start: {f.action.node_id}")
            new = SUCCEEDED if f.outcome.success else FAILED_STATUS
            reason = None if f.outcome.success else (f.outcome.failure or FAILED_KIND)
            out.append(Event(self.flat.keys[i], f.robot, STATUS, RUNNING, new, f.end_s, tick, reason, payload=f))
            team.status[i] = new
            self._finished.append(f)

    def _propagate(self, tick: int, out: list[Event]) -> None:
        sp, flat, team = self.spreader, self.flat, self.spreader.team
        now = self.team.now_s
        out.extend(sp.cycle(now, tick))
        # Each pass either fails a leaf or claims one, so this loop is bounded by the leaves.
        while True:
            if self._fail_infeasible(tick, now, out):
                out.extend(sp.cycle(now, tick))
                continue
            claim = self._best_claim()
            if claim is None:
                return
            robot, i = claim
            self._commit_path(i, robot, now, tick, out)
            team.claimed[i] = robot
            team.status[i] = RUNNING
            out.append(Event(flat.keys[i], robot, CLAIMED, None, robot, now, tick))
            out.append(Event(flat.keys[i], robot, STATUS, PENDING, RUNNING, now, tick))
            action = flat.actions[i]
            assert action is not None
            self.team.begin(robot, action)
            out.extend(sp.cycle(now, tick))

    def _fail_infeasible(self, tick: int, now: float, out: list[Event]) -> bool:
        """An active leaf that every robot finds infeasible fails (so an OR can fall back)."""
        sp, team = self.spreader, self.spreader.team
        changed = False
        for i in self.flat.leaves:
            if team.status[i] != PENDING or team.claimed[i] is not None:
                continue
            if not any(sp.copies[r].active[i] for r in self.robots):
                continue
            action = self.flat.actions[i]
            assert action is not None
            if all(self._cost(r, action) == INFEASIBLE for r in self.robots):
                team.status[i] = FAILED_STATUS
                out.append(Event(self.flat.keys[i], None, STATUS, PENDING, FAILED_STATUS, now, tick,
                                 self._infeasible_kind(action)))
                changed = True
        return changed

    def _best_claim(self) -> tuple[str, int] | None:
        """The free robot and active leaf with the highest potential (ties: robot order, tree order)."""
        sp, team = self.spreader, self.spreader.team
        best: tuple[float, str, int] | None = None
        for robot in self.robots:
            if self.team.busy(robot):
                continue
            copy = sp.copies[robot]
            for i in self.flat.leaves:
                if not copy.active[i] or team.status[i] != PENDING or team.claimed[i] is not None:
                    continue
                pot = copy.potential[i]
                if pot > 0.0 and (best is None or pot > best[0]):
                    best = (pot, robot, i)
        return None if best is None else (best[1], best[2])

    def _commit_path(self, leaf: int, robot: str, now: float, tick: int, out: list[Event]) -> None:
        """Every OR above a claimed leaf commits to the alternative holding it."""
        flat, team = self.flat, self.spreader.team
        child, parent = leaf, flat.parents[leaf]
        types = self.spreader.types
        while parent >= 0:
            if types[parent] is not None and types[parent].commits:
                current = team.committed[parent]
                if current is None:
                    team.committed[parent] = child
                    out.append(Event(flat.keys[parent], robot, COMMITTED, None, flat.keys[child], now, tick))
                elif current != child:  # pragma: no cover - spreading only activates the committed path
                    raise AssertionError(f"OR {flat.keys[parent]} committed elsewhere")
            child, parent = parent, flat.parents[parent]

    def _infeasible_kind(self, action: PickAndPlace) -> str:
        """The team's failure kind for an action no robot can do (``infeasible`` if it gives none)."""
        why = getattr(self.team, "infeasible_kind", None)
        return str(why(action)) if why is not None else INFEASIBLE_KIND

    def _unrecovered(self, i: int) -> bool:
        """No node above leaf ``i`` that needs fewer than all its children (an OR) recovered from its
        failure (one that did is not why the run failed)."""
        failed = self.spreader.copies[self.robots[0]].failed
        types = self.spreader.types
        parent = self.flat.parents[i]
        while parent >= 0:
            kind = types[parent]
            if kind is not None and kind.needs is not None and not failed[parent]:
                return False
            parent = self.flat.parents[parent]
        return True

    def _failure_reason(self) -> str:
        team = self.spreader.team
        failures = [f for f in self._finished if not f.outcome.success]
        failures = [f for f in failures if self._unrecovered(self.flat.index[f.action.node_id])] or failures
        infeasible = [i for i in self.flat.leaves if team.status[i] == FAILED_STATUS and team.claimed[i] is None]
        infeasible = [i for i in infeasible if self._unrecovered(i)] or infeasible
        if failures:
            last = failures[-1]
            return f"{last.action.node_id} (PicknPlace {last.action.obj}) failed: {last.outcome.failure or FAILED_KIND}"
        if infeasible:
            i = infeasible[-1]
            action = self.flat.actions[i]
            kind = self._infeasible_kind(action) if action is not None else INFEASIBLE_KIND
            return f"no robot can do {self.flat.keys[i]} ({self.flat.labels[i]}): {kind}"
        return FAILED_KIND

    def _end(self, success: bool, reason: str | None, ticks: int, out: list[Event]) -> None:
        now = self.team.now_s
        out.append(
            Event(SKILL_NODE, None, RUN, RUNNING, SUCCEEDED if success else FAILED_STATUS, now, max(ticks, 1), reason)
        )
        self._result = RunResult(
            skill=self.tree.skill,
            success=success,
            reason=reason,
            ticks=ticks,
            time_s=now,
            robots=self.robots,
            report=RunReport.from_events([*self._outcomes, *_outcome_events(out)]),
        )
