"""End-to-end timings of ``htask say``: understanding, decision and the simulated run, per statement.

``python -m bench.say_e2e [--store DIR] [--scene S] [--robots N] [--measure M]``

For the paper's six statements: the decision, the time to understand and
decide (analysis, scores, policy), and - when the robot acts - the simulated
time, the wall time of the physics run and their ratio (how many times faster
than real time).  The first statement also pays for loading NLTK and the
store's first lookups; the line says so.
"""

from __future__ import annotations

import argparse
import time

from bench.eval_relatedness import STATEMENTS


def main(argv: list[str]) -> None:
    from htask.agent.assistant import Assistant
    from htask.ontology.store import open_memory
    from htask.recipes.scene import resolve_scene

    parser = argparse.ArgumentParser(prog="python -m bench.say_e2e")
    parser.add_argument("--store", default=None)
    parser.add_argument("--scene", default="table-1")
    parser.add_argument("--robots", type=int, default=2)
    parser.add_argument("--measure", default=None)
    args = parser.parse_args(argv)

    memory = open_memory(args.store, build_if_missing=False)
    assistant = Assistant(resolve_scene(args.scene), memory, robot="sim", robots=args.robots, measure=args.measure)
    print(f"scene {args.scene}, robots {args.robots}, measure {assistant.measure}, "
          f"policy {'calibrated' if assistant.thresholds.calibrated else 'uncalibrated'}")
    print(f"{'statement':<28} {'decision':<16} {'skill':<9} {'decide s':>8} {'sim s':>7} {'wall s':>7} {'x real':>7}")
    for i, text in enumerate(STATEMENTS):
        started = time.perf_counter()
        decided = assistant.consider(text)
        decide_s = time.perf_counter() - started
        d = decided.decision
        sim = wall = None
        if d.skill is not None:
            run = assistant.perform(d.skill, decided.feeling, decided.understanding.choice.chosen_object)
            if run is not None:
                doc = run.to_json()
                sim, wall = doc.get("sim_time_s"), doc.get("wall_time_s")
        ratio = f"{sim / wall:7.1f}" if sim and wall else f"{'-':>7}"
        note = "  (first: loads NLTK)" if i == 0 else ""
        sim_text = f"{sim:7.1f}" if sim is not None else f"{'-':>7}"
        wall_text = f"{wall:7.1f}" if wall is not None else f"{'-':>7}"
        print(f"{text:<28} {d.kind:<16} {str(d.skill):<9} {decide_s:8.2f} {sim_text} {wall_text} {ratio}{note}")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
