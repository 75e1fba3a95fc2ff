"""The project's Baxter URDF against the fact sheet (../shared/baxter/FACTS.md).

The expected numbers are written out here, independently of
``htask.robot.kinematics``, so a typo in the tables the URDF is generated from
shows up as a failure instead of being compared with itself.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from htask.robot import kinematics as kin
from htask.robot import urdf_gen

PI = math.pi
BASE_Z = 0.93

# FACTS section 2: (lower, upper, velocity, effort) for s0, s1, e0, e1, w0, w1, w2, both arms.
ARM_LIMITS = [
    (-1.70167993878, 1.70167993878, 1.5, 50),
    (-2.147, 1.047, 1.5, 50),
    (-3.05417993878, 3.05417993878, 1.5, 50),
    (-0.05, 2.618, 1.5, 50),
    (-3.059, 3.059, 4.0, 15),
    (-1.57079632679, 2.094, 4.0, 15),
    (-3.059, 3.059, 4.0, 15),
]

# FACTS section 7: standard DH (a, alpha, d, theta offset); base = S0 joint frame.
DH = [
    (0.069, -PI / 2, 0.27035, 0.0),
    (0.0, PI / 2, 0.0, PI / 2),
    (0.069, -PI / 2, 0.36435, 0.0),
    (0.0, PI / 2, 0.0, 0.0),
    (0.010, -PI / 2, 0.37429, 0.0),
    (0.0, PI / 2, 0.0, 0.0),
    (0.0, 0.0, 0.229525, 0.0),
]
DH_TOOL_GRIPPER = 0.1577  # hand -> extended-finger endpoint
DH_BASE = {"left": ((0.064027, 0.259027, 0.129626), PI / 4), "right": ((0.064027, -0.259027, 0.129626), -PI / 4)}

# FACTS section 2: zero-pose frames of the left arm in base (right arm: negate y).
ZERO_POSE_LEFT = {
    "left_arm_mount": (0.0246, 0.2196, 0.1186),
    "left_upper_shoulder": (0.0640, 0.2590, 0.1296),
    "left_lower_shoulder": (0.1128, 0.3078, 0.4000),
    "left_upper_elbow": (0.1849, 0.3799, 0.4000),
    "left_lower_elbow": (0.3705, 0.5655, 0.3310),
    "left_upper_forearm": (0.4437, 0.6388, 0.3310),
    "left_lower_forearm": (0.6352, 0.8302, 0.3210),
    "left_wrist": (0.7172, 0.9122, 0.3210),
    "left_hand": (0.7975, 0.9925, 0.3210),
    "left_gripper_base": (0.8151, 1.0101, 0.3210),
    "left_gripper": (0.9090, 1.1040, 0.3210),
}


def _urdf_axes() -> dict[str, str]:
    import xml.etree.ElementTree as ET

    root = ET.parse(urdf_gen.URDF_PATH).getroot()
    return {j.get("name"): j.find("axis").get("xyz") for j in root.iter("joint") if j.find("axis") is not None}


URDF_AXES = _urdf_axes()


def dh_fk(side: str, q: np.ndarray, tool: float = 0.0) -> np.ndarray:
    """The published DH chain, in base; ``tool`` extends the last d (0 = hand)."""
    (x, y, z), yaw = DH_BASE[side]
    c, s = math.cos(yaw), math.sin(yaw)
    t = np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])
    for i, ((a, alpha, d, offset), angle) in enumerate(zip(DH, q)):
        if i == 6:
            d += tool
        th = angle + offset
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha), math.sin(alpha)
        t = t @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
    return t


@pytest.fixture(scope="module")
def bullet():
    import pybullet
    from pybullet_utils.bullet_client import BulletClient

    client = BulletClient(connection_mode=pybullet.DIRECT)
    body = client.loadURDF(str(urdf_gen.URDF_PATH), [0, 0, BASE_Z], useFixedBase=True,
                           flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
    joints, links = {}, {}
    for i in range(client.getNumJoints(body)):
        info = client.getJointInfo(body, i)
        joints[info[1].decode()] = i
        links[info[12].decode()] = i
    yield client, body, joints, links
    client.disconnect()


def _set(client, body, joints, side, q):
    for name, value in zip(kin.ARMS[side].joint_names, q):
        client.resetJointState(body, joints[name], float(value))


def _pose(client, body, link):
    import pybullet

    state = client.getLinkState(body, link, computeForwardKinematics=True)
    rot = np.array(pybullet.getMatrixFromQuaternion(state[5])).reshape(3, 3)
    return np.array(state[4]) - [0, 0, BASE_Z], rot


def test_committed_urdf_is_the_generators_output():
    assert urdf_gen.URDF_PATH.read_text(encoding="utf-8") == urdf_gen.generate(), \
        "robot/urdf/baxter.urdf is stale: run python -m htask.robot.urdf_gen"


@pytest.mark.parametrize("side", kin.SIDES)
def test_arm_joint_limits_equal_the_fact_sheet(bullet, side):
    client, body, joints, _ = bullet
    for suffix, (lo, hi, vel, eff) in zip(("s0", "s1", "e0", "e1", "w0", "w1", "w2"), ARM_LIMITS):
        info = client.getJointInfo(body, joints[f"{side}_{suffix}"])
        assert info[2] == 0, "arm joints are revolute"
        assert URDF_AXES[f"{side}_{suffix}"] == "0 0 1", "every arm joint turns about its local z"
        assert info[8] == pytest.approx(lo, abs=1e-9) and info[9] == pytest.approx(hi, abs=1e-9)
        assert info[11] == pytest.approx(vel) and info[10] == pytest.approx(eff)
        assert info[6] == pytest.approx(0.7), "arm joint damping"


def test_head_torso_pedestal_and_fingers(bullet):
    client, body, joints, links = bullet
    head = client.getJointInfo(body, joints["head_pan"])
    assert head[2] == 0 and (head[8], head[9]) == pytest.approx((-1.3963, 1.3963))
    assert client.getJointInfo(body, joints["torso_t0"])[2] == 4  # fixed
    assert client.getJointInfo(body, joints["pedestal_fixed"])[2] == 4
    for letter in "lr":
        left = client.getJointInfo(body, joints[f"{letter}_gripper_l_finger_joint"])
        right = client.getJointInfo(body, joints[f"{letter}_gripper_r_finger_joint"])
        assert left[2] == right[2] == 1  # prismatic
        assert (left[8], left[9]) == pytest.approx((0.0, 0.020833))
        assert (right[8], right[9]) == pytest.approx((-0.020833, 0.0))
        for info in (left, right):
            assert URDF_AXES[info[1].decode()] == "0 1 0"
            # physical finger inertia (the source's placeholder 0.01 kg m^2 at 0.02 kg is far too large)
            inertia = client.getDynamicsInfo(body, info[0])[2]
            assert max(inertia) < 1e-4
    _, cam = _pose(client, body, links["head_camera"])
    assert _pose(client, body, links["head_camera"])[0] == pytest.approx((0.1884, 0.0, 0.7497), abs=1e-4)
    down = math.degrees(math.asin(-cam[2, 2]))
    assert down == pytest.approx(10.3, abs=0.2), "head camera looks forward and about 10.3 degrees down"


@pytest.mark.parametrize("side", kin.SIDES)
def test_zero_pose_frames_match_the_fact_sheet(bullet, side):
    client, body, joints, links = bullet
    _set(client, body, joints, side, np.zeros(7))
    sign = 1.0 if side == "left" else -1.0
    for name, (x, y, z) in ZERO_POSE_LEFT.items():
        position, _ = _pose(client, body, links[name.replace("left", side, 1)])
        assert position == pytest.approx((x, sign * y, z), abs=2e-4), name


@pytest.mark.parametrize("side", kin.SIDES)
def test_fk_matches_published_dh_model(bullet, side):
    client, body, joints, links = bullet
    rng = np.random.default_rng(7 if side == "left" else 8)
    lower = np.array([lim[0] for lim in ARM_LIMITS])
    upper = np.array([lim[1] for lim in ARM_LIMITS])
    worst_pos = worst_rot = 0.0
    for _ in range(50):
        q = rng.uniform(lower, upper)
        _set(client, body, joints, side, q)
        for link, tool in ((f"{side}_hand", 0.0), (f"{side}_gripper", DH_TOOL_GRIPPER)):
            position, rot = _pose(client, body, links[link])
            ref = dh_fk(side, q, tool)
            worst_pos = max(worst_pos, float(np.linalg.norm(position - ref[:3, 3])))
            worst_rot = max(worst_rot, float(np.abs(rot - ref[:3, :3]).max()))
            numpy_fk = kin.fk(side, q, "hand" if tool == 0.0 else "gripper")
            assert numpy_fk[:3, 3] == pytest.approx(position, abs=1e-5), "numpy FK agrees with PyBullet"
    assert worst_pos < 1e-3, f"PyBullet FK differs from the DH model by {worst_pos * 1000:.3f} mm"
    assert worst_rot < 1e-3


def test_named_pose_endpoints(bullet):
    """Fact sheet section 3: untuck endpoint (0.580, +-0.183, 0.114), about 3.2 degrees off vertical."""
    client, body, joints, links = bullet
    for side, sign in (("left", 1), ("right", -1)):
        _set(client, body, joints, side, kin.NAMED_POSES["untuck"][side])
        position, rot = _pose(client, body, links[f"{side}_gripper"])
        assert position == pytest.approx((0.580, sign * 0.183, 0.114), abs=1.5e-3)
        assert math.degrees(math.acos(-rot[2, 2])) == pytest.approx(3.2, abs=0.3)
