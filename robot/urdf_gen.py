"""Generate ``robot/urdf/baxter.urdf``: a simplified Baxter built from the fact sheet.

Why generated: both arms share every number but the mount, and the joint
origins already live in :mod:`htask.robot.kinematics`; writing the URDF from
those tables keeps URDF, numpy FK and IK identical by construction.  The
generated file is committed (PyBullet loads it without this script), and
``tests/test_urdf.py`` checks that it equals this script's output.

Run ``python -m htask.robot.urdf_gen`` to rewrite the file.

Model choices (all numbers from ``../shared/baxter/FACTS.md``):

* Arms: joint origins, axes, limits, damping and inertials of section 2 and 4;
  the URDF's own collision cylinders (r 0.06) including the two tube links
  ``*_upper_elbow_visual`` / ``*_upper_forearm_visual``.
* Electric gripper, extended_narrow fingers in slot 2 with **paddle tips on both
  arms** (section 5).  Rethink ships half-round tips on the right; their faces
  open to 48.2 mm, which left 2-4 mm a side around the recipes' 40-44 mm
  cylinders, so the open right fingers landed on a cup's rim and tipped it (30
  of 154 right-arm tea actions failed against 5 of 144 on the left).  Paddle
  tips are the other published tip of the same finger (57.7 mm open, 16 mm
  closed), so both arms now fit every shipped object (40-44 mm).  Both fingers are prismatic; the
  source's ``mimic`` is omitted because PyBullet ignores it; the world drives
  both fingers together (q_r = -q_l).  Finger and tip inertias are solid-box
  values instead of the source's non-physical 0.01 kg*m^2 placeholders.
* Torso, pedestal and head: primitive boxes/spheres approximating the mesh
  bounding boxes of section 1 (torso column, pedestal column plus foot, head
  collision spheres r 0.22).  ``torso_t0`` is fixed; ``head_pan`` revolves.
* Frames: ``left_gripper``/``right_gripper`` endpoints, ``*_hand_camera``,
  ``head_camera`` (optical convention: z looks out of the lens).
"""

from __future__ import annotations

from pathlib import Path

from htask.robot import kinematics as kin

URDF_PATH = Path(__file__).resolve().parent / "urdf" / "baxter.urdf"
PI = 3.14159265359

RED = (0.62, 0.08, 0.08, 1.0)
DARK = (0.15, 0.15, 0.15, 1.0)
GREY = (0.6, 0.6, 0.62, 1.0)
METAL = (0.75, 0.75, 0.78, 1.0)
TIPS = {"left": "paddle", "right": "paddle"}
"""Finger tip per arm: "paddle" or "half_round" (both published for extended_narrow fingers)."""

# Section 4: mass, CoM, (ixx, iyy, izz), (ixy, ixz, iyz), collision cylinder (r, L, z offset).
ARM_LINKS = {
    "upper_shoulder": (5.70044, (0.01783, 0.00086, 0.19127), (0.04709102262, 0.03766976455, 0.03595988478),
                       (0.00012787556, 0.00614870039, 0.00078086899), (0.06, 0.2722, 0.1361)),
    "lower_shoulder": (3.22698, (0.06845, 0.00269, -0.00529), (0.01175209419, 0.0278859752, 0.02078749298),
                       (-0.00030096398, 0.00207675762, -0.00018821993), (0.06, 0.12, 0.0)),
    "upper_elbow": (4.31272, (-0.00276, 0.00132, 0.18086), (0.02661733557, 0.02844355207, 0.01248008322),
                    (0.00029270634, 0.00392189887, 0.0010838933), (0.06, 0.107, -0.0535)),
    "lower_elbow": (2.07206, (0.02611, 0.00159, -0.01117), (0.00711582686, 0.01318227876, 0.00926852064),
                    (0.00036036173, 0.0007459496, -0.00019663418), (0.06, 0.10, 0.0)),
    "upper_forearm": (2.24665, (-0.00168, 0.0046, 0.13952), (0.01667742825, 0.01675457264, 0.0037463115),
                      (0.00018403705, 0.00018657629, -0.00064732352), (0.06, 0.088, -0.044)),
    "lower_forearm": (1.60979, (0.06041, 0.00697, 0.006), (0.00387607152, 0.00700537914, 0.0055275524),
                      (-0.00044384784, -0.00021115038, 0.00015348067), (0.06, 0.10, 0.0)),
    "wrist": (0.35093, (0.00198, 0.00125, 0.01855), (0.00025289155, 0.0002688601, 0.0003074118),
              (0.00000575311, -0.00000159345, -0.00000519818), (0.06, 0.165, 0.0)),
}
HAND = (0.19125, (0.01093, 0.00042, -0.01532), (0.00017588, 0.00021166377, 0.00023745397),
        (0.00000147073, 0.0000243633, 0.00000172689), (0.04, 0.0464, -0.0232))

DUMMY_MASS = 0.0001
DUMMY_INERTIA = 1e-8


def _f(x: float) -> str:
    text = f"{x:.10g}"
    return "0" if text == "-0" else text


def _v(values) -> str:
    return " ".join(_f(v) for v in values)


def box_inertia(mass: float, size: tuple[float, float, float]) -> tuple[float, float, float]:
    x, y, z = size
    return (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)


def _rgba_name(rgba) -> str:
    return {RED: "baxter_red", DARK: "baxter_dark", GREY: "baxter_grey", METAL: "baxter_metal"}[rgba]


class _Writer:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def add(self, text: str) -> None:
        self.lines.append(text)

    def link(self, name: str, *, mass: float = DUMMY_MASS, com=(0.0, 0.0, 0.0), com_rpy=(0.0, 0.0, 0.0),
             diag=(DUMMY_INERTIA,) * 3, off=(0.0, 0.0, 0.0), shapes=(), colour=DARK) -> None:
        """A link; ``shapes`` are (geometry_xml, xyz, rpy) used for both visual and collision."""
        self.add(f'  <link name="{name}">')
        self.add("    <inertial>")
        self.add(f'      <origin xyz="{_v(com)}" rpy="{_v(com_rpy)}"/>')
        self.add(f'      <mass value="{_f(mass)}"/>')
        self.add(f'      <inertia ixx="{_f(diag[0])}" ixy="{_f(off[0])}" ixz="{_f(off[1])}" '
                 f'iyy="{_f(diag[1])}" iyz="{_f(off[2])}" izz="{_f(diag[2])}"/>')
        self.add("    </inertial>")
        for geometry, xyz, rpy in shapes:
            for tag in ("visual", "collision"):
                self.add(f"    <{tag}>")
                self.add(f'      <origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/>')
                self.add(f"      <geometry>{geometry}</geometry>")
                if tag == "visual":
                    self.add(f'      <material name="{_rgba_name(colour)}"/>')
                self.add(f"    </{tag}>")
        self.add("  </link>")

    def joint(self, name: str, kind: str, parent: str, child: str, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0),
              axis=None, limit=None, damping: float | None = None) -> None:
        self.add(f'  <joint name="{name}" type="{kind}">')
        self.add(f'    <parent link="{parent}"/>')
        self.add(f'    <child link="{child}"/>')
        self.add(f'    <origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/>')
        if axis is not None:
            self.add(f'    <axis xyz="{_v(axis)}"/>')
        if limit is not None:
            lo, hi, vel, eff = limit
            self.add(f'    <limit lower="{_f(lo)}" upper="{_f(hi)}" velocity="{_f(vel)}" effort="{_f(eff)}"/>')
        if damping is not None:
            self.add(f'    <dynamics damping="{_f(damping)}" friction="0"/>')
        self.add("  </joint>")


def _cyl(r: float, length: float) -> str:
    return f'<cylinder radius="{_f(r)}" length="{_f(length)}"/>'


def _box(size) -> str:
    return f'<box size="{_v(size)}"/>'


def _sphere(r: float) -> str:
    return f'<sphere radius="{_f(r)}"/>'


def _body(w: _Writer) -> None:
    """base, torso, pedestal, head, screen, head camera, head collision spheres."""
    w.link("base")
    w.joint("torso_t0", "fixed", "base", "torso")
    # Torso: the central column of the torso mesh (x -0.219..0.200, z -0.0615..0.875), kept narrower
    # in y than the mesh so the shoulder cylinders (y >= 0.2) are not inside it.
    w.link("torso", mass=35.336455, diag=(1.849155, 1.662671, 0.802239), off=(-0.000354, -0.154188, 0.003292),
           shapes=((_box((0.30, 0.28, 0.66)), (-0.05, 0.0, 0.27), (0.0, 0.0, 0.0)),), colour=DARK)
    w.joint("pedestal_fixed", "fixed", "torso", "pedestal")
    # Pedestal: a column under the torso plus a low foot covering the mesh footprint
    # (x -0.499..0.415, y +-0.411, z -0.9242..-0.0575).
    w.link("pedestal", mass=60.86397744, diag=(5.0635929, 6.08689388, 4.96191932),
           off=(0.00103417, 0.80199628, 0.00105311),
           shapes=((_box((0.30, 0.30, 0.767)), (-0.05, 0.0, -0.4409), (0.0, 0.0, 0.0)),
                   (_box((0.914, 0.822, 0.10)), (-0.042, 0.0, -0.8742), (0.0, 0.0, 0.0))), colour=GREY)
    w.joint("head_pan", "revolute", "torso", "head", (0.06, 0.0, 0.686), axis=(0, 0, 1),
            limit=(kin.HEAD_PAN_LIMITS[0], kin.HEAD_PAN_LIMITS[1], 10000, 50000), damping=0.7)
    w.link("head", mass=0.547767, diag=(0.004641, 0.003295, 0.003415), off=(0.000159, 0.000242, -0.001324))
    w.joint("head_nod", "fixed", "head", "screen", (0.1227, 0.0, 0.0), (1.75057, 0.0, kin.HALF_PI))
    w.link("screen", mass=0.440171, diag=(0.004006, 0.002800, 0.001509), off=(0.000230, 0.000002, 0.000029),
           shapes=((_box((0.218, 0.16, 0.02)), (0.0, -0.016, 0.0), (0.0, 0.0, 0.0)),), colour=DARK)
    w.joint("head_camera", "fixed", "head", "head_camera", (0.12839, 0.0, 0.06368), (1.75057, 0.0, kin.HALF_PI))
    w.link("head_camera")
    for index, y in ((1, -0.04), (2, 0.04)):
        w.joint(f"collision_head_{index}", "fixed", "base", f"collision_head_link_{index}", (0.11, 0.0, 0.75))
        w.link(f"collision_head_link_{index}", shapes=((_sphere(0.22), (-0.07, y, 0.0), (0.0, 0.0, 0.0)),),
               colour=DARK)


def _finger(w: _Writer, side: str, which: str) -> None:
    """One finger: blade and knuckle boxes in the finger link; the tip pad in its own link."""
    letter = side[0]
    sign = 1.0 if which == "l" else -1.0
    name = f"{letter}_gripper_{which}_finger"
    offset = kin.L_FINGER_OFFSET if which == "l" else kin.R_FINGER_OFFSET
    limit = (0.0, kin.FINGER_TRAVEL) if which == "l" else (-kin.FINGER_TRAVEL, 0.0)
    w.joint(f"{name}_joint", "prismatic", f"{side}_gripper_base", name, (0.0, offset, 0.02), axis=(0, 1, 0),
            limit=(limit[0], limit[1], kin.FINGER_VELOCITY, kin.FINGER_EFFORT), damping=0.7)
    blade = (0.01, 0.0135, kin.FINGER_LENGTH)
    knuckle = (0.01, kin.FINGER_WIDTH + 0.03275, 0.017)
    mass = 0.02
    w.link(name, mass=mass, com=(0.0, sign * kin.FINGER_WIDTH, 0.0615), diag=box_inertia(mass, blade),
           shapes=((_box(blade), (0.0, sign * kin.FINGER_WIDTH, 0.0615), (0.0, 0.0, 0.0)),
                   (_box(knuckle), (-sign * 0.005, -sign * 0.003, 0.0083), (0.0, 0.0, 0.0))), colour=METAL)
    tip = f"{name}_tip"
    w.joint(f"{tip}_joint", "fixed", name, tip, (0.0, sign * kin.FINGER_WIDTH, kin.FINGER_LENGTH))
    pad_xyz = (0.0, -sign * 0.0045, -0.015)
    tip_mass = 0.01
    if TIPS[side] == "paddle":  # paddle tip: 0.042 x 0.0065 x 0.037 box
        pad = (0.042, 0.0065, 0.037)
        w.link(tip, mass=tip_mass, com=pad_xyz, diag=box_inertia(tip_mass, pad),
               shapes=((_box(pad), pad_xyz, (0.0, 0.0, 0.0)),), colour=DARK)
    else:  # half-round tip: cylinder r 0.008, L 0.037 along z
        r, length = 0.008, 0.037
        diag = (tip_mass * (3 * r * r + length * length) / 12,) * 2 + (tip_mass * r * r / 2,)
        w.link(tip, mass=tip_mass, com=pad_xyz, diag=diag, shapes=((_cyl(r, length), pad_xyz, (0.0, 0.0, 0.0)),),
               colour=DARK)


def _arm(w: _Writer, side: str) -> None:
    spec = kin.ARMS[side]
    mount = f"{side}_arm_mount"
    w.joint(f"{side}_torso_arm_mount", "fixed", "torso", mount, kin.MOUNT_XYZ[side], (0.0, 0.0, kin.MOUNT_YAW[side]))
    w.link(mount)
    parent = mount
    for i, (link, (xyz, rpy)) in enumerate(zip(kin.LINK_NAMES, kin.ARM_JOINT_ORIGINS)):
        child = f"{side}_{link}"
        w.joint(spec.joint_names[i], "revolute", parent, child, xyz, rpy, axis=(0, 0, 1),
                limit=(spec.lower[i], spec.upper[i], spec.velocity[i], spec.effort[i]), damping=kin.JOINT_DAMPING)
        mass, com, diag, off, (r, length, z) = ARM_LINKS[link]
        w.link(child, mass=mass, com=com, diag=diag, off=off,
               shapes=((_cyl(r, length), (0.0, 0.0, z), (0.0, 0.0, 0.0)),), colour=RED if i % 2 == 0 else DARK)
        if link == "lower_shoulder":  # the upper-arm tube hangs off the parent side of e0 (section 4/9)
            w.joint(f"{side}_e0_fixed", "fixed", child, f"{side}_upper_elbow_visual", (0.107, 0.0, 0.0),
                    (1.5708, 0.0, 1.5708))
            w.link(f"{side}_upper_elbow_visual", shapes=((_cyl(0.06, 0.273), (0.0, 0.0, 0.1365), (0.0, 0.0, 0.0)),),
                   colour=RED)
        if link == "lower_elbow":  # the forearm tube hangs off the parent side of w0
            w.joint(f"{side}_w0_fixed", "fixed", child, f"{side}_upper_forearm_visual", (0.088, 0.0, 0.0),
                    (1.5708, 0.0, 1.5708))
            w.link(f"{side}_upper_forearm_visual", shapes=((_cyl(0.06, 0.272), (0.0, 0.0, 0.136), (0.0, 0.0, 0.0)),),
                   colour=RED)
        parent = child
    hand = f"{side}_hand"
    w.joint(hand, "fixed", parent, hand, (0.0, 0.0, kin.HAND_OFFSET_Z))
    mass, com, diag, off, (r, length, z) = HAND
    w.link(hand, mass=mass, com=com, diag=diag, off=off, shapes=((_cyl(r, length), (0.0, 0.0, z), (0.0, 0.0, 0.0)),))
    w.joint(f"{side}_hand_camera", "fixed", hand, f"{side}_hand_camera", (0.03825, 0.012, 0.015355),
            (0.0, 0.0, -1.57079633))
    w.link(f"{side}_hand_camera")
    base = f"{side}_gripper_base"
    w.joint(base, "fixed", hand, base, (0.0, 0.0, kin.GRIPPER_BASE_OFFSET_Z))
    # Electric gripper base: cylinder r 0.029, L 0.1 along y (rpy -pi/2, pi, 0); solid-cylinder inertia
    # about that axis instead of the source's 2e-8 placeholders.
    gr, gl, gm = 0.029, 0.1, 0.3
    side_i = gm * (3 * gr * gr + gl * gl) / 12
    w.link(base, mass=gm, diag=(side_i, gm * gr * gr / 2, side_i),
           shapes=((_cyl(gr, gl), (0.0, 0.0, 0.0), (-kin.HALF_PI, PI, 0.0)),), colour=DARK)
    _finger(w, side, "l")
    _finger(w, side, "r")
    w.joint(f"{side}_endpoint", "fixed", base, f"{side}_gripper", (0.0, 0.0, kin.ENDPOINT_OFFSET_Z))
    w.link(f"{side}_gripper")


def generate() -> str:
    """The URDF text (deterministic, so the committed file can be compared with it)."""
    w = _Writer()
    w.add('<?xml version="1.0"?>')
    w.add("<!-- Generated by htask.robot.urdf_gen from ../shared/baxter/FACTS.md; do not edit by hand.")
    w.add("     Numbers: RethinkRobotics/baxter_common (BSD-3-Clause, (c) 2013-2015 Rethink Robotics). -->")
    w.add('<robot name="baxter">')
    for rgba in (RED, DARK, GREY, METAL):
        w.add(f'  <material name="{_rgba_name(rgba)}"><color rgba="{_v(rgba)}"/></material>')
    _body(w)
    for side in kin.SIDES:
        _arm(w, side)
    w.add("</robot>")
    return "\n".join(w.lines) + "\n"


def main() -> None:
    URDF_PATH.parent.mkdir(parents=True, exist_ok=True)
    URDF_PATH.write_text(generate(), encoding="utf-8")


if __name__ == "__main__":
    main()
