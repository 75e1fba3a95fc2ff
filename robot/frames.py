"""Where the robot's links and URDF frames are in the world, merged fixed links included.

The URDF is loaded with ``URDF_MERGE_FIXED_LINKS``, so frames on fixed joints
(endpoint, cameras, finger tips) have no PyBullet link of their own: their pose
is the carrying link's pose times the fixed offset :mod:`htask.robot.urdf_frames`
reads from the URDF.  Nothing here depends on link numbering.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from htask.robot.world import World


def link_pose(world: "World", link: int) -> tuple[np.ndarray, np.ndarray]:
    """World pose (position, quaternion xyzw) of a robot link's URDF frame."""
    state = world.client.getLinkState(world.robot, link, computeForwardKinematics=True)
    return np.array(state[4]), np.array(state[5])

def frame_pose(world: "World", name: str) -> tuple[np.ndarray, np.ndarray]:
    """World pose (position, quaternion xyzw) of the URDF link frame ``name``, merged or not."""
    link = world.link_index(name)
    if link >= 0:
        position, quat = world.link_pose(link)
    else:  # the base: its URDF frame from the centre-of-mass pose PyBullet reports
        c = world.client
        com_pos, com_orn = c.getBasePositionAndOrientation(world.robot)
        local_pos, local_orn = c.getDynamicsInfo(world.robot, -1)[3:5]
        inv_pos, inv_orn = c.invertTransform(local_pos, local_orn)
        position, quat = (np.array(v) for v in c.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn))
    offset = world.frame_offsets.get(name)
    if offset is None:
        return position, quat
    pos, orn = world.client.multiplyTransforms(position.tolist(), quat.tolist(), offset[0], offset[1])
    return np.array(pos), np.array(orn)
