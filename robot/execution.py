"""One arm's plan (:mod:`htask.robot.planning`) run in the physics, one step per ``next()``.

Why apart from planning: a plan is data decided from perception before the
arm moves; running it is a generator the team interleaves with the other arm
and the physics, re-targeting the Ruckig approach when the hand camera sees
the object move, checking the grasp as it carries.  Whether the action
*succeeded* is neither's to say: :func:`htask.robot.oracle.judge` decides on
the true world state after the arm let go (the ravens layout).
"""

from __future__ import annotations

from typing import Callable, Generator

import numpy as np

from htask.core.errors import ObjectMoved, RobotError
from htask.recipes.team import ActionOutcome
from htask.robot import grasp as grasping
from htask.robot.online import OnlineMove
from htask.robot.planning import (
    GRASP_SETTLE_STEPS,
    POUR_HOLD_STEPS,
    SETTLE_STEPS,
    ActionPlan,
    ArmContext,
    Segment,
    above_table,
    grasp_depth,
)
from htask.robot.trajectory import SampledTrajectory, time_parametrize

REPERCEIVE_EVERY = 12
CLOSE_LOOK_STEPS = 12
"""Still frames (50 ms) the hand camera takes at the pre-grasp point before the approach."""
RETARGET_THRESHOLD_M = 0.004
FOLLOW_LIMIT_M = 0.03
"""The approach follows a moved object this far from where it was planned; beyond, the arm stops, looks again
from home and plans anew (:class:`htask.core.errors.ObjectMoved`): chasing it farther pushed it away."""
MOVED_M = 0.015
"""A hand sighting this far from the running mean means the object was moved (noise is 1.5 mm)."""
SLIP_CHECK_EVERY = 8


def _play(ctx: ArmContext, traj: SampledTrajectory, on_step: Callable[[int], None] | None = None
          ) -> Generator[None, None, None]:
    """Command one sample per physics step (the caller steps the world after each yield)."""
    if traj.empty:
        return
    ctx.monitor.check(traj.q, traj.qd, traj.qdd)
    world, side = ctx.world, ctx.side
    # Rows as plain lists once per segment: indexing numpy rows every step costs more than the command.
    qs, qds = traj.q.tolist(), traj.qd.tolist()
    command = world.set_arm_targets
    for i in range(1, len(qs)):
        command(side, qs[i], qds[i])
        if on_step is not None:
            on_step(i)
        yield


def _from_here(seg: Segment, q_now: np.ndarray) -> Segment:
    """``seg`` re-timed to start at ``q_now`` when the arm is not at its planned start.

    After Ruckig re-targeted the approach (the object was moved), the hand
    grasps away from the planned grasp configuration; the lift then starts
    from there and joins the planned path at its next waypoint, instead of
    the hand snapping back to the planned start with the object in it.
    """
    traj = seg.traj
    if traj.empty or traj.waypoints is None or np.max(np.abs(traj.q[0] - q_now)) <= 1e-6:
        return seg
    return Segment(seg.name, time_parametrize(np.vstack([q_now, traj.waypoints[1:]])), seg.holding)


def _hold(ctx: ArmContext, q: np.ndarray, steps: int) -> Generator[None, None, None]:
    q_list = np.asarray(q, dtype=float).tolist()
    for _ in range(steps):
        ctx.world.set_arm_targets(ctx.side, q_list)  # no velocities: at rest
        yield


def execute(ctx: ArmContext, plan: ActionPlan, gate: Callable[[str, SampledTrajectory], bool] | None = None,
            notify: Callable[[str], None] | None = None) -> Generator[None, None, ActionOutcome]:
    """Run a plan one physics step per ``next()``; returns how the program ended, not whether it worked.

    A program that ran to its end returns ``success=True`` with ``details["completed"]``: the verdict is
    the oracle's (:func:`htask.robot.oracle.judge`, asked by the team, which holds the true state the
    program never reads).  A program that stopped returns the typed failure.

    ``notify(moment)`` (optional) is told ``"pouring"`` at the end of the pour's
    hold, while the object is tilted over the cup.  ``gate(side, trajectory)``
    (optional) is asked before each segment; while
    it answers False the arm holds still (the team's shared-zone lock).
    """
    world, side = ctx.world, ctx.side
    start_steps = world.steps
    held: grasping.Grasp | None = None

    def wait(traj: SampledTrajectory, q: np.ndarray) -> Generator[None, None, None]:
        if gate is None:
            return
        while not gate(side, traj):
            world.set_arm_targets(side, q)
            yield

    try:
        world.set_gripper(side, 1.0)
        yield from wait(plan.to_hover.traj, ctx.home)
        yield from _play(ctx, plan.to_hover.traj)
        yield from wait(plan.descend.traj, plan.q_hover)
        yield from _play(ctx, plan.descend.traj)
        # Approach: Ruckig, re-targeted when the hand camera sees the object elsewhere.
        zero = np.zeros((2, 7))
        yield from wait(SampledTrajectory(np.zeros(2), np.array([plan.q_pregrasp, plan.q_grasp]), zero, zero),
                        plan.q_pregrasp)
        depth = grasp_depth(plan.obj)
        # A close look first: the hand camera (1.5 mm noise) over CLOSE_LOOK_STEPS still frames, and the hand
        # re-aimed above where it sees the object.  The head's sighting (4 mm a axis, more at the table's
        # sides) left the open fingers up to a centimetre off, onto a cup's rim.
        look: list[np.ndarray] = []
        hold = plan.q_pregrasp.tolist()
        for _ in range(CLOSE_LOOK_STEPS):
            seen = ctx.perceive(plan.obj.tag, f"{side}_hand")
            look.append(above_table(ctx, seen.top - np.array([0.0, 0.0, depth])))
            world.set_arm_targets(side, hold)
            yield
        close = np.mean(look, axis=0)
        drift = float(np.linalg.norm(close[:2] - plan.grasp_point[:2]))
        if drift > FOLLOW_LIMIT_M:
            raise ObjectMoved(f"{plan.obj.instance} is {drift * 100:.1f} cm from where the head saw it")
        q_start = plan.q_pregrasp
        if drift > RETARGET_THRESHOLD_M:
            above = close.copy()
            above[2] = plan.q_pregrasp_height
            q_start = ctx.ik.solve_top_down(above, plan.yaw, seed=plan.q_pregrasp, allow_flip=False).q
            yield from _play(ctx, time_parametrize(np.array([plan.q_pregrasp, q_start])))
        q_goal = plan.q_grasp if drift <= RETARGET_THRESHOLD_M else \
            ctx.ik.solve_top_down(close, plan.yaw, seed=q_start, allow_flip=False).q
        move = OnlineMove(q_start, q_goal)
        grasp_point = close if drift > RETARGET_THRESHOLD_M else plan.grasp_point.copy()
        qs, qds, qdds = [], [], []
        steps = 0
        sightings: list[np.ndarray] = list(look)
        while True:
            if steps % REPERCEIVE_EVERY == 0:
                seen = ctx.perceive(plan.obj.tag, f"{side}_hand")
                point = above_table(ctx, seen.top - np.array([0.0, 0.0, depth]))
                if sightings and np.linalg.norm(point[:2] - np.mean(sightings, axis=0)[:2]) > MOVED_M:
                    sightings = []  # a jump, not noise: the object was moved
                sightings.append(point)
                estimate = np.mean(sightings, axis=0)
                drift = float(np.linalg.norm(estimate[:2] - plan.grasp_point[:2]))
                if drift > FOLLOW_LIMIT_M:
                    raise ObjectMoved(f"{plan.obj.instance} moved {drift * 100:.1f} cm during the approach")
                if np.linalg.norm(estimate[:2] - grasp_point[:2]) > RETARGET_THRESHOLD_M:
                    grasp_point = estimate
                    move.retarget(ctx.ik.solve_top_down(grasp_point, plan.yaw, seed=move.target,
                                                        allow_flip=False).q)
            state = move.step()
            qs.append(state.q)
            qds.append(state.qd)
            qdds.append(state.qdd)
            world.set_arm_targets(side, state.q, state.qd)
            steps += 1
            yield
            if state.finished:
                break
        ctx.monitor.check(np.array(qs), np.array(qds), np.array(qdds))
        q_now = move.q
        yield from _hold(ctx, q_now, GRASP_SETTLE_STEPS)
        world.set_gripper(side, 0.0, force=grasping.GRIP_FORCE_N)
        yield from _hold(ctx, q_now, grasping.CLOSE_STEPS)
        held = grasping.attach(world, side, grasp_point)
        plan_details = {"retargets": move.retargets + (1 if drift > RETARGET_THRESHOLD_M else 0)}
        for index, seg in enumerate(plan.after_grasp):
            if index == 0:
                seg = _from_here(seg, q_now)
            yield from wait(seg.traj, seg.traj.q[0] if len(seg.traj) else q_now)

            def slip_check(i: int) -> None:
                if i % SLIP_CHECK_EVERY == 0:
                    grasping.check_slip(world, held)

            yield from _play(ctx, seg.traj, slip_check)
            if plan.pour_segments and index == plan.pour_segments[0]:
                yield from _hold(ctx, seg.traj.q[-1], POUR_HOLD_STEPS)
                if notify is not None:
                    notify("pouring")  # fully tilted over the cup: the team's oracle may look now
            grasping.check_slip(world, held)
        grasping.release(world, held)
        q_release = plan.after_grasp[-1].traj.q[-1]
        yield from _hold(ctx, q_release, grasping.OPEN_STEPS)
        grasping.restore_contacts(world, held)
        held = None
        for seg in plan.after_release:
            yield from wait(seg.traj, seg.traj.q[0])
            yield from _play(ctx, seg.traj)
        yield from _hold(ctx, ctx.home, SETTLE_STEPS)
    except RobotError as exc:
        was_held = held is not None
        if held is not None:
            grasping.release(world, held)
            grasping.restore_contacts(world, held)
        return ActionOutcome(False, (world.steps - start_steps) * world.time_step, exc.kind, str(exc),
                             {"held": was_held})
    duration = (world.steps - start_steps) * world.time_step
    return ActionOutcome(True, duration, None, "", {**plan_details, "completed": True})
