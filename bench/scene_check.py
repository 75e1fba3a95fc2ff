"""Cost of the scene checker's neighbour checks (overlap, gripper gap) as the scene grows.

``python -m bench.scene_check [--objects 10000]`` builds scene YAML with N
objects on a jittered grid (every object 1.4-2.6 cm from its neighbours: some pairs closer than the 1.6 cm the gripper needs, so the
gap check has work to do but nothing overlaps), then times

* parsing the YAML (with positions) and the whole scene check (every
  per-object check plus the neighbour checks), and
* the neighbour search alone (:func:`htask.recipes.scene.near_pairs`) against
  the same-run all-pairs baseline on a subset, scaled quadratically to N
  (what the checker did before: every object against every earlier one).

The target (issue 15, item 7): 10,000 objects checked within 2 s.  A
measurement to report, never a pass/fail test.
"""

from __future__ import annotations

import argparse
import itertools
import math
import random
import sys
import time


def scene_text(n: int, seed: int = 0) -> str:
    rng = random.Random(seed)
    side = math.ceil(math.sqrt(n))
    pitch = 0.064
    lines = ["htask_scene: 1", "name: big", "table:", "  top_height_m: 0.775",
             f"  center: [{side * pitch / 2:.3f}, {side * pitch / 2:.3f}]",
             f"  size: [{side * pitch + 0.2:.3f}, {side * pitch + 0.2:.3f}]", "objects:"]
    for i in range(n):
        x = (i % side) * pitch + rng.uniform(-0.003, 0.003)
        y = (i // side) * pitch + rng.uniform(-0.003, 0.003)
        lines += [f"  - instance: o{i}", "    category: thing", f"    tag: {i}",
                  f"    pose: {{position: [{x:.4f}, {y:.4f}], yaw_deg: 0}}", "    shape: cylinder",
                  "    size: [0.022, 0.08]", "    mass_kg: 0.1"]
    return "\n".join(lines) + "\n"


def main(argv: list[str]) -> None:
    from htask.core import sourcefile
    from htask.core.sourcefile import parse_yaml
    from htask.recipes.scene import MIN_OBJECT_GAP_M, _SceneChecker, bounding_radius, footprint_gap, near_pairs

    parser = argparse.ArgumentParser(prog="python -m bench.scene_check")
    parser.add_argument("--objects", type=int, default=10_000)
    args = parser.parse_args(argv)
    n = args.objects
    text = scene_text(n)
    # Scene files are capped at 1 MB (core.sourcefile.MAX_FILE_BYTES) and 10,000 objects take more:
    # lifted in this process only, to time the checker at that size.
    sourcefile.MAX_FILE_BYTES = max(sourcefile.MAX_FILE_BYTES, 2 * len(text))
    started = time.perf_counter()
    doc = parse_yaml(text, "big.yaml")
    parse_s = time.perf_counter() - started
    started = time.perf_counter()
    checker = _SceneChecker(doc)
    scene = checker.check()
    check_s = time.perf_counter() - started
    problems = len(checker.problems)
    objects = list(scene.objects) if scene is not None else None
    if objects is None:
        from htask.recipes.scene import SceneObject

        side = math.ceil(math.sqrt(n))
        objects = [SceneObject(f"o{i}", "thing", i, ((i % side) * 0.064, (i // side) * 0.064), 0.0, "cylinder",
                               (0.022, 0.08), 0.1, (1, 1, 1, 1)) for i in range(n)]
    del doc, checker  # the parsed document's million small objects make every GC pass slow
    import gc

    gc.collect()
    started = time.perf_counter()
    pairs = near_pairs(objects, MIN_OBJECT_GAP_M)
    gaps = [footprint_gap(objects[i].footprint(), objects[j].footprint()) for i, j in pairs]
    grid_s = time.perf_counter() - started
    subset = objects[: min(n, 1500)]
    started = time.perf_counter()
    for a, b in itertools.combinations(subset, 2):
        math.dist(a.position, b.position) <= bounding_radius(a) + bounding_radius(b) + MIN_OBJECT_GAP_M
    brute_s = (time.perf_counter() - started) * (n * (n - 1)) / max(1, len(subset) * (len(subset) - 1))
    print(f"{n} objects ({len(text) / 1e6:.1f} MB of YAML): parse {parse_s:.2f} s, whole scene check "
          f"{check_s:.2f} s ({problems} problems reported)")
    print(f"  of which neighbour checks, timed again alone: "
          f"neighbour checks {grid_s:.2f} s ({len(pairs)} near pairs, min gap {min(gaps, default=0) * 100:.2f} cm)")
    print(f"all-pairs circle test alone, same run, scaled from {len(subset)} objects: {brute_s:.1f} s "
          f"({brute_s / max(grid_s, 1e-9):.0f}x the grid's whole neighbour check)")


if __name__ == "__main__":
    main(sys.argv[1:])
