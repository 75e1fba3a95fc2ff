"""Tag perception: the only way task code finds objects (issue 4, item 3).

Why tags and not the world's body list: the paper's Baxter saw AR tags with
its cameras, so objects out of view, out of range, hidden behind an arm or
simply absent must surface as :class:`htask.core.errors.ObjectNotFound` that
the task tree can react to - never as a silent success from ground truth.

Model.  Each :class:`TagDetector` is a camera mounted on a URDF frame
(``head_camera``, ``left_hand_camera``, ``right_hand_camera``; z looks out
of the lens, x spans the horizontal and y the vertical field of view; in the
URDF's head-camera frame +y is image-up, so a positive ``tilt_rad`` about x
pitches the view down).  A tag is *visible* when its
centre is in front of the camera, within ``max_range_m``, within the
horizontal and vertical half-angles of the field of view and - if
``occlusion`` is on - the ray from the lens to the tag hits nothing but the
camera's own mount.  A visible tag is reported with Gaussian noise
(``sigma_position_m`` per axis, ``sigma_yaw_rad``) drawn from a seeded numpy
``Generator``, so runs are reproducible.

The head camera's URDF frame looks only 10.3 degrees down, which would put the
table below its view; ``tilt_rad`` pitches the view further down (the real
head's nod actuator tips the screen and camera toward the table), 0.955 rad by
default so the optical axis points about 65 degrees down at the table centre.

Tag position = centre of the object's top face (where the tag plate is), in
the world frame; ``yaw`` = the object's yaw about world z.

API: ``Perception(world, seed=0, cameras=None)``; ``detect(cameras=None)`` ->
``{tag: Detection}``; ``locate(name)`` -> :class:`Detection` (``name`` is an
instance such as ``Cup`` or a category such as ``bread``; a category gives the
detected instance with the lowest tag id); ``locate_all(category)``.
Names map to tag ids only through the scene's public tag table.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Iterable

import numpy as np

from htask.core.errors import ObjectNotFound


MAX_RAY_HITS = 8
"""Hits read per occlusion ray (mount, target and a few occluders)."""


@dataclass(frozen=True)
class CameraSpec:
    """Where a camera is and what it can see."""

    name: str
    link: str
    max_range_m: float
    half_fov_h_rad: float
    half_fov_v_rad: float
    sigma_position_m: float
    sigma_yaw_rad: float
    tilt_rad: float = 0.0
    occlusion: bool = True
    min_range_m: float = 0.03


DEFAULT_CAMERAS: dict[str, CameraSpec] = {
    "head": CameraSpec("head", "head_camera", max_range_m=2.5, half_fov_h_rad=0.75, half_fov_v_rad=0.5,
                       sigma_position_m=0.004, sigma_yaw_rad=0.02, tilt_rad=0.955),
    "left_hand": CameraSpec("left_hand", "left_hand_camera", max_range_m=0.8, half_fov_h_rad=0.6,
                            half_fov_v_rad=0.45, sigma_position_m=0.0015, sigma_yaw_rad=0.01),
    "right_hand": CameraSpec("right_hand", "right_hand_camera", max_range_m=0.8, half_fov_h_rad=0.6,
                             half_fov_v_rad=0.45, sigma_position_m=0.0015, sigma_yaw_rad=0.01),
}


@dataclass(frozen=True)
class Detection:
    """One tag seen by one camera (noisy)."""

    tag: int
    instance: str
    category: str
    camera: str
    position: np.ndarray
    yaw: float
    distance_m: float
    sigma_position_m: float


def _rot_x(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


class TagDetector:
    """One camera: which tags it sees now, with noise from its own generator."""

    def __init__(self, world, spec: CameraSpec, rng: np.random.Generator) -> None:
        self.world = world
        self.spec = spec
        self.rng = rng
        self.link = world.link_index(spec.link)  # the physical link carrying the camera frame
        self._own_links = self._mount_links()

    def _mount_links(self) -> set[int]:
        """Robot links the lens sits in or next to; rays leaving the camera ignore them."""
        w = self.world
        if self.spec.link == "head_camera":
            names = ["head", "screen", "head_camera", "collision_head_link_1", "collision_head_link_2"]
        else:
            side = self.spec.link.split("_")[0]
            arm = w.arm(side)
            return {arm.hand_link, arm.hand_camera_link, w.link_index(f"{side}_gripper_base"),
                    *arm.finger_links, *arm.pad_links}
        return {w.link_index(n) for n in names}

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Camera position and view rotation in the world (column z is the viewing direction)."""
        position, quat = self.world.frame_pose(self.spec.link)
        rot = np.array(self.world.client.getMatrixFromQuaternion(quat)).reshape(3, 3)
        return position, rot @ _rot_x(self.spec.tilt_rad)

    def in_view(self, point: np.ndarray, cam_pos: np.ndarray, cam_rot: np.ndarray) -> bool:
        local = cam_rot.T @ (np.asarray(point) - cam_pos)
        distance = float(np.linalg.norm(local))
        if local[2] <= 0 or not (self.spec.min_range_m <= distance <= self.spec.max_range_m):
            return False
        return bool(abs(np.arctan2(local[0], local[2])) <= self.spec.half_fov_h_rad
                    and abs(np.arctan2(local[1], local[2])) <= self.spec.half_fov_v_rad)

    def visible_tags(self) -> dict[int, tuple[np.ndarray, float, float]]:
        """tag -> (true tag position, true yaw, distance) for every tag this camera sees now."""
        world = self.world
        cam_pos, cam_rot = self.pose()
        candidates = []
        tags = world.bodies
        for body, tag in tags.tags().items():
            position, yaw = tags.tag_pose(body)
            if self.in_view(position, cam_pos, cam_rot):
                candidates.append((body, tag, position, yaw))
        if self.spec.occlusion and candidates:
            candidates = self._unoccluded(cam_pos, candidates)
        return {tag: (position, yaw, float(np.linalg.norm(position - cam_pos)))
                for _, tag, position, yaw in candidates}

    def _unoccluded(self, cam_pos: np.ndarray, candidates: list) -> list:
        """Keep candidates whose lens-to-tag ray meets nothing but the tagged object and the camera's mount.

        The head camera sits inside the head's collision spheres, so the first
        hit of every ray is the head itself; Bullet's all-hits mode
        (``reportHitNumber``, hits in no particular order) is read until it
        runs out, and any other body on the way occludes.
        """
        world = self.world
        ends = [(c[2] + [0.0, 0.0, 0.003]).tolist() for c in candidates]  # just above the tag plate
        starts = [cam_pos.tolist()] * len(ends)
        blocked = [False] * len(candidates)
        for k in range(MAX_RAY_HITS):
            hits = world.client.rayTestBatch(starts, ends, reportHitNumber=k)
            if all(hit[0] == -1 for hit in hits):
                break
            for i, (cand, hit) in enumerate(zip(candidates, hits)):
                body_hit, link_hit = hit[0], hit[1]
                if body_hit in (-1, cand[0]) or (body_hit == world.robot and link_hit in self._own_links):
                    continue
                blocked[i] = True
        return [cand for cand, b in zip(candidates, blocked) if not b]

    def detect(self, table: dict[int, tuple[str, str]]) -> list[Detection]:
        """Noisy detections, in tag order (so the random stream does not depend on dict order)."""
        found = []
        seen = self.visible_tags()
        for tag in sorted(seen):
            position, yaw, distance = seen[tag]
            noisy = position + self.rng.normal(0.0, self.spec.sigma_position_m, 3)
            noisy_yaw = float(yaw + self.rng.normal(0.0, self.spec.sigma_yaw_rad))
            instance, category = table.get(tag, ("?", "?"))
            found.append(Detection(tag, instance, category, self.spec.name, noisy, noisy_yaw, distance,
                                   self.spec.sigma_position_m))
        return found


class Perception:
    """All cameras of one world, and name -> tag lookups through the scene's public tag table."""

    def __init__(self, world, seed: int = 0, cameras: dict[str, CameraSpec] | None = None) -> None:
        self.world = world
        specs = dict(cameras if cameras is not None else DEFAULT_CAMERAS)
        self.detectors = {name: TagDetector(world, spec, np.random.default_rng([seed, index]))
                          for index, (name, spec) in enumerate(specs.items())}
        self.tag_table = {o.tag: (o.instance, o.category) for o in world.scene.objects}

    def configure(self, camera: str, **changes) -> None:
        """Change one camera's parameters (noise, range, field of view, occlusion)."""
        detector = self.detectors[camera]
        detector.spec = replace(detector.spec, **changes)

    def tags_for(self, name: str) -> list[int]:
        """Tag ids of an instance name or a category, from the scene's public table."""
        exact = sorted(tag for tag, (instance, _) in self.tag_table.items() if instance == name)
        if exact:
            return exact
        return sorted(tag for tag, (_, category) in self.tag_table.items() if category == name)

    def detect(self, cameras: Iterable[str] | None = None) -> dict[int, Detection]:
        """Everything seen now; when several cameras see a tag, the least noisy (then nearest) wins."""
        best: dict[int, Detection] = {}
        for name in (cameras if cameras is not None else self.detectors):
            for det in self.detectors[name].detect(self.tag_table):
                old = best.get(det.tag)
                if old is None or (det.sigma_position_m, det.distance_m) < (old.sigma_position_m, old.distance_m):
                    best[det.tag] = det
        return best

    def locate_all(self, name: str, cameras: Iterable[str] | None = None) -> list[Detection]:
        tags = self.tags_for(name)
        if not tags:
            raise ObjectNotFound(f"the scene has no object or category named '{name}'")
        seen = self.detect(cameras)
        found = [seen[t] for t in tags if t in seen]
        if not found:
            raise ObjectNotFound(f"no camera sees the tag of '{name}' (tag {', '.join(map(str, tags))})")
        return found

    def locate(self, name: str, cameras: Iterable[str] | None = None) -> Detection:
        """The detection of an instance, or of the lowest-tag visible instance of a category."""
        return self.locate_all(name, cameras)[0]
