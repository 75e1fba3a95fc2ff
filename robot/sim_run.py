"""Run a skill's task tree on the simulated Baxter and report what the world says happened.

The executor (:class:`htask.recipes.spreading.Executor`) and the report builder
(:mod:`htask.recipes.report`) are the same as for ``--dry-run``; this module
adds the physics: a :class:`~htask.robot.world.World`, a
:class:`~htask.robot.sim_team.SimTeam`, and what only a simulation knows.  That
travels as events like everything else: each action's outcome (placement
error, arm, details) on its end event, and the world's account (which objects
moved, limit violations, simulated and wall time) on one closing ``account``
event, from which the shared :class:`~htask.recipes.report.RunReport` is built.

``moved_objects`` compares every object's final pose with its pose before the
run (ground truth, evaluation only): an object counts as moved when its centre
shifted more than :data:`MOVED_TOLERANCE_M` (the pick-and-place disturbance
tolerance).  A correct run moves exactly the chosen skill's objects.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Sequence

import numpy as np

from htask.robot.oracle import DISTURB_TOLERANCE_M, moved_objects

if TYPE_CHECKING:
    from htask.recipes.events import Event
    from htask.recipes.report import RunReport
    from htask.recipes.scene import Scene
    from htask.recipes.spreading import RunResult
    from htask.core.errors import RobotError
    from htask.recipes.tree import SkillTree, TaskNode
    from htask.robot.faults import Fault
    from htask.recipes.team import PickAndPlace
    from htask.robot.sim_team import SimTeam
    from htask.robot.world import World

MOVED_TOLERANCE_M = DISTURB_TOLERANCE_M


@dataclass
class SimRun:
    """Everything a sim run produced: the executor's result, its events, the report, the team.

    ``events`` end with the world's ``account`` event; ``run_report`` is built from them.
    """

    result: "RunResult"
    events: list["Event"]
    run_report: "RunReport"
    team: "SimTeam"
    frames: int = 0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def report(self) -> dict[str, Any]:
        """The ``--json`` document (``agent/assistant.py`` stores it as such)."""
        return self.run_report.to_json()


def _poses(world: "World") -> dict[str, np.ndarray]:
    return world.oracle.positions()


def precheck(node: "TaskNode", team: "SimTeam") -> "tuple[PickAndPlace, RobotError] | None":
    """The action (and why) that makes every way of doing ``node`` infeasible from the start, or None.

    A node needs as many children as its registry entry says (THEN and AND
    every child, an OR one alternative); when too few can work, the first
    blocker is reported.  Asked before anything
    moves, so a skill whose every plan needs an unreachable object fails
    before it picks up anything else.  It checks the objects only (sighting,
    reach and IK at the grasp, either arm): destinations may still move.
    """
    from htask.recipes.registry import COMPOSITE_BY_KIND

    if node.action is not None:
        error = team.grasp_error(node.action)
        return None if error is None else (node.action, error)
    blockers = [precheck(child, team) for child in node.children]
    workable = sum(1 for b in blockers if b is None)
    if workable >= COMPOSITE_BY_KIND[node.kind.value].required(len(blockers)):
        return None
    return next(b for b in blockers if b is not None)


def run_skill_in_sim(chosen: "SkillTree", forest: list["SkillTree"] | None, scene: "Scene", *, robots: int = 2,
                     seed: int = 0, gui: bool = False, record: Path | None = None,
                     on_event: Callable[["Event"], None] | None = None,
                     world: "World | None" = None, faults: "Sequence[Fault]" = ()) -> SimRun:
    """Build a world for ``scene`` (or reuse ``world``, reset), run ``chosen`` and build the report.

    ``forest`` is every skill the executor's SkillNode sits over (None: just
    the chosen one).  ``record`` writes an animated GIF from a fixed camera.
    """
    from htask.recipes.events import ACCOUNT, SKILL_NODE, Event, WorldAccount
    from htask.recipes.report import RunReport
    from htask.recipes.spreading import Executor
    from htask.robot.sim_team import SimTeam
    from htask.robot.world import World

    own_world = world is None
    if world is None:
        world = World(scene, gui=gui, seed=seed)
    else:
        world.reset()
    recorder = None
    try:
        team = SimTeam(world, robots, seed=seed, faults=faults)
        if record is not None:
            from htask.robot.gif import GifRecorder

            recorder = GifRecorder(world)
            recorder.attach()
        before = _poses(world)
        start_steps = world.steps
        started = time.perf_counter()
        team.faults.fire(world)  # faults at time 0 are part of the world the run starts from
        blocked = precheck(chosen.root, team)
        if blocked is not None:
            action, error = blocked
            team.refuse(error.kind, f"before starting: {action.obj}: {error}")
        executor = Executor(forest or [chosen], team, skill=chosen.skill)
        events: list[Event] = []

        def consume(event: "Event") -> None:
            events.append(event)
            if on_event is not None:
                on_event(event)

        result = executor.run(consume)
        wall = time.perf_counter() - started
        after = _poses(world)
        recording = None
        if recorder is not None:
            recording = recorder.save_with_time(record)
        consume(Event(SKILL_NODE, None, ACCOUNT, None, None, team.now_s, result.ticks, payload=WorldAccount(
            moved_objects=tuple(sorted(moved_objects(before, after, MOVED_TOLERANCE_M))),
            limit_violations=team.limit_violations,
            sim_time_s=(world.steps - start_steps) * world.time_step,
            wall_time_s=wall,
            arm_proximity_events=team.stats.proximity_events,
            min_arm_distance_m=team.stats.min_arm_distance_m,
            faults=tuple((f.describe(), t) for f, t in team.faults.fired) if faults else None,
            recording=recording,
        )))
        report = RunReport.from_events(events, keep_events=True)
        return SimRun(result, events, report, team, 0 if recording is None else recording[0],
                      {"final_positions": {name: pos.tolist() for name, pos in after.items()}})
    finally:
        if recorder is not None:
            recorder.detach()
        if own_world and not gui:
            world.close()
