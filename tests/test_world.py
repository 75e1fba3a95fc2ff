"""The PyBullet world: objects rest on the table, arms hold, control and collision queries work."""

from __future__ import annotations

import numpy as np
import pytest

from htask.recipes.scene import resolve_scene
from htask.robot import kinematics as kin
from htask.robot.ik import ArmIK
from htask.robot.scene_random import random_scene
from htask.robot.world import World

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def world():
    w = World(resolve_scene("table-1"))
    yield w
    w.close()


@pytest.mark.parametrize("scene", ["table-1", "table-2", "table-3", "random-3"])
def test_objects_rest_on_the_table(scene):
    spec = random_scene(3) if scene == "random-3" else resolve_scene(scene)
    with World(spec, allow_sleep=False) as w:  # awake: they must really rest, not just start asleep
        before = w.oracle.poses()
        w.settle(240)
        after = w.oracle.poses()
        top = spec.table.top_height_m
        for obj in spec.objects:
            drift = np.linalg.norm(after[obj.instance][0] - before[obj.instance][0])
            assert drift < 2e-3, f"{obj.instance} drifted {drift * 1000:.2f} mm"
            bottom = after[obj.instance][0][2] - obj.height_m / 2
            assert bottom == pytest.approx(top, abs=2e-3), f"{obj.instance} is not standing on the table"


def test_arm_handles_are_looked_up_by_name(world):
    c = world.client
    for side in kin.SIDES:
        arm = world.arm(side)
        names = [c.getJointInfo(world.robot, i)[1].decode() for i in arm.joint_indices]
        assert names == list(kin.ARMS[side].joint_names)
        # Fixed links are merged: the endpoint frame rides on the wrist, the finger tips on the fingers.
        assert arm.endpoint_frame == f"{side}_gripper"
        assert c.getJointInfo(world.robot, arm.endpoint_link)[12].decode() == f"{side}_wrist"
        assert world.link_index(f"{side[0]}_gripper_l_finger_tip") == arm.finger_links[0]
        assert len(set(arm.link_indices) & set(world.arm("right" if side == "left" else "left").link_indices)) == 0
        assert arm.endpoint_link in arm.link_indices and set(arm.finger_links) <= set(arm.link_indices)
    assert world.link_index("torso") == world.link_index("pedestal") == -1


def test_merged_frames_match_an_unmerged_load(world):
    """Every named frame the code uses sits where PyBullet puts it when nothing is merged."""
    import pybullet

    from htask.robot.bullet import BoundClient
    from htask.robot.world import URDF_PATH

    other = BoundClient(pybullet.DIRECT)
    try:
        body = other.loadURDF(str(URDF_PATH), world.base_position.tolist(), [0, 0, 0, 1], useFixedBase=True)
        links = {other.getJointInfo(body, i)[12].decode(): i for i in range(other.getNumJoints(body))}
        joints = {other.getJointInfo(body, i)[1].decode(): i for i in range(other.getNumJoints(body))}
        rng = np.random.default_rng(4)
        frames = ["left_gripper", "right_gripper", "left_hand_camera", "right_hand_camera", "head_camera",
                  "l_gripper_r_finger_tip", "r_gripper_l_finger_tip", "left_hand", "right_wrist"]
        for _ in range(3):
            for side in kin.SIDES:
                q = rng.uniform(kin.LOWER, kin.UPPER)
                world.set_arm_joints(side, q)
                for name, value in zip(kin.ARMS[side].joint_names, q):
                    other.resetJointState(body, joints[name], float(value))
            for side in kin.SIDES:
                for name in kin.ARMS[side].finger_joint_names:
                    value = world.client.getJointState(world.robot, world.joint_index(name))[0]
                    other.resetJointState(body, joints[name], value)
            pan = float(rng.uniform(-1.0, 1.0))
            world.set_head_pan(pan, teleport=True)
            other.resetJointState(body, joints["head_pan"], pan)
            for name in frames:
                expected = other.getLinkState(body, links[name], computeForwardKinematics=True)
                position, quat = world.frame_pose(name)
                assert position == pytest.approx(expected[4], abs=1e-6), name
                assert abs(float(np.dot(quat, expected[5]))) == pytest.approx(1.0, abs=1e-6), name
    finally:
        other.disconnect()
        world.reset()


def test_endpoint_pose_matches_numpy_fk_and_arms_hold_their_pose(world):
    world.reset()
    world.settle(120)
    for side in kin.SIDES:
        q, qd = world.arm_joint_states(side)
        assert q == pytest.approx(kin.NAMED_POSES["untuck"][side], abs=5e-3), "the arm sags under gravity"
        position, _ = world.endpoint_pose(side)
        assert position == pytest.approx(world.base_to_world(kin.fk(side, q)[:3, 3]), abs=1e-5)


def test_dynamic_position_control_reaches_target():
    with World(resolve_scene("table-1"), arm_control="dynamic") as w:
        target = np.array(kin.NAMED_POSES["neutral"]["left"])
        w.set_arm_targets("left", target)
        w.step(720)
        q, _ = w.arm_joint_states("left")
        assert np.abs(q - target).max() < 0.02
        assert w.command_jumps == 1, "a far target is a jump, whatever the controller"


def test_kinematic_arm_follows_a_timed_trajectory_and_counts_jumps(world):
    from htask.robot.trajectory import time_parametrize

    world.reset()
    start = np.array(kin.NAMED_POSES["untuck"]["left"])
    target = np.array(kin.NAMED_POSES["neutral"]["left"])
    traj = time_parametrize(np.array([start, target]))
    jumps = world.command_jumps
    for i in range(1, len(traj)):
        world.set_arm_targets("left", traj.q[i], traj.qd[i])
        world.step(1)
        if i == len(traj) // 2:
            q, qd = world.arm_joint_states("left")
            # After the step the arm is where the sample plus one step of its velocity puts it (gravity
            # and coupling act on the unmotorised joints within the step: well under a millimetre).
            expected = kin.fk("left", traj.q[i] + traj.qd[i] * world.time_step)[:3, 3]
            assert np.linalg.norm(kin.fk("left", q)[:3, 3] - expected) < 5e-4
    world.step(60)
    q, _ = world.arm_joint_states("left")
    assert np.abs(q - target).max() < 1e-3, "holds the last sample (up to one step of gravity sag)"
    assert world.command_jumps == jumps, "trajectory samples are no jumps"
    world.set_arm_targets("left", start)
    assert world.command_jumps == jumps + 1
    world.reset()


def test_gripper_drives_both_fingers_together(world):
    world.reset()
    arm = world.arm("left")
    world.set_gripper("left", 0.0)
    world.step(240)
    states = world.client.getJointStates(world.robot, list(arm.finger_joints))
    assert states[0][0] == pytest.approx(0.0, abs=1e-3) and states[1][0] == pytest.approx(0.0, abs=1e-3)
    world.set_gripper("left", 0.5)
    world.step(240)
    states = world.client.getJointStates(world.robot, list(arm.finger_joints))
    assert states[0][0] == pytest.approx(0.0104, abs=1e-3)
    assert states[1][0] == pytest.approx(-states[0][0], abs=1e-4), "q_r = -q_l"
    assert world.gripper_opening("left") == pytest.approx(0.5, abs=0.05)


def test_collision_queries(world):
    world.reset()
    assert world.arm_collisions("left", 0.0) == []
    # the endpoint 5 cm inside the table top
    low = ArmIK("left").solve_top_down([0.6, 0.2, world.scene.table.top_height_m - 0.05], 0.0).q
    hits = world.arm_collisions("left", 0.0, q=low)
    assert any(h.what in ("table", "object") for h in hits)
    q_now, _ = world.arm_joint_states("left")
    assert q_now == pytest.approx(kin.NAMED_POSES["untuck"]["left"], abs=1e-6), "query restores the arm"
    # the two arms swung into each other in front of the torso
    world.set_arm_joints("right", [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    assert any(h.what == "other_arm" for h in world.arm_collisions("left", 0.0, q=[-1.0, 0, 0, 0, 0, 0, 0]))
    world.reset()


def test_remove_and_move_objects():
    with World(resolve_scene("table-1")) as w:
        w.move_object("Cup", [0.6, 0.0, w.scene.table.top_height_m + 0.04])
        w.settle(60)
        assert w.oracle.object_pose("Cup")[0][:2] == pytest.approx([0.6, 0.0], abs=2e-3)
        w.remove_object("Cup")
        with pytest.raises(KeyError):
            w.oracle.object_pose("Cup")
