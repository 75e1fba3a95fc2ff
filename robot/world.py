"""The simulated world: one PyBullet client with floor, table, Baxter and the scene's objects.

Why its own client: every :class:`World` owns a
:class:`htask.robot.bullet.BoundClient` (DIRECT by default, GUI on request),
so tests, benchmarks and two worlds in one process never share the global
PyBullet connection (the ravens layout); its functions are bound to the
client id once, which keeps the per-call overhead of the hot control loop low.

Separation of concerns (issue 4): the world *simulates*; it does not tell the
task code where objects are.  The body -> tag map is private and used only by
:mod:`htask.robot.perception`; the rest of the code finds objects through tag
detections.  Ground truth for scoring lives in :class:`Oracle`
(``world.oracle``), which only evaluation code should read.

Frames: world x, y equal Baxter's base x, y (the scene frame); Baxter's
``base`` frame is at world ``(0, 0, BASE_HEIGHT_M)``.  Use
:meth:`World.base_to_world` / :meth:`World.world_to_base` when talking to
:mod:`htask.robot.kinematics` or :mod:`htask.robot.ik`.

Physics: 240 Hz, ``URDF_USE_INERTIA_FROM_FILE``; every loop is a bounded number
of :meth:`World.step` calls, never wall time.  Objects at rest may fall asleep
(``allow_sleep``, Bullet deactivation): nine resting objects otherwise cost
more per step than the whole robot.  A contact wakes them; a constraint or an
external force does not, so call :meth:`World.wake` before attaching one.
The robot's moving links are gravity-compensated (an upward m*g at each link's
centre of mass before every step), as Baxter's own controller does.

API summary
-----------
``World(scene, gui=False, arm_pose="untuck", seed=0, gravity_compensation=True)``
``world.client``, ``world.robot`` (body id), ``world.table``, ``world.ground``,
``world.time_step``, ``world.sim_time_s``, ``world.scene``.
``world.arm(side)`` -> :class:`ArmHandle` with ``joint_indices``, ``joint_names``,
``lower``/``upper``/``velocity``/``effort``, ``finger_joints``, ``finger_links``,
``pad_links``, ``endpoint_link``, ``hand_camera_link``, ``link_indices``.
``step(n)``, ``settle(steps=240)``, ``reset()`` (objects back to the scene, arms to a pose).
``set_arm_joints(side, q)`` (teleport, also holds there), ``set_arm_targets(side, q, qd=None)``
(position control), ``arm_joint_states(side)`` -> (q, qd).
``set_gripper(side, opening, teleport=False)`` (0 closed .. 1 open; both fingers together),
``gripper_opening(side)``.
``set_head_pan(angle, teleport=False)``, ``wake(body)``.
``link_pose(link)`` (world pose of a robot link, e.g. endpoint), ``endpoint_pose(side)``.
``arm_collisions(side, margin, q=None, ignore=())`` -> list of :class:`Proximity` (arm links vs
objects, table, floor, robot body, other arm); ``in_collision(side, q, margin)``.
``bodies_touching_pads(side)`` -> bodies in contact with both finger pads (for grasp code).
``oracle.object_pose(instance)`` / ``oracle.poses()`` (evaluation only);
``object_pose(body)`` -> (position, quaternion) of a body (evaluation only).
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from htask.recipes.scene import BASE_HEIGHT_M, Scene, SceneObject
from htask.robot import kinematics as kin

URDF_PATH = Path(__file__).resolve().parent / "urdf" / "baxter.urdf"
TIME_STEP = 1.0 / 240.0
GRAVITY = -9.81
TABLE_THICKNESS = 0.04
TABLE_LEG = 0.05
TAG_SIZE = 0.02  # edge of the square tag plate on each object's top face (visual only)
TAG_THICKNESS = 0.001
OBJECT_FRICTION = 1.0
FINGER_FRICTION = 1.5
TABLE_FRICTION = 0.6


@contextlib.contextmanager
def _stdout_to_stderr():
    """Point file descriptor 1 at stderr for a moment (C-level prints cannot be captured otherwise)."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no real fd 1 (embedded use)
        yield
        return
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


@dataclass(frozen=True)
class ArmHandle:
    """PyBullet indices of one arm, looked up by name from the URDF."""

    side: str
    joint_names: tuple[str, ...]
    joint_indices: tuple[int, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    velocity: tuple[float, ...]
    effort: tuple[float, ...]
    finger_joints: tuple[int, int]
    finger_links: tuple[int, int]
    pad_links: tuple[int, int]
    endpoint_link: int
    hand_link: int
    hand_camera_link: int
    link_indices: tuple[int, ...]
    """Every link of this arm, arm_mount excluded (for collision queries)."""


@dataclass(frozen=True)
class Proximity:
    """One near or touching pair: an arm link and some other body/link, signed distance in m."""

    arm_link: int
    other_body: int
    other_link: int
    distance: float
    what: str


class Oracle:
    """Ground-truth object poses, for scoring only (never for deciding what to do)."""

    def __init__(self, world: "World") -> None:
        self._world = world

    def object_pose(self, instance: str) -> tuple[np.ndarray, np.ndarray]:
        """(position, quaternion xyzw) of an instance's body in the world frame."""
        body = self._world._body_of_instance.get(instance)
        if body is None:
            raise KeyError(instance)
        return self._world.object_pose(body)

    def poses(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return {name: self._world.object_pose(body) for name, body in self._world._body_of_instance.items()}

    def body(self, instance: str) -> int:
        """Body id of an instance (evaluation and tests only)."""
        return self._world._body_of_instance[instance]


class World:
    """Floor, table, Baxter and the objects of one scene in a private PyBullet client."""

    def __init__(self, scene: Scene, *, gui: bool = False, arm_pose: str = "untuck", seed: int = 0,
                 gravity_compensation: bool = True, allow_sleep: bool = True) -> None:
        import pybullet

        from htask.robot.bullet import BoundClient

        self.p = pybullet
        with _stdout_to_stderr():  # PyBullet's C code prints "argv[0]=" on fd 1; keep --json stdout clean
            self.client = BoundClient(pybullet.GUI if gui else pybullet.DIRECT)
        self.scene = scene
        self.seed = seed
        self.time_step = TIME_STEP
        self.steps = 0
        self.arm_pose = arm_pose
        self.allow_sleep = allow_sleep
        c = self.client
        c.setTimeStep(TIME_STEP)
        c.setGravity(0.0, 0.0, GRAVITY)
        if gui:
            c.configureDebugVisualizer(pybullet.COV_ENABLE_GUI, 0)
            c.resetDebugVisualizerCamera(2.0, 60.0, -30.0, [0.5, 0.0, 0.8])
        self.ground = self._make_ground()
        self.table = self._make_table()
        self.base_position = np.array([0.0, 0.0, BASE_HEIGHT_M])
        self.robot = c.loadURDF(str(URDF_PATH), self.base_position.tolist(), [0, 0, 0, 1], useFixedBase=True,
                                flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        self._joint_index: dict[str, int] = {}
        self._link_index: dict[str, int] = {}
        for i in range(c.getNumJoints(self.robot)):
            info = c.getJointInfo(self.robot, i)
            self._joint_index[info[1].decode()] = i
            self._link_index[info[12].decode()] = i
        self._arms = {side: self._arm_handle(side) for side in kin.SIDES}
        # Links that carry collision geometry (dummy frames have none), for collision queries.
        self._solid_links = {side: tuple(i for i in self._arms[side].link_indices
                                         if c.getCollisionShapeData(self.robot, i))
                             for side in kin.SIDES}
        self._body_links = tuple(self._link_index[n] for n in ("torso", "pedestal", "screen",
                                                               "collision_head_link_1", "collision_head_link_2"))
        # Gravity compensation, as Baxter's own controller does: an upward force m*g at the centre of mass
        # of every link that moves, applied before each step.  Without it the URDF efforts (50 N*m at s1)
        # cannot hold an outstretched arm.  A held object is not compensated: its weight loads the motors.
        self.gravity_compensation = gravity_compensation
        moving = [i for side in kin.SIDES for i in self._arms[side].link_indices] + [self._link_index["head"],
                                                                                     self._link_index["screen"],
                                                                                     self._link_index["head_camera"]]
        masses = {i: c.getDynamicsInfo(self.robot, i)[0] for i in moving}
        self._comp_links = sorted(i for i in moving if masses[i] > 1e-3)  # dummy frames weigh 1e-4 kg
        self._comp_weights = [[0.0, 0.0, -GRAVITY * masses[i]] for i in self._comp_links]
        self.head_pan_joint = self._joint_index["head_pan"]
        self.head_camera_link = self._link_index["head_camera"]
        for side in kin.SIDES:
            for link in self._arms[side].finger_links + self._arms[side].pad_links:
                c.changeDynamics(self.robot, link, lateralFriction=FINGER_FRICTION, spinningFriction=0.002,
                                 frictionAnchor=1)
        # Bodies -> tag ids: private; only perception reads it.
        self._tag_of_body: dict[int, int] = {}
        self._body_of_instance: dict[str, int] = {}
        self._spec_of_body: dict[int, SceneObject] = {}
        for obj in scene.objects:
            self._spawn(obj)
        self.oracle = Oracle(self)
        self.reset()

    # ----------------------------------------------------------------- building
    def _make_ground(self) -> int:
        c = self.client
        half = [5.0, 5.0, 0.05]
        col = c.createCollisionShape(self.p.GEOM_BOX, halfExtents=half)
        vis = c.createVisualShape(self.p.GEOM_BOX, halfExtents=half, rgbaColor=[0.82, 0.82, 0.80, 1.0])
        body = c.createMultiBody(0.0, col, vis, [0.0, 0.0, -0.05])
        c.changeDynamics(body, -1, lateralFriction=0.8)
        return body

    def _make_table(self) -> int:
        """A static table: top slab at the scene's height plus four legs."""
        c = self.client
        t = self.scene.table
        sx, sy = t.size
        top_z = t.top_height_m - TABLE_THICKNESS / 2
        leg_h = t.top_height_m - TABLE_THICKNESS
        shapes = [([sx / 2, sy / 2, TABLE_THICKNESS / 2], [0.0, 0.0, top_z])]
        for dx in (-1, 1):
            for dy in (-1, 1):
                shapes.append(([TABLE_LEG / 2, TABLE_LEG / 2, leg_h / 2],
                               [dx * (sx / 2 - TABLE_LEG), dy * (sy / 2 - TABLE_LEG), leg_h / 2]))
        halves = [s[0] for s in shapes]
        offsets = [s[1] for s in shapes]
        col = c.createCollisionShapeArray([self.p.GEOM_BOX] * len(shapes), halfExtents=halves,
                                          collisionFramePositions=offsets)
        vis = c.createVisualShapeArray([self.p.GEOM_BOX] * len(shapes), halfExtents=halves,
                                       visualFramePositions=offsets)
        body = c.createMultiBody(0.0, col, vis, [t.center[0], t.center[1], 0.0])
        c.changeVisualShape(body, -1, rgbaColor=[0.55, 0.40, 0.28, 1.0])
        c.changeDynamics(body, -1, lateralFriction=TABLE_FRICTION)
        return body

    def object_spawn_pose(self, obj: SceneObject) -> tuple[list[float], list[float]]:
        """Where a scene object starts: standing on the table top at its x, y and yaw."""
        z = self.scene.table.top_height_m + obj.height_m / 2
        quat = self.client.getQuaternionFromEuler([0.0, 0.0, math.radians(obj.yaw_deg)])
        return [obj.position[0], obj.position[1], z], list(quat)

    def _spawn(self, obj: SceneObject) -> int:
        c = self.client
        p = self.p
        if obj.shape == "box":
            half = [s / 2 for s in obj.size]
            col = c.createCollisionShape(p.GEOM_BOX, halfExtents=half)
            vis = c.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=list(obj.colour))
            top = obj.size[2] / 2
        elif obj.shape == "cylinder":
            radius, height = obj.size
            col = c.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=height)
            vis = c.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=height, rgbaColor=list(obj.colour))
            top = height / 2
        else:
            radius = obj.size[0]
            col = c.createCollisionShape(p.GEOM_SPHERE, radius=radius)
            vis = c.createVisualShape(p.GEOM_SPHERE, radius=radius, rgbaColor=list(obj.colour))
            top = radius
        # The visible tag: a thin dark plate on the top face, a massless-looking child link with no collision.
        tag_vis = c.createVisualShape(p.GEOM_BOX, halfExtents=[TAG_SIZE / 2, TAG_SIZE / 2, TAG_THICKNESS / 2],
                                      rgbaColor=[0.05, 0.05, 0.05, 1.0])
        position, quat = self.object_spawn_pose(obj)
        body = c.createMultiBody(obj.mass_kg, col, vis, position, quat,
                                 linkMasses=[1e-4], linkCollisionShapeIndices=[-1], linkVisualShapeIndices=[tag_vis],
                                 linkPositions=[[0.0, 0.0, top + TAG_THICKNESS / 2]], linkOrientations=[[0, 0, 0, 1]],
                                 linkInertialFramePositions=[[0, 0, 0]], linkInertialFrameOrientations=[[0, 0, 0, 1]],
                                 linkParentIndices=[0], linkJointTypes=[p.JOINT_FIXED], linkJointAxis=[[0, 0, 1]])
        c.changeDynamics(body, -1, lateralFriction=OBJECT_FRICTION, spinningFriction=0.001, rollingFriction=0.0001)
        if self.allow_sleep:
            c.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING)
        self._tag_of_body[body] = obj.tag
        self._body_of_instance[obj.instance] = body
        self._spec_of_body[body] = obj
        return body

    def _arm_handle(self, side: str) -> ArmHandle:
        spec = kin.ARMS[side]
        letter = side[0]
        joints = tuple(self._joint_index[n] for n in spec.joint_names)
        fingers = tuple(self._joint_index[n] for n in spec.finger_joint_names)
        finger_links = (self._link_index[f"{letter}_gripper_l_finger"], self._link_index[f"{letter}_gripper_r_finger"])
        pads = (self._link_index[f"{letter}_gripper_l_finger_tip"], self._link_index[f"{letter}_gripper_r_finger_tip"])
        links = tuple(i for name, i in self._link_index.items()
                      if (name.startswith(side + "_") or name.startswith(letter + "_gripper_"))
                      and name != f"{side}_arm_mount")
        return ArmHandle(side, spec.joint_names, joints, spec.lower, spec.upper, spec.velocity, spec.effort,
                         (fingers[0], fingers[1]), finger_links, pads, self._link_index[spec.endpoint_link],
                         self._link_index[f"{side}_hand"], self._link_index[spec.hand_camera_link], links)

    # ----------------------------------------------------------------- lookup
    def arm(self, side: str) -> ArmHandle:
        return self._arms[side]

    def link_index(self, name: str) -> int:
        return self._link_index[name]

    def joint_index(self, name: str) -> int:
        return self._joint_index[name]

    @property
    def sim_time_s(self) -> float:
        return self.steps * self.time_step

    def base_to_world(self, point: Sequence[float]) -> np.ndarray:
        return np.asarray(point, dtype=float) + self.base_position

    def world_to_base(self, point: Sequence[float]) -> np.ndarray:
        return np.asarray(point, dtype=float) - self.base_position

    # ----------------------------------------------------------------- stepping
    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps of 1/240 s (with gravity compensation of the robot's moving links)."""
        c = self.client
        n = int(n)
        step_simulation = c.stepSimulation
        if self.gravity_compensation:
            get_states, apply_force = c.getLinkStates, c.applyExternalForce
            robot, links, weights, frame = self.robot, self._comp_links, self._comp_weights, self.p.WORLD_FRAME
            for _ in range(n):
                states = get_states(robot, links)
                for link, weight, state in zip(links, weights, states):
                    apply_force(robot, link, weight, state[0], frame)
                step_simulation()
        else:
            for _ in range(n):
                step_simulation()
        self.steps += n

    def settle(self, steps: int = 240) -> None:
        self.step(steps)

    def reset(self, arm_pose: str | None = None) -> None:
        """Objects back to their scene poses at rest, arms to a named pose, grippers open, head forward."""
        c = self.client
        for body, obj in self._spec_of_body.items():
            position, quat = self.object_spawn_pose(obj)
            c.resetBasePositionAndOrientation(body, position, quat)
            c.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0])
            self.wake(body)
        pose = arm_pose or self.arm_pose
        for side in kin.SIDES:
            self.set_arm_joints(side, kin.NAMED_POSES[pose][side])
            self.set_gripper(side, 1.0, teleport=True)
        self.set_head_pan(0.0, teleport=True)

    # ----------------------------------------------------------------- control
    def set_arm_joints(self, side: str, q: Sequence[float]) -> None:
        """Teleport an arm to ``q`` (zero velocity) and hold it there with position control."""
        arm = self._arms[side]
        for index, value in zip(arm.joint_indices, q):
            self.client.resetJointState(self.robot, index, float(value), 0.0)
        self.set_arm_targets(side, q)

    def set_arm_targets(self, side: str, q: Sequence[float], qd: Sequence[float] | None = None,
                        position_gain: float = 0.3, velocity_gain: float = 1.0) -> None:
        """Position-control targets (optionally with target velocities), forces capped at the URDF efforts."""
        arm = self._arms[side]
        kwargs = {}
        if qd is not None:
            kwargs["targetVelocities"] = [float(v) for v in qd]
        self.client.setJointMotorControlArray(
            self.robot, list(arm.joint_indices), self.p.POSITION_CONTROL,
            targetPositions=[float(v) for v in q], forces=list(arm.effort),
            positionGains=[position_gain] * 7, velocityGains=[velocity_gain] * 7, **kwargs)

    def arm_joint_states(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        states = self.client.getJointStates(self.robot, list(self._arms[side].joint_indices))
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def set_gripper(self, side: str, opening: float, teleport: bool = False, force: float = kin.FINGER_EFFORT) -> None:
        """Drive both fingers together: 0 = closed, 1 = fully open (each finger 20.83 mm).

        PyBullet ignores the URDF ``mimic``, so the right finger's target is
        always the mirror (q_r = -q_l) of the left finger's.
        """
        q_l = float(np.clip(opening, 0.0, 1.0)) * kin.FINGER_TRAVEL
        arm = self._arms[side]
        targets = (q_l, -q_l)
        if teleport:
            for index, value in zip(arm.finger_joints, targets):
                self.client.resetJointState(self.robot, index, value, 0.0)
        self.client.setJointMotorControlArray(self.robot, list(arm.finger_joints), self.p.POSITION_CONTROL,
                                              targetPositions=list(targets), forces=[force, force])

    def gripper_opening(self, side: str) -> float:
        """Current opening 0..1 (mean of both fingers)."""
        states = self.client.getJointStates(self.robot, list(self._arms[side].finger_joints))
        return float((states[0][0] - states[1][0]) / (2 * kin.FINGER_TRAVEL))

    def set_head_pan(self, angle: float, teleport: bool = False) -> None:
        angle = float(np.clip(angle, *kin.HEAD_PAN_LIMITS))
        if teleport:
            self.client.resetJointState(self.robot, self.head_pan_joint, angle, 0.0)
        self.client.setJointMotorControl2(self.robot, self.head_pan_joint, self.p.POSITION_CONTROL,
                                          targetPosition=angle, force=10.0)

    # ----------------------------------------------------------------- poses
    def link_pose(self, link: int) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position, quaternion xyzw) of a robot link's URDF frame."""
        state = self.client.getLinkState(self.robot, link, computeForwardKinematics=True)
        return np.array(state[4]), np.array(state[5])

    def endpoint_pose(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        return self.link_pose(self._arms[side].endpoint_link)

    def object_pose(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        """Ground-truth pose of a body (evaluation only; decisions use perception)."""
        position, quat = self.client.getBasePositionAndOrientation(body)
        return np.array(position), np.array(quat)

    @property
    def object_bodies(self) -> tuple[int, ...]:
        return tuple(self._tag_of_body)

    # ----------------------------------------------------------------- collisions
    def arm_collisions(self, side: str, margin: float = 0.0, q: Sequence[float] | None = None,
                       ignore: Iterable[int] = ()) -> list[Proximity]:
        """Pairs closer than ``margin`` between this arm and the world.

        Checks the arm's links against every object, the table, the floor, the
        robot's torso/pedestal/head and the other arm.  With ``q`` the arm is
        put there for the query and put back afterwards (joint states restored).
        ``ignore`` lists body ids to skip (e.g. the held object).
        """
        c = self.client
        arm = self._arms[side]
        saved = None
        if q is not None:
            saved = c.getJointStates(self.robot, list(arm.joint_indices))
            for index, value in zip(arm.joint_indices, q):
                c.resetJointState(self.robot, index, float(value), 0.0)
        ignore = set(ignore)
        other = self._arms["right" if side == "left" else "left"]
        own = set(self._solid_links[side])
        found: list[Proximity] = []
        try:
            # Arm vs. separate bodies: one query per body covers every robot link; keep this arm's.
            for body in (self.table, self.ground, *self._tag_of_body):
                if body in ignore:
                    continue
                what = "table" if body == self.table else "floor" if body == self.ground else "object"
                for cp in c.getClosestPoints(self.robot, body, margin):
                    if cp[3] in own:
                        found.append(Proximity(cp[3], body, cp[4], cp[8], what))
            # Arm vs. the robot's own body and the other arm: exact queries only where the AABBs,
            # grown by the margin, overlap (a few pairs instead of hundreds).
            boxes = {link: c.getAABB(self.robot, link) for link in
                     (*self._solid_links[side], *self._solid_links[other.side], *self._body_links)}
            shoulders = set(self._solid_links[side][:2])  # the shoulder links sit on the torso by design
            for link in self._solid_links[side]:
                lo, hi = boxes[link]
                for other_link, what in [(b, "body") for b in self._body_links] + \
                        [(o, "other_arm") for o in self._solid_links[other.side]]:
                    if what == "body" and link in shoulders:
                        continue
                    olo, ohi = boxes[other_link]
                    if any(lo[k] - margin > ohi[k] or olo[k] - margin > hi[k] for k in range(3)):
                        continue
                    for cp in c.getClosestPoints(self.robot, self.robot, margin, linkIndexA=link,
                                                 linkIndexB=other_link):
                        found.append(Proximity(link, self.robot, other_link, cp[8], what))
        finally:
            if saved is not None:
                for index, state in zip(arm.joint_indices, saved):
                    c.resetJointState(self.robot, index, state[0], state[1])
        return found

    def in_collision(self, side: str, q: Sequence[float] | None = None, margin: float = 0.0,
                     ignore: Iterable[int] = ()) -> bool:
        return bool(self.arm_collisions(side, margin, q, ignore))

    def bodies_touching_pads(self, side: str) -> set[int]:
        """Object bodies in contact with both finger pads or blades of ``side`` (grasp check)."""
        c = self.client
        arm = self._arms[side]
        touching = []
        for finger, pad in zip(arm.finger_links, arm.pad_links):
            bodies = set()
            for link in (finger, pad):
                for cp in c.getContactPoints(bodyA=self.robot, linkIndexA=link):
                    if cp[2] in self._tag_of_body:
                        bodies.add(cp[2])
            touching.append(bodies)
        return touching[0] & touching[1]

    # ----------------------------------------------------------------- private to perception
    def _tags(self) -> dict[int, int]:
        """body -> tag id.  Perception only."""
        return dict(self._tag_of_body)

    def _tag_pose(self, body: int) -> tuple[np.ndarray, float]:
        """World position of a body's tag (top-face centre) and its yaw.  Perception only."""
        c = self.client
        state = c.getLinkState(body, 0, computeForwardKinematics=True)
        _, quat = c.getBasePositionAndOrientation(body)
        yaw = c.getEulerFromQuaternion(quat)[2]
        return np.array(state[4]), float(yaw)

    def remove_object(self, instance: str) -> None:
        """Take an object out of the world (tests of missing objects, dynamic scenes)."""
        body = self._body_of_instance.pop(instance)
        self._tag_of_body.pop(body)
        self._spec_of_body.pop(body)
        self.client.removeBody(body)

    def move_object(self, instance: str, position: Sequence[float], yaw: float = 0.0) -> None:
        """Teleport an object (the 'someone moved it' event of the dynamic environment)."""
        body = self._body_of_instance[instance]
        quat = self.client.getQuaternionFromEuler([0.0, 0.0, yaw])
        self.client.resetBasePositionAndOrientation(body, list(position), quat)
        self.client.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0])
        self.wake(body)

    def wake(self, body: int) -> None:
        """Wake a resting object.  Contacts wake objects by themselves; constraints and external
        forces do not, so grasp code that attaches a constraint calls this first."""
        self.client.changeDynamics(body, -1, activationState=self.p.ACTIVATION_STATE_WAKE_UP)

    def close(self) -> None:
        try:
            self.client.disconnect()
        except Exception:  # already disconnected
            pass

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
