"""How often the robot acts on remarks nobody meant for it, and on the paper's six statements.

``python -m bench.policy_eval [--store DIR] [--scene S] [--size N] [--seed K] [--json]``

The remarks are a seeded sample of WordNet 3.0's example sentences ("he
rode a bicycle to work", "the meeting was at noon"): real English, written
for no robot and chosen by nobody here.  A few are about food or drink, so
the act rate on them is an upper bound on the false-act rate.  Each is run
through the same pipeline as ``htask say --robot none`` and decided under

* ``lift``: the committed ``ppr`` calibration (``min_lift`` per table size), and
* ``raw``: the same calibration with the raw-score bar it replaced (the 95th
  percentile of random lemmas' best scores, kept in the calibration's
  ``null_quantiles``), for comparison.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from dataclasses import replace
from typing import Any

from bench.eval_relatedness import STATEMENTS


def example_sentences(size: int, seed: int) -> list[str]:
    """A seeded sample of WordNet's example sentences, each once, in a fixed order."""
    from htask.ontology.wordnet_source import open_wordnet

    wn = open_wordnet()
    found = sorted({e.strip() for s in wn.all_synsets() for e in s.examples() if len(e.split()) >= 3})
    return random.Random(seed).sample(found, min(size, len(found)))


def evaluate(memory: Any, scene: Any, sentences: list[str]) -> dict[str, Any]:
    """Decision kinds per rule over ``sentences`` and the paper's statements."""
    from htask.ontology.objects import skill_uses
    from htask.ontology.pipeline import understand
    from htask.ontology.policy import ACT, decide, load_thresholds
    from htask.ontology.similarity import Scorer
    from htask.recipes.loader import load_builtin_recipes

    recipes = load_builtin_recipes()
    lift = load_thresholds("ppr", memory.manifest)
    if not lift.min_lift:
        raise SystemExit("no ppr lift calibration for this store: run python -m bench.calibrate_policy --measure ppr --write")
    raw = replace(lift, min_lift=None, min_score=lift.provenance["null_quantiles"]["best"]["95"])
    rules = {"lift": lift, "raw": raw}
    scorer = Scorer(memory, "ppr")
    scorer.preload(columns=[scorer.item_term(i) for i in scene.categories])
    uses = skill_uses()
    acted: dict[str, list[str]] = {name: [] for name in rules}
    kinds: dict[str, dict[str, int]] = {name: {} for name in rules}
    started = time.perf_counter()
    for text in sentences:
        u = understand(text, scene, memory, scorer=scorer, uses=uses)
        for name, thresholds in rules.items():
            d = decide(u, scene, recipes, thresholds)
            kinds[name][d.kind] = kinds[name].get(d.kind, 0) + 1
            if d.kind == ACT:
                acted[name].append(f"{text} -> {d.skill}")
    seconds = time.perf_counter() - started
    statements: dict[str, dict[str, str | None]] = {name: {} for name in rules}
    for text in STATEMENTS:
        u = understand(text, scene, memory, scorer=scorer, uses=uses)
        for name, thresholds in rules.items():
            statements[name][text] = decide(u, scene, recipes, thresholds).skill
    return {
        "store": lift.store, "scene": scene.name, "remarks": len(sentences),
        "act_rate": {name: round(len(acted[name]) / max(len(sentences), 1), 4) for name in rules},
        "kinds": kinds,
        "statements_acting_right": {name: sum(1 for t, s in STATEMENTS.items() if statements[name][t] == s)
                                    for name in rules},
        "statements": statements,
        "acted": acted,
        "ms_per_remark": round(1000 * seconds / max(len(sentences), 1), 2),
    }


def main(argv: list[str]) -> None:
    from htask.ontology.store import open_memory
    from htask.recipes.scene import resolve_scene

    parser = argparse.ArgumentParser(prog="python -m bench.policy_eval", description=__doc__.split("\n")[0])
    parser.add_argument("--store", default=None)
    parser.add_argument("--scene", default="table-1")
    parser.add_argument("--size", type=int, default=300)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    memory = open_memory(args.store, build_if_missing=False)
    report = evaluate(memory, resolve_scene(args.scene), example_sentences(args.size, args.seed))
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"store {report['store']}, scene {report['scene']}, {report['remarks']} WordNet example sentences, "
          f"{report['ms_per_remark']} ms each")
    for name in ("lift", "raw"):
        print(f"  {name:5s} acts on {100 * report['act_rate'][name]:5.1f}% of them; "
              f"the paper's six statements: {report['statements_acting_right'][name]}/6 act with the paper's skill")
    for line in report["acted"]["lift"]:
        print(f"    lift acted: {line}")


if __name__ == "__main__":
    main(sys.argv[1:])
