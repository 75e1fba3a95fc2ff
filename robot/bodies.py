"""The scene's objects as PyBullet bodies: how each is made, where it starts, which tag it carries.

Why apart from the world: the world builds and steps the physics; this is
the bookkeeping of what is on the table, and the one place that knows which
body carries which tag.  Perception reads tags only through the
:class:`TagSource` protocol (``world.bodies``), so it never reaches into the
world's private state; the rest of the robot's code finds objects through
tag detections, and ground truth for judging is :mod:`htask.robot.oracle`'s.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from htask.recipes.scene import SceneObject

TAG_SIZE = 0.02  # edge of the square tag plate on each object's top face (visual only)
TAG_THICKNESS = 0.001
OBJECT_FRICTION = 1.0


class TagSource(Protocol):
    """What a camera model may know of the world: the tags on the bodies, and where each tag is."""

    def tags(self) -> dict[int, int]:
        """body -> tag id, for every object still in the world."""
        ...

    def tag_pose(self, body: int) -> tuple[np.ndarray, float]:
        """World position of a body's tag (top-face centre) and its yaw."""
        ...


class Bodies:
    """The objects of one world: spawned from the scene, tracked until removed (a :class:`TagSource`)."""

    def __init__(self, client: Any, pybullet: Any, table_top: float, allow_sleep: bool) -> None:
        self.client = client
        self.p = pybullet
        self.table_top = table_top
        self.allow_sleep = allow_sleep
        self.tag_of_body: dict[int, int] = {}
        self.body_of_instance: dict[str, int] = {}
        self.specs: dict[int, SceneObject] = {}
        self.tag_offsets: dict[int, list[float]] = {}

    def spawn_pose(self, obj: SceneObject) -> tuple[list[float], list[float]]:
        """Where a scene object starts: standing on the table top at its x, y and yaw."""
        z = self.table_top + obj.height_m / 2
        quat = self.client.getQuaternionFromEuler([0.0, 0.0, math.radians(obj.yaw_deg)])
        return [obj.position[0], obj.position[1], z], list(quat)

    def spawn(self, obj: SceneObject) -> int:
        """One rigid body per object, with its tag drawn as a second visual shape on the top face.

        Why a plain rigid body (``useMaximalCoordinates``) and no tag link:
        a one-link Featherstone multibody costs about half again as much per
        awake contact as a rigid body; the tag has no collision and no mass of
        its own, so it only needs to be drawn and located
        (:meth:`tag_pose`: the body pose times the fixed top-face offset).
        """
        c = self.client
        p = self.p
        tag_half = [TAG_SIZE / 2, TAG_SIZE / 2, TAG_THICKNESS / 2]
        if obj.shape == "box":
            half = [s / 2 for s in obj.size]
            col = c.createCollisionShape(p.GEOM_BOX, halfExtents=half)
            shape, radius, length = p.GEOM_BOX, 0.0, 0.0
            top = obj.size[2] / 2
        elif obj.shape == "cylinder":
            radius, length = obj.size
            half = [0.0, 0.0, 0.0]
            col = c.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=length)
            shape = p.GEOM_CYLINDER
            top = length / 2
        else:
            radius, length, half = obj.size[0], 0.0, [0.0, 0.0, 0.0]
            col = c.createCollisionShape(p.GEOM_SPHERE, radius=radius)
            shape = p.GEOM_SPHERE
            top = radius
        tag_offset = [0.0, 0.0, top + TAG_THICKNESS / 2]
        vis = c.createVisualShapeArray([shape, p.GEOM_BOX], radii=[radius, 0.0], lengths=[length, 0.0],
                                       halfExtents=[half, tag_half], visualFramePositions=[[0.0, 0.0, 0.0], tag_offset])
        position, quat = self.spawn_pose(obj)
        body = c.createMultiBody(obj.mass_kg, col, vis, position, quat, useMaximalCoordinates=True)
        c.changeVisualShape(body, -1, shapeIndex=0, rgbaColor=list(obj.colour))
        c.changeVisualShape(body, -1, shapeIndex=1, rgbaColor=[0.05, 0.05, 0.05, 1.0])
        self.tag_offsets[body] = tag_offset
        c.changeDynamics(body, -1, lateralFriction=OBJECT_FRICTION, spinningFriction=0.001, rollingFriction=0.0001,
                         frictionAnchor=1)
        if self.allow_sleep:
            c.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING)
        self.tag_of_body[body] = obj.tag
        self.body_of_instance[obj.instance] = body
        self.specs[body] = obj
        return body

    @property
    def ids(self) -> tuple[int, ...]:
        return tuple(self.tag_of_body)

    @property
    def instances(self) -> tuple[str, ...]:
        return tuple(self.body_of_instance)

    def has(self, body: int) -> bool:
        return body in self.specs

    def forget(self, instance: str) -> int:
        """Drop an object's records (the world removes its body); returns the body id."""
        body = self.body_of_instance.pop(instance)
        self.tag_of_body.pop(body)
        self.specs.pop(body)
        self.tag_offsets.pop(body)
        return body

    # TagSource
    def tags(self) -> dict[int, int]:
        return dict(self.tag_of_body)

    def tag_pose(self, body: int) -> tuple[np.ndarray, float]:
        c = self.client
        position, quat = c.getBasePositionAndOrientation(body)
        tag, _ = c.multiplyTransforms(position, quat, self.tag_offsets[body], [0.0, 0.0, 0.0, 1.0])
        yaw = c.getEulerFromQuaternion(quat)[2]
        return np.array(tag), float(yaw)
