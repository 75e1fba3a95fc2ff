"""Grasps that hold because the gripper really closed on the object.

How an object comes to move with the hand, in two layers:

1. **Contact and friction.**  The fingers close under position control with a
   capped force (:data:`GRIP_FORCE_N` per finger) and squeeze the object; pads
   and objects have real friction coefficients (set by the world).
2. **A fixed constraint, created only when the grasp is physically there.**
   PyBullet friction grasps creep and jitter over seconds of carrying, so once
   the closed gripper is verifiably *at* the object a fixed joint is added
   between the gripper endpoint link and the object, at their current relative
   pose (so nothing jumps).  It is created only when **all** of these hold
   after closing (the stated tolerance):

   * both finger sides (blade or pad) are in contact with the same object body
     (the body comes from the contact points, never from a name lookup);
   * the fingers stopped on it: opening above :data:`MIN_CLOSED_OPENING`
     (fully shut means nothing is between them);
   * the endpoint is within :data:`ATTACH_TOLERANCE_M` (1.5 cm) of the grasp
     point the planner aimed at.

   The constraint's ``maxForce`` is the friction the fingers could transmit,
   ``2 * mu * GRIP_FORCE_N`` (:data:`HOLD_FORCE_N`), so an object too heavy
   for that grip, or one yanked by a collision, still gets away.

While the constraint holds, the contact pairs between the fingers and the
held object are switched off and the fingers are held at the opening they
closed to.  Why: both layers transmit the same grip, and the finger contacts
are rows of the robot's 19-DOF multibody in Bullet's solver - about 135 us a
step, more than the rest of the world together.  The held object still
collides with everything else (table, other objects, the rest of the robot).
The object is released with the pairs still off (it drops the last few
millimetres onto its support as the fingers open); :func:`restore_contacts`
switches them back on once the fingers are open.

Slip detection: while holding, the object's pose in the endpoint frame is
compared with the pose at grasp time; a drift beyond :data:`SLIP_TOLERANCE_M`
(2 cm) or losing contact on both fingers raises
:class:`htask.core.errors.GraspSlipped`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from htask.core.errors import GraspSlipped, RobotError
from htask.core.failures import SLIPPED

if TYPE_CHECKING:
    from htask.robot.world import World

GRIP_FORCE_N = 20.0
"""Finger effort from the URDF (fact sheet section 5: effort 20)."""
FRICTION_MU = 1.0
HOLD_FORCE_N = 2 * FRICTION_MU * GRIP_FORCE_N
ATTACH_TOLERANCE_M = 0.015
MIN_CLOSED_OPENING = 0.05
"""Opening fraction (0 closed .. 1 open) below which the fingers are shut on nothing."""
SLIP_TOLERANCE_M = 0.02
CLOSE_STEPS = 60
"""Control steps (0.25 s) given to the fingers to close; they travel 20.8 mm at up to 5 m/s in the URDF."""
OPEN_STEPS = 48


@dataclass
class Grasp:
    """A held object: the body (from contacts), the constraint, and the relative pose at grasp time."""

    side: str
    body: int
    constraint: int
    offset_position: np.ndarray
    offset_orientation: np.ndarray
    endpoint_error_m: float
    opening: float


class NoGrasp(RobotError):
    """Closing the gripper did not produce a grasp (nothing between the fingers, or off target)."""

    kind = SLIPPED


def _relative_pose(world: "World", side: str, body: int) -> tuple[np.ndarray, np.ndarray]:
    c = world.client
    e_pos, e_orn = world.endpoint_pose(side)
    o_pos, o_orn = c.getBasePositionAndOrientation(body)
    inv_pos, inv_orn = c.invertTransform(e_pos.tolist(), e_orn.tolist())
    rel_pos, rel_orn = c.multiplyTransforms(inv_pos, inv_orn, o_pos, o_orn)
    return np.array(rel_pos), np.array(rel_orn)


def attach(world: "World", side: str, grasp_point: Sequence[float],
           tolerance_m: float = ATTACH_TOLERANCE_M) -> Grasp:
    """Create the fixed constraint if (and only if) the closed gripper holds an object at ``grasp_point``.

    Call after the fingers have been commanded closed and given
    :data:`CLOSE_STEPS` steps.  Raises :class:`NoGrasp` with the reason otherwise.
    """
    opening = world.gripper_opening(side)
    bodies = world.bodies_touching_pads(side)
    if opening < MIN_CLOSED_OPENING:
        raise NoGrasp(f"{side} gripper closed on nothing (opening {opening:.2f})")
    if len(bodies) != 1:
        raise NoGrasp(f"{side} gripper: {len(bodies)} object(s) between both fingers, need exactly one")
    body = next(iter(bodies))
    e_pos, _ = world.endpoint_pose(side)
    error = float(np.linalg.norm(e_pos - np.asarray(grasp_point, dtype=float)))
    if error > tolerance_m:
        raise NoGrasp(f"{side} gripper is {error * 100:.1f} cm from the grasp point (tolerance "
                      f"{tolerance_m * 100:.1f} cm)")
    rel_pos, rel_orn = _relative_pose(world, side, body)
    arm = world.arm(side)
    # The constraint hangs on the physical link carrying the endpoint frame (the wrist, once fixed links are
    # merged), and PyBullet wants its parent frame in that link's centre-of-mass frame.
    c = world.client
    com_pos, com_orn = c.getLinkState(world.robot, arm.endpoint_link, computeForwardKinematics=True)[:2]
    o_pos, o_orn = c.getBasePositionAndOrientation(body)
    inv_pos, inv_orn = c.invertTransform(com_pos, com_orn)
    in_link_pos, in_link_orn = c.multiplyTransforms(inv_pos, inv_orn, o_pos, o_orn)
    constraint = c.createConstraint(
        world.robot, arm.endpoint_link, body, -1, world.p.JOINT_FIXED, [0, 0, 0],
        parentFramePosition=list(in_link_pos), childFramePosition=[0, 0, 0],
        parentFrameOrientation=list(in_link_orn), childFrameOrientation=[0, 0, 0, 1])
    world.client.changeConstraint(constraint, maxForce=HOLD_FORCE_N)
    world.set_gripper(side, opening, force=GRIP_FORCE_N)  # stay where they stopped on the object
    world.set_finger_contacts(side, body, False)
    return Grasp(side, body, constraint, rel_pos, rel_orn, error, opening)


def check_slip(world: "World", grasp: Grasp, tolerance_m: float = SLIP_TOLERANCE_M) -> float:
    """Drift (m) of the held object from its grasp-time pose in the hand; raise GraspSlipped beyond tolerance."""
    if not world.has_body(grasp.body):
        raise GraspSlipped(f"{grasp.side} gripper: the held object is gone (removed from the world)")
    rel_pos, _ = _relative_pose(world, grasp.side, grasp.body)
    drift = float(np.linalg.norm(rel_pos - grasp.offset_position))
    if drift > tolerance_m:
        raise GraspSlipped(f"{grasp.side} gripper: the object slipped {drift * 100:.1f} cm in the hand")
    return drift


def release(world: "World", grasp: Grasp | None) -> None:
    """Remove the constraint (if any) and open the fingers; the caller gives them :data:`OPEN_STEPS` steps,
    then calls :func:`restore_contacts`."""
    if grasp is not None:
        if grasp.constraint not in world.removed_constraints:  # gone with its object otherwise
            try:
                world.client.removeConstraint(grasp.constraint)
            except Exception:  # already removed by a reset
                pass
        world.set_gripper(grasp.side, 1.0)


def restore_contacts(world: "World", grasp: Grasp | None) -> None:
    """Switch the finger-object contact pairs back on; call once the fingers have opened.

    Not at :func:`release` itself: the fingers still sit where they closed,
    and the object may have shifted a millimetre in the hand while carried,
    so switching contacts on there would start from a small overlap and kick
    a light object off its support.
    """
    if grasp is not None:
        try:
            world.set_finger_contacts(grasp.side, grasp.body, True)
        except Exception:  # the body is gone (removed from the world)
            pass
