"""The simulated world: one PyBullet client with floor, table, Baxter and the scene's objects.

Why its own client: every :class:`World` owns a
:class:`htask.robot.bullet.BoundClient` (DIRECT by default, GUI on request),
so tests, benchmarks and two worlds in one process never share the global
PyBullet connection (the ravens layout); its functions are bound to the
client id once, which keeps the per-call overhead of the hot control loop low.

Separation of concerns (issue 4): the world *builds and steps* the physics; it
does not tell the task code where objects are.  Its parts live by job: the
objects' bodies and their tags in :mod:`htask.robot.bodies` (``world.bodies``,
the :class:`~htask.robot.bodies.TagSource` that :mod:`htask.robot.perception`
reads through its public methods; the rest of the code finds objects through
tag detections), collision queries in :mod:`htask.robot.collisions`, link and
frame poses in :mod:`htask.robot.frames`.  Ground truth for scoring lives in
:class:`htask.robot.oracle.Oracle` (``world.oracle``), which only evaluation
code should read.

Frames: world x, y equal Baxter's base x, y (the scene frame); Baxter's
``base`` frame is at world ``(0, 0, BASE_HEIGHT_M)``.  Use
:meth:`World.base_to_world` / :meth:`World.world_to_base` when talking to
:mod:`htask.robot.kinematics` or :mod:`htask.robot.ik`.

Physics: 240 Hz, ``URDF_USE_INERTIA_FROM_FILE``; every loop is a bounded number
of :meth:`World.step` calls, never wall time.  Objects at rest may fall asleep
(``allow_sleep``, Bullet deactivation): nine resting objects otherwise cost
more per step than the whole robot.  A contact wakes them; a constraint or an
external force does not, so call :meth:`World.wake` before attaching one.

The URDF is loaded with ``URDF_MERGE_FIXED_LINKS``: every link on a fixed joint
(endpoint, cameras, finger tips, torso, head spheres) becomes part of its
moving parent, which about halves the cost of the robot in a physics step.
Such frames have no PyBullet link index of their own; :meth:`World.frame_pose`
and :meth:`World.link_index` look them up by URDF name
(:mod:`htask.robot.urdf_frames`), so nothing depends on link numbering.

Arm control (``arm_control``):

* ``"kinematic"`` (default): each arm's seven joints follow the commanded
  trajectory sample exactly - before every physics step the joints are set to
  the commanded position *and velocity* (``resetJointStatesMultiDof``), then
  the step integrates the whole world.  The arm joints have no motors; the
  fingers and the head stay position-controlled, so grasping is still the
  fingers squeezing the object under a capped force, contacts and friction
  act on everything the arm touches, and a held object moves only through the
  grasp.  Why: the seven joint motors per arm (and the gravity compensation
  they need) were over half of the cost of a step; Baxter's own joint
  controller tracks such slow, limit-respecting trajectories within a few
  milliradians, so tracking error is not what this simulation studies.
  Within a step the unmotorised joints do feel gravity, so joint states read
  right after a step sit up to about 0.5 mrad (0.2 mm at the endpoint) off the
  commanded sample, with up to 0.1 rad/s of sag velocity; the next step's
  command sets them exactly again.
* ``"dynamic"``: joint position motors with the URDF efforts and gravity
  compensation of the moving links (an upward m*g at each link's centre of
  mass before every step), as Baxter's own controller does.

In both modes a commanded arm sample that lies farther from the previous one
than the joint velocity limits allow in one step is counted in
:attr:`World.command_jumps` (a jump is a limit violation the trajectory
monitor cannot see).  And at every physics step the position each arm
receives is checked by finite differences against the last two steps'
(velocity ``dq * 240``, acceleration ``d2q * 240**2``): a step over a limit
counts in :attr:`World.received_excursions` with the worst excess in
:attr:`World.received_worst`.  That is what the world was actually fed,
action boundaries and the other arm's interleaving included.

API summary
-----------
``World(scene, gui=False, arm_pose="untuck", seed=0, gravity_compensation=True, arm_control="kinematic")``
``world.client``, ``world.robot`` (body id), ``world.table``, ``world.ground``,
``world.time_step``, ``world.sim_time_s``, ``world.scene``.
``world.arm(side)`` -> :class:`ArmHandle` with ``joint_indices``, ``joint_names``,
``lower``/``upper``/``velocity``/``effort``, ``finger_joints``, ``finger_links``,
``pad_links``, ``endpoint_link`` / ``endpoint_frame``, ``hand_camera_link`` / ``hand_camera_frame``,
``link_indices`` (``*_link`` are the physical links that carry those frames after merging).
``step(n)``, ``settle(steps=240)``, ``reset()`` (objects back to the scene, arms to a pose).
``set_arm_joints(side, q)`` (teleport, also holds there), ``set_arm_targets(side, q, qd=None)``
(position control), ``arm_joint_states(side)`` -> (q, qd).
``set_gripper(side, opening, teleport=False)`` (0 closed .. 1 open; both fingers together),
``gripper_opening(side)``.
``set_head_pan(angle, teleport=False)``, ``wake(body)``.
``link_pose(link)`` (world pose of a physical robot link's URDF frame), ``frame_pose(name)`` (any URDF
link frame by name, merged or not), ``endpoint_pose(side)``; ``link_index(name)`` (the physical link carrying
the named URDF link).
``arm_collisions(side, margin, q=None, ignore=())`` -> list of :class:`Proximity` (arm links vs
objects, table, floor, robot body, other arm); ``in_collision(side, q, margin)``.
``bodies_touching_pads(side)`` -> bodies in contact with both finger pads (for grasp code);
``set_finger_contacts(side, body, enabled)``.
``oracle.object_pose(instance)`` / ``oracle.poses()`` (evaluation only);
``object_pose(body)`` -> (position, quaternion) of a body (evaluation only).
"""

from __future__ import annotations

import contextlib
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from htask.core.rates import STEPS_PER_SECOND, TIME_STEP_S
from htask.recipes.scene import Scene, SceneObject
from htask.robot import kinematics as kin
from htask.robot.limits_check import BAXTER_ARM_LIMITS
from htask.robot.urdf_frames import merged_frames
from htask.robot import collisions, frames
from htask.robot.bodies import Bodies
from htask.robot.collisions import Proximity
from htask.robot.oracle import Oracle

URDF_PATH = Path(__file__).resolve().parent / "urdf" / "baxter.urdf"
TIME_STEP = TIME_STEP_S
GRAVITY = -9.81
TABLE_THICKNESS = 0.04
TABLE_LEG = 0.05
FINGER_FRICTION = 1.5
TABLE_FRICTION = 0.6
ARM_CONTROL_MODES = ("kinematic", "dynamic")
_JUMP_LIMIT = tuple((BAXTER_ARM_LIMITS.velocity * TIME_STEP + 0.5 * BAXTER_ARM_LIMITS.acceleration * TIME_STEP ** 2
                     + 1e-9).tolist())
"""Largest per-step change of a commanded arm joint that respects the velocity and acceleration limits."""
_RATE = 1.0 / TIME_STEP
_RATE2 = _RATE * _RATE
RECEIVED_TOLERANCE = 1e-3
"""Relative slack of the finite-difference check (float rounding of d2q * 240**2)."""
_V_LIMIT = tuple((BAXTER_ARM_LIMITS.velocity * (1 + RECEIVED_TOLERANCE)).tolist())
_A_LIMIT = tuple((BAXTER_ARM_LIMITS.acceleration * (1 + RECEIVED_TOLERANCE)).tolist())


@contextlib.contextmanager
def _redirect_stdout(to: str):
    """Point file descriptor 1 at stderr (``to="stderr"``) or nowhere (``"null"``) for a moment.

    C-level prints cannot be captured otherwise: PyBullet's start-up line goes
    to stderr, so ``--json`` stdout stays clean; the URDF merge log is dropped.
    """
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no real fd 1 (embedded use)
        yield
        return
    target = 2 if to == "stderr" else os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(target, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        if target != 2:
            os.close(target)


@dataclass(frozen=True)
class ArmHandle:
    """PyBullet indices of one arm, looked up by name from the URDF.

    After fixed-link merging, ``endpoint_link``, ``hand_link`` and
    ``hand_camera_link`` are all the wrist (the physical link carrying those
    frames) and ``pad_links`` equal ``finger_links``; poses of the frames
    themselves come from :meth:`World.frame_pose` with ``endpoint_frame`` /
    ``hand_camera_frame``.
    """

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
    """Every physical link of this arm (for collision queries)."""
    endpoint_frame: str = ""
    hand_camera_frame: str = ""


_ZERO_RATES = [[0.0]] * 7


@dataclass
class _KinematicArm:
    """One arm's commanded sample, in the nested-list form ``resetJointStatesMultiDof`` takes."""

    joints: list[int]
    q: list[list[float]] = field(default_factory=lambda: [[0.0]] * 7)
    qd: list[list[float]] = field(default_factory=lambda: _ZERO_RATES)
    last: list[float] = field(default_factory=lambda: [0.0] * 7)
    """The previous commanded positions (for the jump count)."""
    received: list[list[float]] = field(default_factory=list)
    """The positions the last two physics steps received (finite-difference check; empty after a teleport)."""


class World:
    """Floor, table, Baxter and the objects of one scene in a private PyBullet client."""

    def __init__(self, scene: Scene, *, gui: bool = False, arm_pose: str = "untuck", seed: int = 0,
                 gravity_compensation: bool = True, allow_sleep: bool = True,
                 arm_control: str = "kinematic") -> None:
        from htask.robot.bullet import BoundClient, import_pybullet

        pybullet = import_pybullet()
        self.p = pybullet
        with _redirect_stdout("stderr"):  # PyBullet's C code prints "argv[0]=" on fd 1; keep --json stdout clean
            self.client = BoundClient(pybullet.GUI if gui else pybullet.DIRECT)
        self.scene = scene
        self.seed = seed
        self.time_step = TIME_STEP
        self.steps = 0
        self.arm_pose = arm_pose
        self.allow_sleep = allow_sleep
        if arm_control not in ARM_CONTROL_MODES:
            raise ValueError(f"arm_control must be one of {ARM_CONTROL_MODES}")
        self.arm_control = arm_control
        self.command_jumps = 0
        self.received_excursions = 0
        self.teleports = 0
        self.removed_constraints: set[int] = set()
        """Constraints taken out with a removed object (a grasp must not remove them again)."""
        """Arm teleports (:meth:`set_arm_joints`): motion bounds computed before one no longer hold."""
        self.received_worst = {"velocity": 0.0, "acceleration": 0.0}
        c = self.client
        c.setTimeStep(TIME_STEP)
        c.setGravity(0.0, 0.0, GRAVITY)
        if gui:
            c.configureDebugVisualizer(pybullet.COV_ENABLE_GUI, 0)
            c.resetDebugVisualizerCamera(2.0, 60.0, -30.0, [0.5, 0.0, 0.8])
        self.ground = self._make_ground()
        self.table = self._make_table()
        self.base_position = np.array([0.0, 0.0, kin.BASE_HEIGHT_M])
        with _redirect_stdout("null"):  # the merge prints one line per merged link on fd 1
            self.robot = c.loadURDF(str(URDF_PATH), self.base_position.tolist(), [0, 0, 0, 1], useFixedBase=True,
                                    flags=pybullet.URDF_USE_INERTIA_FROM_FILE | pybullet.URDF_MERGE_FIXED_LINKS)
        self._joint_index: dict[str, int] = {}
        physical: dict[str, int] = {c.getBodyInfo(self.robot)[0].decode(): -1}
        for i in range(c.getNumJoints(self.robot)):
            info = c.getJointInfo(self.robot, i)
            self._joint_index[info[1].decode()] = i
            physical[info[12].decode()] = i
        self._physical_links = physical
        self._frames = merged_frames(URDF_PATH)
        # Every URDF link name -> the physical link carrying it (itself unless merged).
        self._link_index: dict[str, int] = {name: physical[f.body_link] for name, f in self._frames.items()}
        self.frame_offsets = {name: (f.offset[:3, 3].tolist(), list(f.offset_quaternion))
                               for name, f in self._frames.items() if f.merged}
        self._arms = {side: self._arm_handle(side) for side in kin.SIDES}
        # Links that carry collision geometry (dummy frames have none), for collision queries.
        self.solid_links = {side: tuple(i for i in self._arms[side].link_indices
                                         if c.getCollisionShapeData(self.robot, i))
                             for side in kin.SIDES}
        self.body_links = tuple(sorted({self._link_index[n] for n in ("torso", "pedestal", "screen",
                                                                       "collision_head_link_1",
                                                                       "collision_head_link_2")}))
        # Gravity compensation, as Baxter's own controller does: an upward force m*g at the centre of mass
        # of every link that moves, applied before each step.  Without it the URDF efforts (50 N*m at s1)
        # cannot hold an outstretched arm.  A held object is not compensated: its weight loads the motors.
        self.gravity_compensation = gravity_compensation
        moving = sorted({i for side in kin.SIDES for i in self._arms[side].link_indices}
                        | {self._link_index[n] for n in ("head", "screen", "head_camera")})
        masses = {i: c.getDynamicsInfo(self.robot, i)[0] for i in moving}
        self._comp_links = sorted(i for i in moving if masses[i] > 1e-3)  # dummy frames weigh 1e-4 kg
        self._comp_weights = [[0.0, 0.0, -GRAVITY * masses[i]] for i in self._comp_links]
        self.head_pan_joint = self._joint_index["head_pan"]
        self.head_camera_link = self._link_index["head_camera"]
        # Kinematic arms: no joint motors on the arm joints (PyBullet gives every joint a velocity motor).
        self._kinematic = {side: _KinematicArm(list(self._arms[side].joint_indices)) for side in kin.SIDES}
        self._kinematic_arms = tuple(self._kinematic.values())
        self._kinematic_joints = [j for arm in self._kinematic_arms for j in arm.joints]
        if arm_control == "kinematic":
            joints = [i for side in kin.SIDES for i in self._arms[side].joint_indices]
            c.setJointMotorControlArray(self.robot, joints, pybullet.VELOCITY_CONTROL, forces=[0.0] * len(joints))
        for side in kin.SIDES:
            for link in sorted(set(self._arms[side].finger_links + self._arms[side].pad_links)):
                c.changeDynamics(self.robot, link, lateralFriction=FINGER_FRICTION, spinningFriction=0.002,
                                 frictionAnchor=1)
        # The objects' bodies and their tags; perception reads the tags through ``world.bodies`` (a TagSource).
        self.bodies = Bodies(c, pybullet, scene.table.top_height_m, allow_sleep)
        for obj in scene.objects:
            self.bodies.spawn(obj)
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
        return self.bodies.spawn_pose(obj)

    def _arm_handle(self, side: str) -> ArmHandle:
        spec = kin.ARMS[side]
        letter = side[0]
        joints = tuple(self._joint_index[n] for n in spec.joint_names)
        fingers = tuple(self._joint_index[n] for n in spec.finger_joint_names)
        finger_links = (self._link_index[f"{letter}_gripper_l_finger"], self._link_index[f"{letter}_gripper_r_finger"])
        pads = (self._link_index[f"{letter}_gripper_l_finger_tip"], self._link_index[f"{letter}_gripper_r_finger_tip"])
        links = tuple(sorted(i for name, i in self._physical_links.items()
                             if i >= 0 and (name.startswith(side + "_") or name.startswith(letter + "_gripper_"))))
        return ArmHandle(side, spec.joint_names, joints, spec.lower, spec.upper, spec.velocity, spec.effort,
                         (fingers[0], fingers[1]), finger_links, pads, self._link_index[spec.endpoint_link],
                         self._link_index[f"{side}_hand"], self._link_index[spec.hand_camera_link], links,
                         spec.endpoint_link, spec.hand_camera_link)

    # ----------------------------------------------------------------- lookup
    def arm(self, side: str) -> ArmHandle:
        return self._arms[side]

    def link_index(self, name: str) -> int:
        """The physical link (PyBullet index, -1 = base) that carries URDF link ``name``."""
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
        """Advance ``n`` physics steps of 1/240 s.

        Kinematic arms: before each step every arm is set to its commanded
        sample (position and velocity); the velocity applies to the first step
        only, after which the arm holds the position until the next command.
        Dynamic arms: gravity compensation of the robot's moving links.
        """
        c = self.client
        n = int(n)
        step_simulation = c.stepSimulation
        if self.arm_control == "kinematic":
            # One reset call for both arms: each call recomputes the transforms of the whole multibody.
            reset, robot, joints = c.resetJointStatesMultiDof, self.robot, self._kinematic_joints
            left, right = self._kinematic_arms
            for _ in range(n):
                reset(robot, joints, left.q + right.q, targetVelocities=left.qd + right.qd)
                left.qd = right.qd = _ZERO_RATES
                self._check_received(left)
                self._check_received(right)
                step_simulation()
        elif self.gravity_compensation:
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

    def _check_received(self, arm: "_KinematicArm") -> None:
        """Finite differences of the positions this step and the last two received (see the module doc)."""
        q = arm.last
        history = arm.received
        if len(history) == 2:
            q1, q2 = history
            for now, a, b, vmax, amax in zip(q, q1, q2, _V_LIMIT, _A_LIMIT):
                v = abs(now - a) * _RATE
                acc = abs(now - 2.0 * a + b) * _RATE2
                if v > vmax or acc > amax:
                    self._count_received(q, q1, q2)
                    break
            arm.received = [q, q1]
        else:
            arm.received = [q] + history[:1]

    def _count_received(self, q: list[float], q1: list[float], q2: list[float]) -> None:
        now, a, b = np.array(q), np.array(q1), np.array(q2)
        v = (np.abs(now - a) * _RATE - BAXTER_ARM_LIMITS.velocity).max()
        acc = (np.abs(now - 2 * a + b) * _RATE2 - BAXTER_ARM_LIMITS.acceleration).max()
        self.received_excursions += 1
        self.received_worst["velocity"] = max(self.received_worst["velocity"], float(v))
        self.received_worst["acceleration"] = max(self.received_worst["acceleration"], float(acc))

    def settle(self, steps: int = STEPS_PER_SECOND) -> None:
        self.step(steps)

    def reset(self, arm_pose: str | None = None) -> None:
        """Objects back to their scene poses at rest, arms to a named pose, grippers open, head forward.

        With ``allow_sleep`` the objects start asleep: they stand exactly on the
        table top with zero velocity, which is where Bullet's deactivation
        would put them after 2 s of solving nine resting contacts (about a
        tenth of a second of wall time per run).  The first contact wakes them.
        """
        c = self.client
        for body, obj in self.bodies.specs.items():
            position, quat = self.bodies.spawn_pose(obj)
            c.resetBasePositionAndOrientation(body, position, quat)
            c.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0])
            if self.allow_sleep:
                c.changeDynamics(body, -1, activationState=self.p.ACTIVATION_STATE_SLEEP)
            else:
                self.wake(body)
        pose = arm_pose or self.arm_pose
        for side in kin.SIDES:
            self.set_arm_joints(side, kin.NAMED_POSES[pose][side])
            self.set_gripper(side, 1.0, teleport=True)
        self.set_head_pan(0.0, teleport=True)

    # ----------------------------------------------------------------- control
    def set_arm_joints(self, side: str, q: Sequence[float]) -> None:
        """Teleport an arm to ``q`` (zero velocity) and hold it there (not counted as a jump)."""
        arm = self._kinematic[side]
        arm.last = [float(v) for v in q]
        arm.q = [[v] for v in arm.last]
        arm.qd = _ZERO_RATES
        arm.received = []  # a teleport, not a motion: the finite-difference history starts again
        self.teleports += 1
        self.client.resetJointStatesMultiDof(self.robot, arm.joints, arm.q, targetVelocities=arm.qd)
        if self.arm_control == "dynamic":
            self._motor_targets(side, q, None)

    def set_arm_targets(self, side: str, q: Sequence[float], qd: Sequence[float] | None = None,
                        position_gain: float = 0.3, velocity_gain: float = 1.0) -> None:
        """Command the arm's next sample: joint positions ``q`` and (optionally) velocities ``qd``.

        Kinematic arms take it exactly at the next step; dynamic arms get
        position-control targets with forces capped at the URDF efforts (the
        gains apply to them only).  A sample farther from the previous one than
        the limits allow in one step counts in :attr:`command_jumps`.
        """
        arm = self._kinematic[side]
        # Plain floats, not numpy: this runs every control step and numpy's per-call cost is microseconds.
        # A list is taken as it is (the trajectory players pass rows of ``ndarray.tolist()``).
        q_new = q.tolist() if isinstance(q, np.ndarray) else q if isinstance(q, list) else [float(v) for v in q]
        for new, old, limit in zip(q_new, arm.last, _JUMP_LIMIT):
            if abs(new - old) > limit:
                self.command_jumps += 1
                break
        arm.last = q_new
        if self.arm_control == "kinematic":
            arm.q = [[v] for v in q_new]
            if qd is None:
                arm.qd = _ZERO_RATES
            else:
                arm.qd = [[v] for v in (qd.tolist() if isinstance(qd, np.ndarray) else qd)]
            return
        self._motor_targets(side, q, qd, position_gain, velocity_gain)

    def _motor_targets(self, side: str, q: Sequence[float], qd: Sequence[float] | None,
                       position_gain: float = 0.3, velocity_gain: float = 1.0) -> None:
        arm = self._arms[side]
        kwargs = {}
        if qd is not None:
            kwargs["targetVelocities"] = [float(v) for v in qd]
        self.client.setJointMotorControlArray(
            self.robot, list(arm.joint_indices), self.p.POSITION_CONTROL,
            targetPositions=[float(v) for v in q], forces=list(arm.effort),
            positionGains=[position_gain] * 7, velocityGains=[velocity_gain] * 7, **kwargs)

    def arm_command(self, side: str) -> np.ndarray:
        """The arm's last commanded joint positions (where a kinematic arm is; a dynamic one's target)."""
        return np.array(self._kinematic[side].last)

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

    @property
    def head_pan(self) -> float:
        return float(self.client.getJointState(self.robot, self.head_pan_joint)[0])

    def set_head_pan(self, angle: float, teleport: bool = False) -> None:
        angle = float(np.clip(angle, *kin.HEAD_PAN_LIMITS))
        if teleport:
            self.client.resetJointState(self.robot, self.head_pan_joint, angle, 0.0)
        self.client.setJointMotorControl2(self.robot, self.head_pan_joint, self.p.POSITION_CONTROL,
                                          targetPosition=angle, force=10.0)

    # ----------------------------------------------------------------- poses
    def link_pose(self, link: int) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position, quaternion xyzw) of a robot link's URDF frame."""
        return frames.link_pose(self, link)

    def frame_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position, quaternion xyzw) of the URDF link frame ``name``, merged or not."""
        return frames.frame_pose(self, name)

    def endpoint_pose(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        return self.frame_pose(self._arms[side].endpoint_frame)

    def object_pose(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        """Ground-truth pose of a body (evaluation only; decisions use perception)."""
        position, quat = self.client.getBasePositionAndOrientation(body)
        return np.array(position), np.array(quat)

    @property
    def object_bodies(self) -> tuple[int, ...]:
        return self.bodies.ids

    # ----------------------------------------------------------------- collisions
    def arm_collisions(self, side: str, margin: float = 0.0, q: Sequence[float] | None = None,
                       ignore: Iterable[int] = ()) -> list[Proximity]:
        """Pairs closer than ``margin`` between this arm and the world (:func:`htask.robot.collisions.arm_collisions`)."""
        return collisions.arm_collisions(self, side, margin, q, ignore)

    def in_collision(self, side: str, q: Sequence[float] | None = None, margin: float = 0.0,
                     ignore: Iterable[int] = ()) -> bool:
        return bool(self.arm_collisions(side, margin, q, ignore))

    def bodies_touching_pads(self, side: str) -> set[int]:
        """Object bodies in contact with both finger pads or blades of ``side`` (grasp check)."""
        return collisions.bodies_touching_pads(self, side)

    def set_finger_contacts(self, side: str, body: int, enabled: bool) -> None:
        """Switch the contact pairs between ``side``'s fingers and ``body`` on or off (grasp code only)."""
        collisions.set_finger_contacts(self, side, body, enabled)

    # ----------------------------------------------------------------- objects
    @property
    def instances(self) -> tuple[str, ...]:
        """Instances still in the world (evaluation, fault injection)."""
        return self.bodies.instances

    def has_body(self, body: int) -> bool:
        """Whether an object body is still in the world (it may have been removed mid-run)."""
        return self.bodies.has(body)

    def remove_object(self, instance: str) -> None:
        """Take an object out of the world (tests of missing objects, dynamic scenes)."""
        body = self.bodies.body_of_instance[instance]
        c = self.client
        # Nothing may still point at the body when it goes: a grasp constraint or a finger contact filter
        # left on a removed body made the next stepSimulation crash (segfault) once in a few runs.
        for uid in [c.getConstraintUniqueId(i) for i in range(c.getNumConstraints())]:
            info = c.getConstraintInfo(uid)
            if body in (info[0], info[2]):
                c.removeConstraint(uid)
                self.removed_constraints.add(uid)
        for side in kin.SIDES:
            self.set_finger_contacts(side, body, True)
        self.bodies.forget(instance)
        c.removeBody(body)

    def move_object(self, instance: str, position: Sequence[float], yaw: float = 0.0) -> None:
        """Teleport an object (the 'someone moved it' event of the dynamic environment)."""
        body = self.bodies.body_of_instance[instance]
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
