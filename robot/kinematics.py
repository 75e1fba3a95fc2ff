"""Baxter's arm kinematics as data, and a pure-numpy forward kinematics.

Why a second FK next to PyBullet's: IK (``htask.robot.ik``) iterates thousands
of times and must not touch the physics world, and the URDF generator
(``htask.robot.urdf_gen``) writes its joint origins from *these* tables, so the
URDF, the numpy FK and the IK can never drift apart.  Every number comes from
``../shared/baxter/FACTS.md`` (Rethink's ``baxter_base.urdf.xacro`` and
``rethink_electric_gripper.xacro``, BSD-3-Clause); section numbers below refer
to that fact sheet.

Frames: all poses here are in Baxter's ``base`` frame (x forward, y left,
z up).  The world builder puts ``base`` at ``(0, 0, BASE_HEIGHT_M)``.

API
---
``ARMS["left"|"right"]``: :class:`ArmSpec` (joint names, limits, mount).
``NAMED_POSES[pose][side]``: joint vectors for ``untuck``, ``neutral``, ``tuck``.
``fk(side, q, frame="gripper")``: 4x4 pose of ``hand``/``gripper`` (endpoint)
or of any chain frame; ``fk_frames`` gives every joint frame (for Jacobians).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

HALF_PI = 1.57079632679
BASE_HEIGHT_M = 0.93  # Baxter's base frame above the floor on its standard pedestal (fact sheet section 1)
GRIPPER_CLEARANCE_M = 0.016
"""Free space the open gripper needs beside an object: Baxter's paddle-tip faces open to 57.7 mm
(fact sheet section 5), 8.9 mm beyond each side of a 40 mm object, plus the 6.5 mm pad.  Two objects
closer than this cannot be picked without the fingers landing on the neighbour; the scene format
keeps them :data:`htask.recipes.scene.MIN_OBJECT_GAP_M` apart."""
SIDES = ("left", "right")
JOINT_SUFFIXES = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")
LINK_NAMES = ("upper_shoulder", "lower_shoulder", "upper_elbow", "lower_elbow",
              "upper_forearm", "lower_forearm", "wrist")
"""Child link of each arm joint, in joint order (the link the joint turns)."""

# Section 2: child joint frame in the parent link frame (xyz, fixed-axis rpy); all axes local z.
ARM_JOINT_ORIGINS: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (
    ((0.055695, 0.0, 0.011038), (0.0, 0.0, 0.0)),                  # s0: arm_mount -> upper_shoulder
    ((0.069, 0.0, 0.27035), (-HALF_PI, 0.0, 0.0)),                 # s1: upper_shoulder -> lower_shoulder
    ((0.102, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI)),                  # e0: lower_shoulder -> upper_elbow
    ((0.069, 0.0, 0.26242), (-HALF_PI, -HALF_PI, 0.0)),            # e1: upper_elbow -> lower_elbow
    ((0.10359, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI)),                # w0: lower_elbow -> upper_forearm
    ((0.01, 0.0, 0.2707), (-HALF_PI, -HALF_PI, 0.0)),              # w1: upper_forearm -> lower_forearm
    ((0.115975, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI)),               # w2: lower_forearm -> wrist
)
LOWER = (-1.70167993878, -2.147, -3.05417993878, -0.05, -3.059, -1.57079632679, -3.059)
UPPER = (1.70167993878, 1.047, 3.05417993878, 2.618, 3.059, 2.094, 3.059)
VELOCITY = (1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0)   # URDF velocity limits, rad/s (section 2)
EFFORT = (50.0, 50.0, 50.0, 50.0, 15.0, 15.0, 15.0)  # N*m (xacro values; s1 is 100 in the old static URDF)
JOINT_DAMPING = 0.7

MOUNT_XYZ = {"left": (0.024645, 0.219645, 0.118588), "right": (0.024645, -0.219645, 0.118588)}
MOUNT_YAW = {"left": 0.7854, "right": -0.7854}

# Section 5: end-effector chain (electric gripper, extended_narrow fingers, slot 2).
HAND_OFFSET_Z = 0.11355           # wrist -> hand
GRIPPER_BASE_OFFSET_Z = 0.025     # hand -> gripper_base
FINGER_LENGTH = 0.1127            # extended fingers
ENDPOINT_OFFSET_Z = FINGER_LENGTH + 0.02  # gripper_base -> gripper (endpoint) = 0.1327
FINGER_TRAVEL = 0.020833          # each finger, m; q = 0 is closed
FINGER_WIDTH = 0.01725            # narrow fingers: lateral offset of the blade
SLOT = 2
L_FINGER_OFFSET = (SLOT - 1) * 0.0095 - 0.011     # -0.0015
R_FINGER_OFFSET = -(SLOT - 1) * 0.0095 + 0.011    # +0.0015
FINGER_EFFORT = 20.0
FINGER_VELOCITY = 5.0             # placeholder in the source URDF

HEAD_PAN_LIMITS = (-1.3963, 1.3963)

# Section 3: named poses, joint order s0..w2.
NAMED_POSES: dict[str, dict[str, tuple[float, ...]]] = {
    "untuck": {"left": (-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50),
               "right": (0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50)},
    "neutral": {"left": (0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0),
                "right": (0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0)},
    "tuck": {"left": (-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0),
             "right": (1.0, -2.07, -3.0, 2.55, -0.0, 0.01, 0.0)},
}


@dataclass(frozen=True)
class ArmSpec:
    """One arm's joints and limits, in the order s0, s1, e0, e1, w0, w1, w2."""

    side: str
    joint_names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    velocity: tuple[float, ...]
    effort: tuple[float, ...]
    finger_joint_names: tuple[str, str]
    endpoint_link: str
    hand_camera_link: str

    @property
    def prefix(self) -> str:
        return self.side

    def within_limits(self, q: np.ndarray | tuple[float, ...], tol: float = 1e-9) -> bool:
        arr = np.asarray(q, dtype=float)
        return bool(np.all(arr >= np.asarray(self.lower) - tol) and np.all(arr <= np.asarray(self.upper) + tol))


def _spec(side: str) -> ArmSpec:
    letter = side[0]
    return ArmSpec(side, tuple(f"{side}_{s}" for s in JOINT_SUFFIXES), LOWER, UPPER, VELOCITY, EFFORT,
                   (f"{letter}_gripper_l_finger_joint", f"{letter}_gripper_r_finger_joint"),
                   f"{side}_gripper", f"{side}_hand_camera")


ARMS: dict[str, ArmSpec] = {side: _spec(side) for side in SIDES}


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def transform(xyz: tuple[float, float, float], rpy: tuple[float, float, float]) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rpy_matrix(*rpy)
    t[:3, 3] = xyz
    return t


def rot_z(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    t = np.eye(4)
    t[:2, :2] = [[c, -s], [s, c]]
    return t


_ORIGINS = [transform(xyz, rpy) for xyz, rpy in ARM_JOINT_ORIGINS]
_ORIGIN_STACK = np.array(_ORIGINS)
_HAND = transform((0.0, 0.0, HAND_OFFSET_Z), (0.0, 0.0, 0.0))
_GRIPPER = transform((0.0, 0.0, HAND_OFFSET_Z + GRIPPER_BASE_OFFSET_Z + ENDPOINT_OFFSET_Z), (0.0, 0.0, 0.0))


def mount_transform(side: str) -> np.ndarray:
    """``base`` -> ``<side>_arm_mount`` (torso sits on base with zero offset)."""
    return transform(MOUNT_XYZ[side], (0.0, 0.0, MOUNT_YAW[side]))


_MOUNTS = {side: mount_transform(side) for side in SIDES}


def fk_frames(side: str, q: np.ndarray | tuple[float, ...]) -> list[np.ndarray]:
    """Frames of the seven joint-child links (after each joint turned), then hand and gripper.

    Returns nine 4x4 matrices in ``base``: index i < 7 is the link turned by
    joint i (its z axis is that joint's axis), 7 is ``hand``, 8 is ``gripper``.
    """
    # origin @ Rz(angle) only mixes the origin's first two columns, so all seven joint transforms
    # are built at once from the stacked origins (no 4x4 eye/assign per joint: IK calls this
    # thousands of times per plan), then chained.
    angles = np.asarray(q, dtype=float)
    c = np.cos(angles)[:, None]
    s = np.sin(angles)[:, None]
    local = _ORIGIN_STACK.copy()
    local[:, :, 0] = c * _ORIGIN_STACK[:, :, 0] + s * _ORIGIN_STACK[:, :, 1]
    local[:, :, 1] = c * _ORIGIN_STACK[:, :, 1] - s * _ORIGIN_STACK[:, :, 0]
    t = _MOUNTS[side]
    frames = []
    for joint in local:
        t = t.dot(joint)  # ndarray.dot: half the call overhead of @ for 4x4 matrices
        frames.append(t)
    frames.append(t.dot(_HAND))
    frames.append(t.dot(_GRIPPER))
    return frames


def fk(side: str, q: np.ndarray | tuple[float, ...], frame: str = "gripper") -> np.ndarray:
    """4x4 pose in ``base`` of ``hand``, ``gripper`` (endpoint) or ``wrist``."""
    index = {"wrist": 6, "hand": 7, "gripper": 8}[frame]
    return fk_frames(side, q)[index]


def jacobian(side: str, q: np.ndarray | tuple[float, ...], frame: str = "gripper") -> tuple[np.ndarray, np.ndarray]:
    """Geometric Jacobian (6x7: linear rows, then angular) and the frame's pose."""
    frames = fk_frames(side, q)
    tip = frames[{"wrist": 6, "hand": 7, "gripper": 8}[frame]]
    p = tip[:3, 3]
    joints = np.array(frames[:7])
    z = joints[:, :3, 2]                                  # joint axes, 7x3
    r = p - joints[:, :3, 3]                              # joint origin -> tip
    jac = np.empty((6, 7))
    jac[0] = z[:, 1] * r[:, 2] - z[:, 2] * r[:, 1]        # z x r, written out (np.cross is slow for 3-vectors)
    jac[1] = z[:, 2] * r[:, 0] - z[:, 0] * r[:, 2]
    jac[2] = z[:, 0] * r[:, 1] - z[:, 1] * r[:, 0]
    jac[3:] = z.T
    return jac, tip
