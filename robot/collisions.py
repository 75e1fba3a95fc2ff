"""Collision queries of the simulated Baxter: an arm against the world, the fingers against objects.

Why apart from the world: planning asks these questions of hypothetical arm
configurations (IK candidates, sampled trajectory points) and the grasp code
of contacts; neither builds nor steps anything.  The world keeps thin methods
of the same names for its callers.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterable, Sequence

if TYPE_CHECKING:  # pragma: no cover
    from htask.robot.world import World


@dataclass(frozen=True)
class Proximity:
    """One near or touching pair: an arm link and some other body/link, signed distance in m."""

    arm_link: int
    other_body: int
    other_link: int
    distance: float
    what: str


def arm_collisions(world: "World", side: str, margin: float = 0.0, q: Sequence[float] | None = None,
                   ignore: Iterable[int] = ()) -> list[Proximity]:
    """Pairs closer than ``margin`` between this arm and the world.

    Checks the arm's links against every object, the table, the floor, the
    robot's torso/pedestal/head and the other arm.  With ``q`` the arm is
    put there for the query and put back afterwards (joint states restored).
    ``ignore`` lists body ids to skip (e.g. the held object).
    """
    c = world.client
    saved = None
    joints = list(world.arm(side).joint_indices)
    if q is not None:
        saved = c.getJointStates(world.robot, joints)
        c.resetJointStatesMultiDof(world.robot, joints, [[float(v)] for v in q])
    ignore = set(ignore)
    other = world.arm("right" if side == "left" else "left")
    own = set(world.solid_links[side])
    found: list[Proximity] = []
    try:
        # Arm vs. separate bodies: one query per body covers every robot link; keep this arm's.
        for body in (world.table, world.ground, *world.bodies.ids):
            if body in ignore:
                continue
            what = "table" if body == world.table else "floor" if body == world.ground else "object"
            for cp in c.getClosestPoints(world.robot, body, margin):
                if cp[3] in own:
                    found.append(Proximity(cp[3], body, cp[4], cp[8], what))
        # Arm vs. the robot's own body and the other arm: exact queries only where the AABBs,
        # grown by the margin, overlap (a few pairs instead of hundreds).
        boxes = {link: c.getAABB(world.robot, link) for link in
                 (*world.solid_links[side], *world.solid_links[other.side], *world.body_links)}
        shoulders = set(world.solid_links[side][:2])  # the shoulder links sit on the torso by design
        for link in world.solid_links[side]:
            lo, hi = boxes[link]
            for other_link, what in [(b, "body") for b in world.body_links] + \
                    [(o, "other_arm") for o in world.solid_links[other.side]]:
                if what == "body" and link in shoulders:
                    continue
                olo, ohi = boxes[other_link]
                if any(lo[k] - margin > ohi[k] or olo[k] - margin > hi[k] for k in range(3)):
                    continue
                for cp in c.getClosestPoints(world.robot, world.robot, margin, linkIndexA=link,
                                             linkIndexB=other_link):
                    found.append(Proximity(link, world.robot, other_link, cp[8], what))
    finally:
        if saved is not None:
            c.resetJointStatesMultiDof(world.robot, joints, [[state[0]] for state in saved],
                                       targetVelocities=[[state[1]] for state in saved])
    return found


def bodies_touching_pads(world: "World", side: str) -> set[int]:
    """Object bodies in contact with both finger pads or blades of ``side`` (grasp check)."""
    c = world.client
    arm = world.arm(side)
    touching = []
    for finger, pad in zip(arm.finger_links, arm.pad_links):
        bodies = set()
        for link in sorted({finger, pad}):
            for cp in c.getContactPoints(bodyA=world.robot, linkIndexA=link):
                if world.bodies.has(cp[2]):
                    bodies.add(cp[2])
        touching.append(bodies)
    return touching[0] & touching[1]

def set_finger_contacts(world: "World", side: str, body: int, enabled: bool) -> None:
    """Switch the contact pairs between ``side``'s fingers and ``body`` on or off (grasp code only)."""
    arm = world.arm(side)
    for link in sorted(set(arm.finger_links + arm.pad_links)):
        world.client.setCollisionFilterPair(world.robot, body, link, -1, 1 if enabled else 0)
