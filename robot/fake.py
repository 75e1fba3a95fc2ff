"""A scripted robot team: trees run, succeed and fail without any physics.

Outcomes come from a script (per object instance or node id) or from a seeded
random policy; time is a simulated clock that jumps to the next action's end.
Nothing here reads wall time or global random state, so a run is a pure
function of the tree, the script and the seed - which is what golden files and
property-based tests need.

Duration model (used when the script gives no duration): every pick and place
takes a fixed ``BASE_S`` (reach, grasp, lift, release) plus a constant per
variant (``VARIANT_S``: placing, or the extra tilt of pouring).  It does not
depend on distance; the PyBullet Baxter estimates real motion times instead.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Mapping, Sequence

from htask.core.failures import SCRIPTED_FAILURE, UNREACHABLE
from htask.recipes.team import INFEASIBLE, ActionOutcome, Finished, PickAndPlace
from htask.robot.team_names import robot_names

BASE_S = 2.0
VARIANT_S = {"place": 3.0, "pour": 4.0}
DEFAULT_VARIANT_S = 3.0



def model_duration(action: PickAndPlace) -> float:
    """The documented deterministic duration of ``action``: base plus a per-variant constant."""
    return BASE_S + VARIANT_S.get(action.variant, DEFAULT_VARIANT_S)


@dataclass(frozen=True)
class Scripted:
    """What happens when an action runs.

    ``duration_s`` None means the duration model.  ``feasible_for`` None means
    every robot can do it; otherwise only the named robots (the others estimate
    :data:`INFEASIBLE`).  ``cost_s`` overrides the estimate without changing
    the real duration, to script a wrong estimate.
    """

    success: bool = True
    duration_s: float | None = None
    failure: str = SCRIPTED_FAILURE
    feasible_for: tuple[str, ...] | None = None
    cost_s: float | None = None


@dataclass(frozen=True)
class RandomPolicy:
    """Seeded outcomes: each (node, robot, attempt) draws from its own generator.

    Drawing per key rather than from one stream keeps outcomes independent of the
    order the executor happens to ask in.
    """

    seed: int = 0
    failure_rate: float = 0.2
    infeasible_rate: float = 0.0
    min_duration_s: float = 1.0
    max_duration_s: float = 6.0

    def _rng(self, *key: object) -> random.Random:
        return random.Random(f"{self.seed}|" + "|".join(map(str, key)))

    def feasible(self, robot: str, action: PickAndPlace) -> bool:
        return self._rng("feasible", action.node_id, robot).random() >= self.infeasible_rate

    def duration(self, robot: str, action: PickAndPlace) -> float:
        rng = self._rng("duration", action.node_id, robot)
        return round(rng.uniform(self.min_duration_s, self.max_duration_s), 3)

    def outcome(self, robot: str, action: PickAndPlace, attempt: int) -> ActionOutcome:
        ok = self._rng("outcome", action.node_id, robot, attempt).random() >= self.failure_rate
        return ActionOutcome(ok, self.duration(robot, action), None if ok else SCRIPTED_FAILURE)


ScriptEntry = Scripted | Sequence[Scripted]


class FakeTeam:
    """A :class:`~htask.recipes.team.RobotTeam` of scripted robots on one simulated clock.

    ``script`` maps a node id (``"0.1.0"``) or an object instance (``"Tea"``) to a
    :class:`Scripted` or a list of them, one per attempt (the last repeats).  Node
    ids win over instance names.  Anything unscripted uses ``policy`` when given,
    else succeeds after :func:`model_duration`.
    """

    def __init__(
        self,
        robots: int | Sequence[str] = 2,
        *,
        script: Mapping[str, ScriptEntry] | None = None,
        policy: RandomPolicy | None = None,
    ) -> None:
        self._robots = robot_names(robots) if isinstance(robots, int) else tuple(robots)
        if not self._robots or len(set(self._robots)) != len(self._robots):
            raise ValueError("robot names must be unique and not empty")
        self._script = dict(script or {})
        self._policy = policy
        self._now = 0.0
        self._running: dict[str, tuple[PickAndPlace, float, float, ActionOutcome]] = {}
        self._attempts: dict[str, int] = {}
        self.history: list[Finished] = []
        self.started: list[tuple[str, PickAndPlace, float]] = []

    @property
    def robots(self) -> tuple[str, ...]:
        return self._robots

    @property
    def now_s(self) -> float:
        return self._now

    def _entry(self, action: PickAndPlace, attempt: int) -> Scripted | None:
        entry = self._script.get(action.node_id, self._script.get(action.obj))
        if entry is None or isinstance(entry, Scripted):
            return entry
        if not entry:
            return None
        return entry[min(attempt, len(entry) - 1)]

    def _feasible(self, robot: str, action: PickAndPlace, entry: Scripted | None) -> bool:
        if entry is not None:
            return entry.feasible_for is None or robot in entry.feasible_for
        if self._policy is not None:
            return self._policy.feasible(robot, action)
        return True

    def estimate_cost(self, robot: str, action: PickAndPlace) -> float:
        self._check_robot(robot)
        entry = self._entry(action, self._attempts.get(action.node_id, 0))
        if not self._feasible(robot, action, entry):
            return INFEASIBLE
        if entry is not None and entry.cost_s is not None:
            return entry.cost_s
        if entry is not None and entry.duration_s is not None:
            return entry.duration_s
        if entry is None and self._policy is not None:
            return self._policy.duration(robot, action)
        return model_duration(action)

    def begin(self, robot: str, action: PickAndPlace) -> None:
        self._check_robot(robot)
        if robot in self._running:
            raise ValueError(f"robot {robot} is busy")
        attempt = self._attempts.get(action.node_id, 0)
        self._attempts[action.node_id] = attempt + 1
        entry = self._entry(action, attempt)
        if entry is None and self._policy is not None:
            outcome = self._policy.outcome(robot, action, attempt)
            if not self._policy.feasible(robot, action):
                outcome = ActionOutcome(False, outcome.duration_s, UNREACHABLE)
        elif entry is None:
            outcome = ActionOutcome(True, model_duration(action))
        else:
            duration = entry.duration_s if entry.duration_s is not None else model_duration(action)
            if not self._feasible(robot, action, entry):
                outcome = ActionOutcome(False, duration, UNREACHABLE)
            else:
                outcome = ActionOutcome(entry.success, duration, None if entry.success else entry.failure)
        self._running[robot] = (action, self._now, self._now + outcome.duration_s, outcome)
        self.started.append((robot, action, self._now))

    def busy(self, robot: str) -> bool:
        self._check_robot(robot)
        return robot in self._running

    def advance(self) -> list[Finished]:
        """Jump the clock to the earliest end; every action ending then finishes (robot order)."""
        if not self._running:
            return []
        end = min(item[2] for item in self._running.values())
        self._now = max(self._now, end)
        done: list[Finished] = []
        for robot in self._robots:
            item = self._running.get(robot)
            if item is not None and item[2] <= end:
                action, start, stop, outcome = item
                del self._running[robot]
                done.append(Finished(robot, action, start, stop, outcome))
        self.history.extend(done)
        return done

    def _check_robot(self, robot: str) -> None:
        if robot not in self._robots:
            raise ValueError(f"unknown robot {robot!r} (team: {', '.join(self._robots)})")
