"""Where each URDF link's frame sits once PyBullet has merged the fixed links away.

Why: the world loads Baxter with ``URDF_MERGE_FIXED_LINKS``.  Of the URDF's 44
links only those behind a moving joint (and the root) stay rigid bodies of
their own; every link hung on a ``fixed`` joint (the endpoint
``left_gripper``, the hand cameras, the finger tips, torso, pedestal, head
spheres, ...) becomes part of its nearest moving ancestor.  That roughly
halves the Featherstone cost of a physics step, but those frames are then no
PyBullet link indices any more.  This module reads the URDF once and says,
for every link name, which surviving link carries it and at which fixed
offset, so callers look frames up by *name* and never by a hard-coded or
unmerged index.

``merged_frames(path)`` -> ``{link name: MergedFrame}``; cached per path.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from htask.robot.kinematics import transform


@dataclass(frozen=True)
class MergedFrame:
    """A URDF link frame as a fixed offset in the frame of the link that carries it after merging."""

    name: str
    body_link: str
    """The surviving link (the root link's name for frames merged into the base)."""
    offset: np.ndarray
    """4x4 pose of this frame in ``body_link``'s URDF frame (identity for a surviving link)."""

    @property
    def merged(self) -> bool:
        return self.body_link != self.name

    @property
    def offset_quaternion(self) -> tuple[float, float, float, float]:
        """The offset's rotation as a PyBullet quaternion (x, y, z, w)."""
        return quaternion_from_matrix(self.offset[:3, :3])


def quaternion_from_matrix(r: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method: the largest pivot)."""
    trace = float(r[0, 0] + r[1, 1] + r[2, 2])
    if trace > 0.0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = ((r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s)
    elif r[0, 0] >= r[1, 1] and r[0, 0] >= r[2, 2]:
        s = 2.0 * np.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = (0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s)
    elif r[1, 1] >= r[2, 2]:
        s = 2.0 * np.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        q = ((r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s)
    else:
        s = 2.0 * np.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        q = ((r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s)
    norm = float(np.sqrt(sum(v * v for v in q)))
    return (float(q[0]) / norm, float(q[1]) / norm, float(q[2]) / norm, float(q[3]) / norm)


def _floats(text: str | None, default: tuple[float, float, float]) -> tuple[float, float, float]:
    if not text:
        return default
    values = tuple(float(v) for v in text.split())
    return (values[0], values[1], values[2])


@functools.lru_cache(maxsize=4)
def merged_frames(path: str | Path) -> dict[str, MergedFrame]:
    """Every link of the URDF at ``path``, resolved to its carrier after fixed-link merging."""
    root = ET.parse(str(path)).getroot()
    links = [link.get("name") for link in root.findall("link")]
    parent_joint: dict[str, tuple[str, str, np.ndarray]] = {}
    for joint in root.findall("joint"):
        child = joint.find("child").get("link")
        parent = joint.find("parent").get("link")
        origin = joint.find("origin")
        xyz = _floats(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0))
        rpy = _floats(origin.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0))
        parent_joint[child] = (joint.get("type"), parent, transform(xyz, rpy))
    frames: dict[str, MergedFrame] = {}
    for name in links:
        offset = np.eye(4)
        carrier = name
        while carrier in parent_joint and parent_joint[carrier][0] == "fixed":
            _, parent, origin = parent_joint[carrier]
            offset = origin @ offset
            carrier = parent
        frames[name] = MergedFrame(name, carrier, offset)
    return frames
