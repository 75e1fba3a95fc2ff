"""Cost of one activation-spreading cycle on random trees of 1,000 and 10,000 nodes.

Run from the repository root: ``python -m bench.spreading [--robots N] [--cycles K]``.

One cycle is what the executor does every time it re-spreads: for every robot's
copy, potentials and status up, levels down, and the update of every node,
emitting an event per change.  Between cycles one active leaf is marked done,
as if an action had finished, so each cycle has real changes to propagate
rather than re-reading a settled tree.  The first cycle (every value changes
from zero) is reported apart.  Costs are estimated with the fake robot's
duration model, so the numbers measure the spreading, not a robot.
"""

from __future__ import annotations

import argparse
import statistics
import time

from htask.recipes.events import SUCCEEDED
from htask.recipes.spreading import FlatTree, Spreader
from htask.recipes.synthetic import random_tree
from htask.robot.fake import model_duration
from htask.robot.team_names import robot_names


def _finish_one(spreader: Spreader) -> bool:
    """Mark the first active, pending leaf of any robot as succeeded (an action ended)."""
    for copy in spreader.copies.values():
        for i in spreader.flat.leaves:
            if copy.active[i] and spreader.team.status[i] == "pending":
                spreader.team.status[i] = SUCCEEDED
                return True
    return False


def measure(size: int, robots: int, cycles: int, seed: int = 0) -> dict[str, float]:
    flat = FlatTree.build(random_tree(size, seed=seed))
    spreader = Spreader(flat, robot_names(robots), lambda robot, action: model_duration(action))
    start = time.perf_counter()
    first_events = len(spreader.cycle(0.0, 1))
    first_ms = (time.perf_counter() - start) * 1000
    samples: list[float] = []
    events = 0
    for k in range(cycles):
        _finish_one(spreader)
        start = time.perf_counter()
        events += len(spreader.cycle(float(k + 1), k + 2))
        samples.append((time.perf_counter() - start) * 1000)
    return {
        "nodes": flat.size - 1,  # the tree, without the SkillNode above it
        "leaves": len(flat.leaves),
        "first_ms": first_ms,
        "first_events": first_events,
        "mean_ms": statistics.fmean(samples),
        "stdev_ms": statistics.stdev(samples) if len(samples) > 1 else 0.0,
        "events_per_cycle": events / max(cycles, 1),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=2)
    parser.add_argument("--cycles", type=int, default=50)
    parser.add_argument("--sizes", type=int, nargs="*", default=[1000, 10000])
    args = parser.parse_args(argv)
    print(f"activation spreading, {args.robots} robot copies, {args.cycles} cycles per size (mean +- stdev)")
    print(f"{'nodes':>7} {'leaves':>7} {'first cycle ms':>15} {'mean ms/cycle':>14} {'stdev':>7} {'events/cycle':>13}")
    for size in args.sizes:
        r = measure(size, args.robots, args.cycles)
        print(
            f"{r['nodes']:>7} {r['leaves']:>7} {r['first_ms']:>15.2f} {r['mean_ms']:>14.2f} "
            f"{r['stdev_ms']:>7.2f} {r['events_per_cycle']:>13.1f}"
        )


if __name__ == "__main__":
    main()
