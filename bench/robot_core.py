"""Costs of the simulation building blocks: world build, physics step, IK, collision query, perception.

Run from the repository root: ``python -m bench.robot_core [--repeat N]``.

Why: the pick-and-place real-time factor is bounded by these; a regression in
one shows here before it shows in a full tea run.  The physics step is timed
with the arms holding still and the objects resting (they may sleep): with
kinematic arms (the default), and with motorised arms with and without gravity
compensation; the real-time factor of stepping alone is 1 / (240 * step time).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from htask.core.rates import CONTROL_RATE_HZ


def _time(fn, repeat: int) -> float:
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.robot_core")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)

    from htask.recipes.scene import resolve_scene
    from htask.robot.ik import ArmIK
    from htask.robot.perception import Perception
    from htask.robot.world import World

    scene = resolve_scene("table-1")
    build = _time(lambda: World(scene).close(), args.repeat)
    steps = 480
    dynamic = World(scene, arm_control="dynamic")
    dynamic.settle(480)
    with_comp = _time(lambda: dynamic.step(steps), args.repeat) / steps
    dynamic.gravity_compensation = False
    without_comp = _time(lambda: dynamic.step(steps), args.repeat) / steps
    dynamic.close()
    world = World(scene)
    world.settle(480)
    kinematic = _time(lambda: world.step(steps), args.repeat) / steps

    rng = np.random.default_rng(0)
    targets = [(rng.uniform(0.45, 0.70), rng.uniform(-0.2, 0.2), rng.uniform(0.80, 1.0), rng.uniform(-3, 3))
               for _ in range(20)]
    ik = ArmIK("left")
    ik_time = _time(lambda: [ik.solve_top_down(t[:3], t[3]) for t in targets], args.repeat) / len(targets)
    q = world.arm_joint_states("left")[0]
    collision = _time(lambda: [world.arm_collisions("left", 0.02, q) for _ in range(20)], args.repeat) / 20
    perception = Perception(world)
    detect = _time(lambda: perception.detect(), args.repeat)
    world.close()

    rows = [
        ("world build (table-1)", build * 1000, "ms"),
        ("physics step, kinematic arms (default)", kinematic * 1000, "ms"),
        ("stepping real-time factor (kinematic)", 1.0 / (CONTROL_RATE_HZ * kinematic), "x"),
        ("physics step, motorised arms, gravity compensation on", with_comp * 1000, "ms"),
        ("physics step, motorised arms, gravity compensation off", without_comp * 1000, "ms"),
        ("IK solve_top_down (both yaws)", ik_time * 1000, "ms"),
        ("arm_collisions, one arm, margin 2 cm", collision * 1000, "ms"),
        ("perception.detect, all 3 cameras", detect * 1000, "ms"),
    ]
    width = max(len(r[0]) for r in rows)
    for name, value, unit in rows:
        print(f"{name:<{width}}  {value:9.3f} {unit}")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
