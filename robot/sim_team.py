"""Baxter's arms as a :class:`~htask.recipes.team.RobotTeam` over one PyBullet world.

Robots and arms:

* ``robots=2``: robots ``left`` and ``right``, one per arm, running at the same
  time.  Each arm owns its half of the table (``y >= -SHARED_HALF_WIDTH_M`` for
  the left arm, mirrored for the right); an action whose object or
  destination lies in the other arm's half is :data:`INFEASIBLE` for it.
* ``robots=1``: one robot, ``baxter``, doing one action at a time with the arm
  on the object's side of the table (the other arm if that one cannot plan
  it).  This is the one-arm-at-a-time baseline of the makespan benchmark.

One clock: :meth:`advance` steps the physics at 240 Hz, feeding every running
arm its next control sample, until at least one action ends.  Every action
has a step budget (its planned steps times :data:`BUDGET_FACTOR` plus
:data:`BUDGET_SLACK_STEPS`); past it the action fails with
:class:`~htask.core.errors.StepLimitExceeded` (kind ``timeout``) and the arm
goes home.  Steps an arm holds still waiting for the shared-zone reservation
are not charged to its budget: waiting for the other arm is not the waiting
arm's failure (it was why two arms did worse than one on tea).

The arms never collide:

1. **Shared-zone mutex.**  The strip ``|y| < SHARED_HALF_WIDTH_M`` (plus the
   arm's own width) is one resource.  Before each segment the arm asks the
   team; a segment whose endpoint path enters the strip needs the lock, and
   the arm holds still until the other arm's segments leave the strip.
2. **Work-area reservation.**  An action's first segment waits while the other
   arm runs an action whose gripper path on the table plane comes within
   :data:`WORK_AREA_GAP_M` of its own; an arm that is not working is parked
   (shoulder swung out, :data:`PARK_SWING_RAD`) while the working arm's path
   comes near its home, and that arm sets off only once the parking motion
   has ended.  Waiting and parking are not charged to the waiting
   action's step budget.
3. **Clearance watch.**  Every physics step is covered: the arms' link
   bounding boxes give a lower bound of their distance, which stays valid for
   as many steps as the arms provably need to close it within their velocity
   and acceleration limits (:data:`JOINT_LEVER_M`); near pairs get PyBullet's exact closest
   points.  A step with any pair under :data:`PROXIMITY_MARGIN_M`
   (5 cm) counts in ``proximity_events`` and fails the running actions
   (``disturbed``): a run that breaks the clearance cannot succeed.

No arm ever gets two samples in one physics step or skips one: when an action
ends, the samples already commanded to the other arm are stepped first.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Generator, Sequence

import numpy as np

from htask.core.errors import Disturbed, ObjectNotFound, RobotError, StepLimitExceeded
from htask.core.failures import UNREACHABLE, failure_kind
from htask.core.rates import CONTROL_RATE_HZ, STEPS_PER_SECOND
from htask.robot import kinematics as kin
from htask.robot.faults import Fault, FaultSchedule
from htask.recipes.team import INFEASIBLE, ActionOutcome, Finished, PickAndPlace
from htask.robot.limits_check import BAXTER_ARM_LIMITS, LimitMonitor
from htask.robot.execution import execute
from htask.robot.team_names import ONE_ROBOT, robot_names
from htask.robot.planning import ActionPlan, ArmContext, Planner, Sighting
from htask.robot.trajectory import SampledTrajectory, time_parametrize

if TYPE_CHECKING:
    from htask.robot.perception import Perception
    from htask.robot.world import World

SHARED_HALF_WIDTH_M = 0.15
ARM_RADIUS_M = 0.08
"""Half-width of the wrist and gripper around the endpoint path, for zone tests."""
BUDGET_FACTOR = 1.5
BUDGET_SLACK_STEPS = 720
PROXIMITY_MARGIN_M = 0.05
"""The documented clearance between the two arms' link geometries, checked every physics step."""
SOLVER_ITERATIONS = 10
"""PyBullet's default is 50; 10 keeps grasps and stacks stable here at a third of the cost."""
LOOK_AROUND_PANS_RAD = (-0.25, 0.25, -0.5, 0.5)
"""Head pans tried when no camera sees a tag (within head_pan's +-1.3963 rad).  The look-around is a
perception step: the pan is set, read and put back at once (the head carries no load and touches nothing)."""


def make_perceive(perception: "Perception", side: str):
    """A :data:`~htask.robot.planning.Perceive` over the tag cameras.

    The requested camera is tried first; if it does not see the tag (an arm in
    the way), the other cameras are asked, nearest-arm hand camera first, and
    then the head camera again with the head turned (:data:`LOOK_AROUND_PANS_RAD`).
    """
    other = "right" if side == "left" else "left"

    def perceive(tag: int, camera: str) -> Sighting:
        order = [camera] + [c for c in ("head", f"{side}_hand", f"{other}_hand") if c != camera]
        for name in order:
            seen = perception.detect([name])
            if tag in seen:
                det = seen[tag]
                return Sighting(np.asarray(det.position, dtype=float), float(det.yaw))
        # Look again: turn the head (the resting arms hide a strip of the table from the straight-ahead view).
        world = perception.world
        pan = world.head_pan
        try:
            for angle in LOOK_AROUND_PANS_RAD:
                world.set_head_pan(angle, teleport=True)
                seen = perception.detect(["head"])
                if tag in seen:
                    det = seen[tag]
                    return Sighting(np.asarray(det.position, dtype=float), float(det.yaw))
        finally:
            world.set_head_pan(pan, teleport=True)
        raise ObjectNotFound(f"no camera sees tag {tag}, not even with the head turned")

    return perceive


@dataclass
class _Running:
    action: PickAndPlace
    side: str
    start_s: float
    start_step: int
    budget_steps: int
    program: Generator[None, None, ActionOutcome] | None
    immediate: ActionOutcome | None = None
    plan: ActionPlan | None = None
    started: bool = False
    """Past its first gate: it owns its working area until it ends (see :meth:`SimTeam._gate`)."""
    clearance: float | None = None
    """Set (to the distance) when the arms came closer than the clearance during this action."""
    before: dict[str, np.ndarray] = field(default_factory=dict)
    """True object positions when the (latest) plan started: what the oracle compares against."""
    pour: dict | None = None
    """The oracle's look at the pour (see :func:`htask.robot.oracle.pour_check`)."""
    retries: int = 0
    """Second looks taken (:data:`MAX_RETRIES`)."""
    first_failure: str | None = None
    waited_steps: int = 0
    """Steps spent holding still for the shared-zone reservation: not charged to the step budget."""


@dataclass
class TeamStats:
    limit_violations: int = 0
    proximity_events: int = 0
    min_arm_distance_m: float = float("inf")
    lock_wait_steps: int = 0
    plans: int = 0
    plan_time_s: float = 0.0
    segment_plan_times_s: list[float] = field(default_factory=list)


class SimTeam:
    """A :class:`RobotTeam` of Baxter arms in one :class:`~htask.robot.world.World`."""

    def __init__(self, world: "World", robots: int = 2, *, seed: int = 0,
                 perception: "Perception | None" = None, faults: "Sequence[Fault]" = ()) -> None:
        from htask.robot.ik import ArmIK
        from htask.robot.perception import Perception

        if robots not in (1, 2):
            raise ValueError("Baxter has one or two robots (arms)")
        self.world = world
        world.client.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS)
        self.perception = perception or Perception(world, seed=seed)
        self.monitor = LimitMonitor()
        self._jumps_at_start = world.command_jumps
        self._received_at_start = world.received_excursions
        knowledge = {o.instance: o for o in world.scene.objects}
        self.stacks: dict[str, str] = {}
        self.contexts = {side: ArmContext(world, side, ArmIK(side, world.base_position), knowledge,
                                          make_perceive(self.perception, side), self.monitor,
                                          stacks=self.stacks)
                         for side in kin.SIDES}
        self.planners = {side: Planner(ctx) for side, ctx in self.contexts.items()}
        self._robots = robot_names(robots)
        self._running: dict[str, _Running] = {}
        self._handled: list[tuple[str, int, int | None]] = []
        """(object, first step, last step or None while running) of every action begun."""
        self._plans: dict[tuple[str, str], tuple[tuple[float, ...], ActionPlan | RobotError, str]] = {}
        self._lock: str | None = None
        self._refused: tuple[str, str] | None = None
        self._watch_skip = 0
        self._masks: list[np.ndarray] | None = None
        self._teleports_seen = world.teleports
        self._near_cache: dict[tuple[int, str], tuple[ActionPlan, bool]] = {}
        """(kind, message) once :meth:`precheck` found the skill infeasible: every action is refused."""
        self._zone_cache: dict[int, tuple[SampledTrajectory, bool]] = {}
        self.stats = TeamStats()
        self.faults = FaultSchedule(faults)
        self.history: list[Finished] = []
        self.plans_used: list[ActionPlan] = []
        self._motions: dict[str, tuple[list, list, int]] = {}
        """side -> (positions, velocities, next index) of a team-driven motion (park, unpark, go home)."""
        self._parked: dict[str, bool] = {side: False for side in kin.SIDES}
        self._ticked: set[str] = set()
        """Robots and motions that already got this physics step's sample (none may get two)."""
        self._home_xy = {side: world.base_to_world(kin.fk(side, ctx.home)[:3, 3])[:2]
                         for side, ctx in self.contexts.items()}

    @property
    def limit_violations(self) -> int:
        """Trajectory samples outside the limits, plus commanded jumps and finite-difference excursions of
        what the world received since this team began."""
        return (self.monitor.violations + self.world.command_jumps - self._jumps_at_start
                + self.world.received_excursions - self._received_at_start)

    # ------------------------------------------------------------------ protocol
    @property
    def robots(self) -> tuple[str, ...]:
        return self._robots

    @property
    def now_s(self) -> float:
        return self.world.sim_time_s

    def busy(self, robot: str) -> bool:
        return robot in self._running

    def estimate_cost(self, robot: str, action: PickAndPlace) -> float:
        if self._refused is not None:
            return INFEASIBLE
        try:
            return self._plan_for(robot, action).duration_s
        except RobotError:
            return INFEASIBLE

    def infeasible_kind(self, action: PickAndPlace) -> str:
        """Why no robot can do ``action``: a kind of :data:`htask.core.failures.FAILURE_KINDS`."""
        return self.infeasible_reason(action)[0]

    def infeasible_reason(self, action: PickAndPlace) -> tuple[str, str]:
        """(kind, message) of the planning error that made ``action`` infeasible (the first robot's)."""
        if self._refused is not None:
            return self._refused
        for robot in self._robots:
            cached = self._plans.get((robot, action.node_id))
            if cached is not None and isinstance(cached[1], RobotError):
                return failure_kind(cached[1].kind) or UNREACHABLE, str(cached[1])
        return UNREACHABLE, f"no arm can plan {action.obj}"

    def grasp_error(self, action: PickAndPlace) -> RobotError | None:
        """Why no arm can see and reach ``action``'s object from here (None: some arm can; moves nothing).

        Either arm counts, whichever half of the table the object is in: the
        destination (and so the arm that will do it) may change before the
        action runs; an object no arm reaches stays out of reach.
        """
        first: RobotError | None = None
        for side in self._sides_for(action):  # the arm on the object's side first: a miss costs IK restarts
            try:
                self.planners[side].check_grasp(action)
                return None
            except RobotError as exc:
                first = first or exc
        return first

    def refuse(self, kind: str, message: str) -> None:
        """From now on every action is infeasible with this reason (the pre-start check failed)."""
        self._refused = (failure_kind(kind) or UNREACHABLE, message)

    def begin(self, robot: str, action: PickAndPlace) -> None:
        if robot not in self._robots:
            raise ValueError(f"unknown robot {robot!r}")
        if robot in self._running:
            raise ValueError(f"robot {robot} is busy")
        now, step = self.now_s, self.world.steps
        try:
            plan = self._plan_for(robot, action)
        except RobotError as exc:
            side = robot if robot != ONE_ROBOT else self._sides_for(action)[0]
            self._running[robot] = _Running(action, side, now, step, 0, None,
                                            ActionOutcome(False, 0.0, exc.kind, str(exc)))
            return
        self._plans.pop((robot, action.node_id), None)
        budget = int(plan.duration_s * CONTROL_RATE_HZ * BUDGET_FACTOR) + BUDGET_SLACK_STEPS
        ctx = self.contexts[plan.side]
        self.plans_used.append(plan)
        program = execute(ctx, plan, self._gate, self._notifier(action))
        self._running[robot] = _Running(action, plan.side, now, step, budget, program, plan=plan,
                                        before=self.world.oracle.positions((action.obj,) + plan.keep_still))
        self._handled.append((action.obj, step, None))

    def advance(self) -> list[Finished]:
        """Step the physics until at least one running action ends."""
        finished: list[Finished] = []
        if not self._running:
            return finished
        while True:
            self._update_parking()
            for robot, run in list(self._running.items()):
                if robot in self._ticked:
                    continue  # it already has this step's sample (an action elsewhere ended last call)
                self._ticked.add(robot)
                outcome = self._tick(run)
                if outcome is not None:
                    finished.append(self._finish(robot, run, outcome))
            self._tick_motions()
            if finished:
                # The samples just commanded are stepped at the next call: none is skipped or doubled.
                return finished
            if not self._running:
                return finished
            if self.faults.pending:
                self.faults.fire(self.world)
            self.world.step(1)
            self._ticked.clear()
            self._watch_arms()

    def settle_motions(self) -> None:
        """Play the team-driven motions (go home, unpark) to their end (after the last action)."""
        for _ in range(STEPS_PER_SECOND * 30):
            if not self._motions:
                return
            self._tick_motions()
            self.world.step(1)
            self._ticked.clear()
            self._watch_arms()

    # ------------------------------------------------------------------ internals
    def _tick(self, run: _Running) -> ActionOutcome | None:
        if run.program is None:
            return run.immediate
        if run.side in self._motions or (self._parked[run.side] and not run.started):
            run.waited_steps += 1  # parked, or on its way home or back: waiting is not the action's time
            return None
        try:
            error: RobotError | None = None
            if run.clearance is not None:
                distance, run.clearance = run.clearance, float("nan")
                if distance == distance:
                    error = Disturbed(f"the arms came within {distance * 100:.1f} cm of each other "
                                      f"(clearance {PROXIMITY_MARGIN_M * 100:.0f} cm)")
            if error is None and self.world.steps - run.start_step - run.waited_steps > run.budget_steps:
                error = StepLimitExceeded(f"{run.side} arm: {run.action.obj} not done within {run.budget_steps} steps")
            if error is not None:
                try:
                    run.program.throw(error)
                except RobotError as exc:  # a program not yet started cannot catch it: the same failure
                    return self._refine(run, ActionOutcome(False, (self.world.steps - run.start_step)
                                                           * self.world.time_step, exc.kind, str(exc)))
            else:
                next(run.program)
        except StopIteration as stop:
            outcome = stop.value
            if outcome.success and outcome.details.get("completed"):
                return self._judge(run, outcome)
            if self._retry(run, outcome):
                return None
            return self._refine(run, outcome)
        return None

    def _notifier(self, action: PickAndPlace):
        """The program's ``notify``: at the pour, the oracle checks the object is tilted over the true cup."""
        def notify(moment: str) -> None:
            if moment != "pouring":
                return
            from htask.robot.oracle import pour_check

            run = next((r for r in self._running.values() if r.action is action), None)
            if run is not None:
                run.pour = pour_check(self.world, action.obj, action.destination)
        return notify

    def _judge(self, run: _Running, outcome: ActionOutcome) -> ActionOutcome:
        """The oracle's verdict on a program that ran to its end (true state; another arm's objects excluded)."""
        from htask.robot.oracle import Expectation, judge

        busy = self._handled_since(run.start_step) - {run.action.obj}
        before = {name: pos for name, pos in run.before.items() if name not in busy}
        plan = run.plan
        assert plan is not None
        details = {k: v for k, v in outcome.details.items() if k != "completed"}
        verdict = judge(self.world, plan.expect or Expectation(plan.obj), before, outcome.duration_s, details)
        verdict.details["judged"] = True
        if run.action.variant == "pour":
            verdict.details["pour"] = run.pour
            if verdict.success and (run.pour is None or not run.pour["over_cup"]):
                from htask.core.errors import Misplaced

                exc = Misplaced(f"{run.action.obj} was not tilted over {run.action.destination} when it poured"
                                if run.pour is not None else f"{run.action.obj} never reached the pour")
                verdict.success, verdict.failure, verdict.message = False, exc.kind, str(exc)
        return verdict

    def _refine(self, run: _Running, outcome: ActionOutcome) -> ActionOutcome:
        """A failure the arm reported, with the oracle's word when the object ended tipped over or off the
        table (the arm saw only that it lost it)."""
        from htask.robot.oracle import UPRIGHT_TOLERANCE_DEG, tilt_deg

        pose = self.world.oracle.pose_or_none(run.action.obj)
        if pose is None or outcome.failure in ("timeout", "knocked_over"):
            return outcome
        tilt = tilt_deg(pose[1])
        off = float(pose[0][2]) < self.world.scene.table.top_height_m
        if tilt > UPRIGHT_TOLERANCE_DEG or off:
            outcome.details["arm_reported"] = f"{outcome.failure}: {outcome.message}"
            outcome.failure = "knocked_over"
            outcome.message = (f"{run.action.obj} fell off the table" if off else
                               f"{run.action.obj} ended tilted {tilt:.0f} degrees") + f" ({outcome.message})"
        return outcome

    def _retry(self, run: _Running, outcome: ActionOutcome) -> bool:
        """After a failure before the verdict (the object moved, was lost from view, slipped, or the arms
        came too close): the arm goes home, looks again with the head camera and runs a new plan.

        Not for a timeout (its budget is spent) nor after :data:`MAX_RETRIES` second looks.
        """
        if (outcome.success or outcome.details.get("judged") or outcome.failure == "timeout"
                or run.retries >= MAX_RETRIES or self._refused is not None):
            return False
        run.retries += 1
        run.first_failure = run.first_failure or f"{outcome.failure}: {outcome.message}"
        self._go_home(run.side)
        self._plans.pop((self._robot_of(run), run.action.node_id), None)
        run.started = False
        run.clearance = None
        run.program = self._second_look(run)
        return True

    def _robot_of(self, run: _Running) -> str:
        return next(robot for robot, r in self._running.items() if r is run)

    def _second_look(self, run: _Running) -> Generator[None, None, ActionOutcome]:
        """Plan again from a fresh sighting (once the arm is home), then run that plan."""
        robot = self._robot_of(run)
        plan = self._plan_uncached(robot, run.action)
        if isinstance(plan, RobotError):
            return ActionOutcome(False, 0.0, plan.kind, f"second look: {plan}",
                                 {"retries": run.retries, "first_failure": run.first_failure})
        run.plan = plan
        run.before = self.world.oracle.positions((run.action.obj,) + plan.keep_still)
        self.plans_used.append(plan)
        run.budget_steps += int(plan.duration_s * CONTROL_RATE_HZ * BUDGET_FACTOR) + BUDGET_SLACK_STEPS
        outcome = yield from execute(self.contexts[plan.side], plan, self._gate, self._notifier(run.action))
        outcome.details["retries"] = run.retries
        outcome.details["first_failure"] = run.first_failure
        return outcome

    def _handled_since(self, step: int) -> set[str]:
        """Objects some action had in hand at or after ``step`` (another arm's object is not 'disturbed')."""
        return {obj for obj, _, end in self._handled if end is None or end >= step}

    def _finish(self, robot: str, run: _Running, outcome: ActionOutcome) -> Finished:
        del self._running[robot]
        self._ticked.discard(robot)
        outcome.failure = failure_kind(outcome.failure)
        for k, (obj, first, end) in enumerate(self._handled):
            if obj == run.action.obj and end is None and first == run.start_step:
                self._handled[k] = (obj, first, self.world.steps)
        if self._lock == run.side:
            self._lock = None
        if run.program is not None and not outcome.success and not outcome.details.get("judged"):
            self._go_home(run.side)
        outcome.details.setdefault("arm", run.side)
        knowledge = self.contexts[run.side].knowledge
        if outcome.success and run.action.variant == "place" and run.action.destination in knowledge:
            self.stacks[run.action.destination] = run.action.obj
        self.stats.limit_violations = self.limit_violations
        done = Finished(robot, run.action, run.start_s, self.now_s, outcome)
        self.history.append(done)
        return done

    def _go_home(self, side: str) -> None:
        """After a failed action, drive the arm home (bounded steps; counted on the team clock)."""
        ctx = self.contexts[side]
        # A kinematic arm is exactly at its last command; a dynamic one starts from where it really is.
        q = self.world.arm_command(side) if self.world.arm_control == "kinematic" else \
            self.world.arm_joint_states(side)[0]
        if self.world.arm_control == "kinematic" and self.world._kinematic[side].received:
            # From the last position the world received: a command issued this step and not yet stepped
            # (the failing action's) is replaced, not followed.
            q = np.asarray(self.world._kinematic[side].received[0], dtype=float)
        q = np.clip(q, ctx.ik.lower, ctx.ik.upper)
        self._parked[side] = False
        brake_q, brake_qd = self._brake(side, q)
        start = brake_q[-1] if brake_q else q
        traj = time_parametrize(np.array([start, ctx.home]))
        self.monitor.check(traj.q, traj.qd, traj.qdd)
        qs = [q.tolist()] + brake_q + (traj.q[1:].tolist() if not traj.empty else [])
        qds = [[0.0] * 7] + brake_qd + (traj.qd[1:].tolist() if not traj.empty else [])
        if len(qs) > 1:
            self._motions[side] = (qs, qds, 1)

    def _brake(self, side: str, q: np.ndarray) -> tuple[list, list]:
        """Samples that bring a moving arm to rest along its current joint velocity, within the
        acceleration limits (a failure mid-segment must not stop the arm in one step)."""
        if self.world.arm_control != "kinematic":
            return [], []
        history = self.world._kinematic[side].received
        if len(history) < 2:
            return [], []
        v = (np.asarray(history[0], dtype=float) - np.asarray(history[1], dtype=float)) * CONTROL_RATE_HZ
        if float(np.abs(v).max()) < 1e-6:
            return [], []
        duration = float(np.max(np.abs(v) / (0.9 * BAXTER_ARM_LIMITS.acceleration)))
        steps = max(1, int(np.ceil(duration * CONTROL_RATE_HZ)))
        t = np.minimum(np.arange(1, steps + 1) / CONTROL_RATE_HZ, duration)[:, None]
        qs = q[None, :] + v[None, :] * t - 0.5 * (v[None, :] / duration) * t * t
        qs = np.clip(qs, BAXTER_ARM_LIMITS.lower, BAXTER_ARM_LIMITS.upper)
        qds = v[None, :] * (1.0 - t / duration)
        return qs.tolist(), qds.tolist()

    # ------------------------------------------------------------------ team-driven motions
    def _park_pose(self, side: str) -> np.ndarray:
        """Home with the shoulder swung outward: the gripper leaves the middle of the table at the same height."""
        q = np.array(self.contexts[side].home, dtype=float)
        q[0] += PARK_SWING_RAD if side == "left" else -PARK_SWING_RAD
        return q

    def _start_motion(self, side: str, start: np.ndarray, goal: np.ndarray) -> None:
        traj = time_parametrize(np.array([start, goal]))
        if traj.empty:
            return
        self.monitor.check(traj.q, traj.qd, traj.qdd)
        self._motions[side] = (traj.q.tolist(), traj.qd.tolist(), 1)

    def _tick_motions(self) -> None:
        for side, (qs, qds, i) in list(self._motions.items()):
            key = "motion:" + side
            if key in self._ticked:
                continue
            self._ticked.add(key)
            self.world.set_arm_targets(side, qs[i], qds[i])
            if i + 1 >= len(qs):
                del self._motions[side]
            else:
                self._motions[side] = (qs, qds, i + 1)

    def _near_home(self, plan: ActionPlan, side: str) -> bool:
        """Does ``plan``'s work area come near ``side``'s home (cached per plan)?"""
        key = (id(plan), side)
        cached = self._near_cache.get(key)
        if cached is None or cached[0] is not plan:
            cached = (plan, _near_point(plan, self._home_xy[side]))
            self._near_cache[key] = cached
        return cached[1]

    def _about_to_work(self, run: _Running) -> bool:
        """Whether ``run``'s arm works now or starts as soon as the gate lets it (it is neither parked nor
        on a team motion): the other arm parks for it *before* it sets off, not once it is on its way."""
        return run.program is not None and (run.started or (not self._parked[run.side]
                                                            and run.side not in self._motions))

    def _makes_room_for(self, side: str, own: _Running | None, other: _Running) -> bool:
        """Must ``side`` (not working; ``own`` its pending action, if any) be parked for ``other``?

        Yes while ``other`` works near this arm's home; and before it sets off, unless this arm sets off
        too, for a work area apart from ``other``'s (both go at once, as before)."""
        if other.side == side or other.plan is None or not self._near_home(other.plan, side):
            return False
        if other.started:
            return True
        if not self._about_to_work(other):
            return False
        return own is None or own.plan is None or _areas_overlap(own.plan, other.plan)

    def _update_parking(self) -> None:
        """Park an arm that is not working while the other arm's area, worked or about to be, comes near its
        home; bring it back when it has an action and nothing works near its home any more."""
        for side in kin.SIDES:
            if side in self._motions:
                continue
            run = next((r for r in self._running.values() if r.side == side and r.program is not None), None)
            if run is not None and run.started:
                continue
            near = any(self._makes_room_for(side, run, r) for r in self._running.values())
            ctx = self.contexts[side]
            if near and not self._parked[side]:
                self._parked[side] = True
                self._start_motion(side, np.array(self.world.arm_command(side)), self._park_pose(side))
            elif not near and self._parked[side] and run is not None:
                self._parked[side] = False
                self._start_motion(side, np.array(self.world.arm_command(side)), ctx.home)

    def _sides_for(self, action: PickAndPlace) -> list[str]:
        """For the single robot: the arm on the object's side first."""
        ctx = self.contexts["left"]
        obj = ctx.knowledge.get(action.obj)
        y = 0.0
        if obj is not None:
            try:
                y = float(ctx.perceive(obj.tag, "head").top[1])
            except RobotError:
                y = obj.position[1]  # only decides which arm to try first
        return ["left", "right"] if y >= 0 else ["right", "left"]

    def _support_of(self, destination: str, obj: str) -> str:
        """What ``destination`` stands for now: the top of what this team stacked on it."""
        while destination in self.stacks and self.stacks[destination] != obj:
            destination = self.stacks[destination]
        return destination

    def _where(self, action: PickAndPlace) -> tuple[float, ...]:
        """Perceived positions the plan depends on (object, destination object)."""
        ctx = self.contexts["left"]
        out: list[float] = []
        # The destination as the planner sees it: a support this team stacked something on is found
        # through what covers it (its own tag is hidden; a NaN here would defeat the cache every time).
        destination = action.destination
        while destination in self.stacks and self.stacks[destination] != action.obj:
            destination = self.stacks[destination]
        for name in (action.obj, destination):
            obj = ctx.knowledge.get(name)
            if obj is None:
                continue
            try:
                out.extend(ctx.perceive(obj.tag, "head").top.tolist())
            except RobotError:
                out.append(float("nan"))
        return tuple(out)

    def _plan_for(self, robot: str, action: PickAndPlace) -> ActionPlan:
        """A plan (or the error planning gave), re-used while the perceived poses it used stay put."""
        key = (robot, action.node_id)
        where = self._where(action)
        cached = self._plans.get(key)
        # A new support under the destination (something was stacked on it) is a new plan, however
        # close its sighting is to the old one (a 2 cm layer is within a few noisy millimetres of it).
        support = self._support_of(action.destination, action.obj)
        if cached is None or not _same_place(cached[0], where) or cached[2] != support:
            cached = (where, self._plan_uncached(robot, action), support)
            self._plans[key] = cached
        result = cached[1]
        if isinstance(result, RobotError):
            raise result
        return result

    def _plan_uncached(self, robot: str, action: PickAndPlace) -> ActionPlan | RobotError:
        import time

        sides = self._sides_for(action) if robot == ONE_ROBOT else [robot]
        error: RobotError | None = None
        started = time.perf_counter()
        try:
            for side in sides:
                if robot != ONE_ROBOT and not self._targets_in_own_half(side, action):
                    error = error or _OtherHalf(f"{side} arm: {action.obj} or its destination is in the "
                                                f"other arm's half of the table")
                    continue
                try:
                    plan = self.planners[side].plan(action)
                except RobotError as exc:
                    error = error or exc
                    continue
                if robot != ONE_ROBOT and not self._in_own_half(side, plan):
                    error = error or _OtherHalf(f"{side} arm: {action.obj} or its destination is in the "
                                                f"other arm's half of the table")
                    continue
                return plan
        finally:
            self.stats.plans += 1
            self.stats.plan_time_s += time.perf_counter() - started
        assert error is not None
        return error

    def _targets_in_own_half(self, side: str, action: PickAndPlace) -> bool:
        """Cheap test before any IK: the perceived object and destination are on this arm's side."""
        ctx = self.contexts[side]
        sign = 1.0 if side == "left" else -1.0
        ys: list[float] = []
        if action.destination in self.world.scene.places:
            ys.append(self.world.scene.places[action.destination][1])
        for name in (action.obj, action.destination):
            obj = ctx.knowledge.get(name)
            if obj is not None:
                try:
                    ys.append(float(ctx.perceive(obj.tag, "head").top[1]))
                except RobotError:
                    pass
        return all(sign * y >= -SHARED_HALF_WIDTH_M for y in ys)

    def _in_own_half(self, side: str, plan: ActionPlan) -> bool:
        sign = 1.0 if side == "left" else -1.0
        points = [plan.grasp_point[1], plan.target_center[1]]
        return all(sign * y >= -SHARED_HALF_WIDTH_M for y in points)

    def _enters_zone(self, side: str, traj: SampledTrajectory) -> bool:
        key = id(traj)
        cached = self._zone_cache.get(key)
        hit = cached[1] if cached is not None and cached[0] is traj else None
        if hit is None:
            hit = False
            for i in np.linspace(0, max(0, len(traj) - 1), 10).astype(int) if len(traj) else []:
                for frame in ("gripper", "wrist"):
                    y = kin.fk(side, traj.q[i], frame)[1, 3]
                    if abs(y) < SHARED_HALF_WIDTH_M + ARM_RADIUS_M:
                        hit = True
                        break
                if hit:
                    break
            self._zone_cache[key] = (traj, hit)
        return hit

    def _gate(self, side: str, traj: SampledTrajectory) -> bool:
        """May ``side`` start ``traj`` now?  Takes or frees the shared-zone lock.

        Two reservations.  An action's first segment waits (at home) while the
        other arm runs an action whose working area - the gripper's path home,
        object, destination (the cup, for a pour), home, on the table plane -
        comes within :data:`WORK_AREA_GAP_M` of this one's (the strip lock alone
        let both arms work over the same cup), and, when its area comes near the
        other arm's home, while the other arm is on a team motion (parking for
        this action: an arm that set off before the other had swung out came
        within 4.8 cm of it).  Then each segment that
        enters the middle strip needs the strip lock.
        """
        run = next((r for r in self._running.values() if r.side == side), None)
        if len(self._robots) == 1:
            if run is not None:
                run.started = True
            return True
        if run is not None and not run.started:
            others = [r for r in self._running.values() if r is not run and r.started and r.plan is not None]
            other_moving = run.plan is not None and any(
                s != side and s in self._motions and self._near_home(run.plan, s) for s in kin.SIDES)
            # The other arm on a team motion (parking for this action, going home, coming back) near whose
            # home this action works is not yet out of its way; this action sets off once it is.
            if other_moving or (run.plan is not None and any(_areas_overlap(run.plan, o.plan) for o in others)):
                self.stats.lock_wait_steps += 1
                run.waited_steps += 1
                return False
            run.started = True
        if self._enters_zone(side, traj):
            if self._lock in (None, side):
                self._lock = side
                return True
            self.stats.lock_wait_steps += 1
            for run in self._running.values():
                if run.side == side:
                    run.waited_steps += 1
            return False
        if self._lock == side:
            self._lock = None
        return True

    def _proximal(self) -> list[np.ndarray]:
        """Per arm: (link, joint) -> whether the joint moves the link (computed once from the URDF tree)."""
        if self._masks is None:
            c, robot = self.world.client, self.world.robot
            self._masks = []
            for side in kin.SIDES:
                arm = self.world.arm(side)
                joints = list(arm.joint_indices)
                mask = np.zeros((len(arm.link_indices), len(joints)))
                for row, link in enumerate(arm.link_indices):
                    j = link
                    while j >= 0:
                        if j in joints:
                            mask[row, joints.index(j)] = 1.0
                        j = c.getJointInfo(robot, j)[16]
                self._masks.append(mask)
        return self._masks

    def _clear_steps(self, gaps: np.ndarray) -> int:
        """How many coming steps provably keep every link pair's gap above the clearance.

        Each joint keeps within its acceleration limit (the world checks what it receives), so in ``k``
        steps it turns at most ``|qd| T + a T^2 / 2`` (``T = k / 240``, speed capped at its limit), and
        moves any point of its arm at most that times :data:`JOINT_LEVER_M`; a pair closes at most the
        sum of its two links' moves."""
        masks = self._proximal()
        rates = []
        for side in kin.SIDES:
            history = self.world._kinematic[side].received
            if len(history) == 2:
                rates.append(np.abs(np.array(history[0]) - np.array(history[1])) * CONTROL_RATE_HZ)
            else:
                rates.append(BAXTER_ARM_LIMITS.velocity.copy())  # unknown: assume the worst
        room = gaps - PROXIMITY_MARGIN_M
        best = 0
        for k in (2, 4, 8, 16, 32):
            t = k / CONTROL_RATE_HZ
            moves = []
            for mask, rate in zip(masks, rates):
                turn = np.minimum(rate * t + 0.5 * BAXTER_ARM_LIMITS.acceleration * t * t,
                                  BAXTER_ARM_LIMITS.velocity * t)
                moves.append(mask @ (turn * JOINT_LEVER_M))
            if np.any(moves[0][:, None] + moves[1][None, :] >= room):
                break
            best = k
        return best

    def _watch_arms(self) -> None:
        """Clearance between the arms, every physics step: closest points between the arms' links, exact,
        but only for link pairs whose bounding boxes (grown by the query distance) overlap: the arms are
        usually far apart, and 81 exact queries every step cost more than the physics.  A step under
        :data:`PROXIMITY_MARGIN_M` counts in ``proximity_events`` and fails the running actions (``disturbed``)."""
        c, robot = self.world.client, self.world.robot
        left, right = self.world.arm("left"), self.world.arm("right")
        reach = PROXIMITY_MARGIN_M * 2
        links_l, links_r = left.link_indices, right.link_indices
        if self.world.teleports != self._teleports_seen:
            self._teleports_seen, self._watch_skip = self.world.teleports, 0
        if self._watch_skip > 0:
            # Still provably clear: the last check's gap minus the most the arms can close since.
            self._watch_skip -= 1
            return
        boxes = np.array([c.getAABB(robot, link) for link in (*links_l, *links_r)])  # (n, 2, 3)
        lo_l, hi_l = boxes[:len(links_l), 0], boxes[:len(links_l), 1]
        lo_r, hi_r = boxes[len(links_l):, 0], boxes[len(links_l):, 1]
        apart = np.maximum(np.maximum(lo_r[None] - hi_l[:, None], lo_l[:, None] - hi_r[None]), 0.0)
        gaps = np.sqrt((apart * apart).sum(axis=2))  # per link pair, a lower bound of the true distance
        if gaps.min() > reach:
            self._watch_skip = max(0, self._clear_steps(gaps) - 1)
            return
        near = np.all((lo_l[:, None] - reach <= hi_r[None]) & (lo_r[None] - reach <= hi_l[:, None]), axis=2)
        violated = False
        for i, j in zip(*np.nonzero(near)):
            a, b = links_l[i], links_r[j]
            for cp in c.getClosestPoints(robot, robot, reach, linkIndexA=a, linkIndexB=b):
                self.stats.min_arm_distance_m = min(self.stats.min_arm_distance_m, cp[8])
                if cp[8] < PROXIMITY_MARGIN_M:
                    violated = True
        if violated:
            self.stats.proximity_events += 1
            for run in self._running.values():
                if run.program is not None and run.clearance is None:
                    run.clearance = self.stats.min_arm_distance_m


JOINT_LEVER_M = np.array([1.56, 1.28, 1.18, 0.85, 0.75, 0.47, 0.35])
"""Per joint (s0 ... w2), an upper bound of its distance to any point of the arm beyond it: the summed
link lengths from it to the fingertips (fact sheet section 2, 0.27125 m wrist to endpoint, pads 3.5 mm
further) plus the 0.06 m link radius."""
PARK_SWING_RAD = 0.6
"""How far s0 swings an arm outward to park it (its gripper goes from y 0.18 to about 0.45 m)."""
WORK_AREA_GAP_M = 0.22
"""Two actions run at once only if their gripper paths on the table plane stay this far apart: the wrist
and gripper links are 0.06 m in radius, so that leaves 10 cm between them."""


def _work_area(plan: ActionPlan) -> np.ndarray:
    """The gripper's path on the table plane: home, object, (cup), destination, home (as a polyline)."""
    home = plan.home_xy if getattr(plan, "home_xy", None) is not None else None
    points = [plan.grasp_point[:2]]
    if plan.pour_point is not None:
        points.append(plan.pour_point[:2])
    points.append(plan.target_center[:2])
    if home is not None:
        points = [home] + points + [home]
    return np.array(points, dtype=float)


def _sample_polyline(points: np.ndarray, step: float = 0.02) -> np.ndarray:
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.vstack(out)


def _near_point(plan: ActionPlan, point: np.ndarray) -> bool:
    path = _sample_polyline(_work_area(plan)[1:-1] if plan.home_xy is not None else _work_area(plan))
    return bool(np.linalg.norm(path - point[None, :], axis=1).min() < WORK_AREA_GAP_M)


def _areas_overlap(a: ActionPlan, b: ActionPlan) -> bool:
    pa, pb = _sample_polyline(_work_area(a)), _sample_polyline(_work_area(b))
    gaps = np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=2)
    return bool(gaps.min() < WORK_AREA_GAP_M)


MAX_RETRIES = 1
"""Second looks (go home, look with the head, plan anew) an action gets after a failure before its verdict."""
REPLAN_DISTANCE_M = 0.015
"""A cached plan is re-used while the objects it used are seen within this distance (head noise is 4 mm)."""


def _same_place(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    if len(a) != len(b):
        return False
    diff = np.abs(np.asarray(a) - np.asarray(b))
    return bool(np.all(np.isfinite(diff)) and diff.max() <= REPLAN_DISTANCE_M)


class _OtherHalf(RobotError):
    kind = UNREACHABLE
