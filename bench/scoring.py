"""Scoring speed: one utterance vs 8 items (store open), cold ``htask score``, 250 x 250 tables.

Targets (issue 3, item 14; issue 11, item 8): one utterance against 8 items
within 10 ms with the store already open, the calibrated decision included; a cold ``htask score`` process within 1.5 s; and
250 rows x 250 columns within a minute.  Measured, never asserted.

``python -m bench.scoring [--store DIR] [--measure jaccard|weighted-jaccard|ppr ...]``
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

from bench.eval_relatedness import STATEMENTS

ITEMS = ["bread", "cheese", "cup", "lettuce", "meat", "sugar", "tea", "teapot"]
EVAL = Path(__file__).resolve().parents[1].parent / "shared" / "eval" / "ws353-relatedness.txt"


def _vocabulary(n: int) -> list[str]:
    """n distinct real words: WS-353's, then WordNet's most common nouns from the scene's neighbourhood."""
    words: list[str] = []
    if EVAL.exists():
        for line in EVAL.read_text(encoding="utf-8").splitlines():
            for w in line.split("\t")[:2]:
                if w and w.lower() not in words:
                    words.append(w.lower())
    filler = ["water", "milk", "juice", "plate", "knife", "spoon", "table", "kitchen", "cook", "eat"]
    i = 0
    while len(words) < n:
        words.append(f"{filler[i % len(filler)]}{'' if i < len(filler) else i}")
        i += 1
    return words[:n]


def utterance_ms(memory, measure: str) -> list[float]:  # noqa: ANN001
    """Per-utterance time of analysis + scoring + choice, item profiles warm, words cold."""
    from htask.agent.choice import understand
    from htask.ontology.similarity import Scorer
    from htask.recipes.scene import resolve_scene

    from htask.ontology.objects import skill_uses
    from htask.recipes.loader import load_builtin_recipes

    scene = resolve_scene("table-1")
    uses = skill_uses(load_builtin_recipes())
    understand("warm up", scene, memory, measure=measure, uses=uses)  # loads NLTK, tagger, WordNet reader
    times = []
    for u in STATEMENTS:
        scorer = Scorer(memory, measure)
        columns = [scorer.item_term(i) for i in scene.categories]
        scorer.preload(columns=columns)  # the scene is known in advance: its item walks...
        if measure == "ppr":
            scorer.item_baselines(columns)  # ...and their margins of the policy's lift
        t = time.perf_counter()
        understand(u, scene, memory, scorer=scorer, uses=uses)
        times.append((time.perf_counter() - t) * 1000)
    return times


def decision_ms(memory, remarks: int = 40) -> tuple[list[float], list[float]]:  # noqa: ANN001
    """(understand, understand + calibrated decision) per remark, ms, in one pass: the paper's six statements and
    the first ``remarks`` development remarks at table-1, item walks warm, each remark's words cold."""
    from bench.remarks import development
    from htask.agent.decision import decide, load_model
    from htask.ontology.objects import skill_uses
    from htask.agent.choice import understand
    from htask.agent.policy import load_thresholds
    from htask.ontology.similarity import Scorer
    from htask.recipes.loader import load_builtin_recipes
    from htask.recipes.scene import resolve_scene

    scene = resolve_scene("table-1")
    recipes = load_builtin_recipes()
    uses = skill_uses(recipes)
    thresholds = load_thresholds("ppr", memory.manifest)
    model = load_model("ppr", memory.manifest)
    texts = list(STATEMENTS) + [r.text for r in development() if r.scene == "table-1"][:remarks]
    warm = Scorer(memory, "ppr")
    decide(understand("warm up", scene, memory, scorer=warm, uses=uses), scene, recipes, thresholds, model)
    only, full = [], []
    for text in texts:
        scorer = Scorer(memory, "ppr")
        columns = [scorer.item_term(i) for i in scene.categories]
        scorer.preload(columns=columns)
        scorer.item_baselines(columns)
        t = time.perf_counter()
        u = understand(text, scene, memory, scorer=scorer, uses=uses)
        t_understood = time.perf_counter()
        decide(u, scene, recipes, thresholds, model)
        only.append((t_understood - t) * 1000)
        full.append((time.perf_counter() - t) * 1000)
    return only, full


def cold_score_s(store: str, measure: str, runs: int = 3) -> list[float]:
    exe = Path(sys.executable).with_name("htask")
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run([str(exe), "score", "--store", store, "--measure", measure, "--json"],
                       check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return times


def big_table_s(memory, measure: str, n: int) -> float:  # noqa: ANN001
    from htask.ontology.similarity import Scorer

    words = _vocabulary(2 * n)
    t = time.perf_counter()
    Scorer(memory, measure).table(words[:n], words[n:2 * n])
    return time.perf_counter() - t


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.scoring")
    parser.add_argument("--store", default=None, help="store directory (default: HTASK_STORE or the cache dir)")
    parser.add_argument("--measure", action="append", default=None)
    parser.add_argument("--size", type=int, default=250)
    parser.add_argument("--decision-only", action="store_true", help="only the remark -> decision timing")
    args = parser.parse_args(argv)
    from htask.ontology.store import open_memory, resolve

    memory = open_memory(args.store)
    store = str(resolve(args.store))
    only, full = decision_ms(memory)
    print(f"analysis + scoring + calibrated decision (ppr, {len(full)} remarks): median {statistics.median(full):.1f} ms, "
          f"max {max(full):.1f} ms (target 10 ms); of which analysis + scoring: median "
          f"{statistics.median(only):.1f} ms", flush=True)
    if args.decision_only:
        return
    for measure in args.measure or ["jaccard", "ppr"]:
        ms = utterance_ms(memory, measure)
        cold = cold_score_s(store, measure)
        big = big_table_s(memory, measure, args.size)
        print(f"{measure:17s} utterance vs 8 items: median {statistics.median(ms):7.1f} ms, max {max(ms):7.1f} ms "
              f"(target 10 ms) | cold `htask score`: best {min(cold):.2f} s (target 1.5 s) | "
              f"{args.size}x{args.size}: {big:.1f} s (target 60 s)", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
