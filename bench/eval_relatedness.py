"""Evaluate the similarity measures on WS-353 relatedness (Agirre et al. 2009 split).

For each measure: Spearman's rho between the measure's scores and the mean
human judgements over the pairs whose two words the store knows (coverage is
printed), and rho with unknown pairs scored 0.  Also the checks of issue 3
item 11 (the paper's nine Table 1 rows, the six statements), so one run says
whether a measure "wins on the checks".

``python -m bench.eval_relatedness [--store DIR] [--measure M ...] [--data FILE]``
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "eval" / "ws353-relatedness.txt"
PAPER_ROWS = {"hot": "tea", "hungry": "sandwich", "thirst": "tea", "sandwich": "sandwich", "drink": "tea",
              "food": "sandwich", "burger": "sandwich", "coffee": "tea", "cold": "tea"}
PAPER_BEST = {"hot": None, "hungry": None}  # the paper's exact numbers are not available offline
STATEMENTS = {"I am thirsty": "tea", "It is cold outside": "tea", "I need something to drink": "tea",
              "I am hungry": "sandwich", "I want to make a sandwich": "sandwich", "I need some food": "sandwich"}


def read_pairs(path: Path) -> list[tuple[str, str, float]]:
    pairs = []
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split("\t")
        if len(parts) >= 3:
            pairs.append((parts[0].lower(), parts[1].lower(), float(parts[2])))
    return pairs


def relatedness(memory, measure: str, pairs: list[tuple[str, str, float]]) -> dict[str, float]:  # noqa: ANN001
    from scipy.stats import spearmanr

    from htask.ontology.similarity import Scorer

    scorer = Scorer(memory, measure)
    terms = {w: scorer.word_term(w) for a, b, _ in pairs for w in (a, b)}
    scorer.preload(rows=list({terms[a] for a, _, _ in pairs}), columns=list({terms[b] for _, b, _ in pairs}))
    known, gold_known, all_scores, gold_all = [], [], [], []
    for a, b, gold in pairs:
        s = scorer.compare(scorer.row_profile(terms[a]), scorer.column_profile(terms[b]))
        all_scores.append(0.0 if s is None else s)
        gold_all.append(gold)
        if s is not None:
            known.append(s)
            gold_known.append(gold)
    return {
        "pairs": len(pairs),
        "covered": len(known),
        "rho_covered": float(spearmanr(known, gold_known).statistic),
        "rho_all": float(spearmanr(all_scores, gold_all).statistic),
    }


def checks(memory, measure: str) -> tuple[int, int, list[str]]:  # noqa: ANN001
    from htask.ontology.objects import skill_uses
    from htask.agent.choice import skill_of
    from htask.agent.choice import understand
    from htask.ontology.similarity import Scorer
    from htask.recipes.scene import resolve_scene

    from htask.recipes.loader import load_builtin_recipes

    uses = skill_uses(load_builtin_recipes())
    owner = skill_of(uses)
    items = ["bread", "cheese", "cup", "lettuce", "meat", "sugar", "tea", "teapot"]
    table = Scorer(memory, measure).table(list(PAPER_ROWS), items)
    misses = [r.word for r in table.rows if owner.get(r.best) != PAPER_ROWS[r.word]]
    scene = resolve_scene("table-1")
    scorer = Scorer(memory, measure)
    wrong = [u for u, skill in STATEMENTS.items() if understand(u, scene, memory, scorer=scorer, uses=uses).skill != skill]
    return len(PAPER_ROWS) - len(misses), len(STATEMENTS) - len(wrong), misses + wrong


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.eval_relatedness")
    parser.add_argument("--store", default=None)
    parser.add_argument("--measure", action="append", default=None)
    parser.add_argument("--data", type=Path, default=DATA)
    args = parser.parse_args(argv)
    from htask.ontology.store import open_memory

    memory = open_memory(args.store)
    sources = ", ".join(s["kind"] for s in memory.manifest.get("sources", []))
    print(f"store: {memory.location} ({sources})")
    pairs = read_pairs(args.data) if args.data.exists() else []
    for measure in args.measure or ["jaccard", "weighted-jaccard", "ppr"]:
        t = time.perf_counter()
        rows, statements, misses = checks(memory, measure)
        line = f"{measure:17s} Table 1 rows {rows}/9, statements {statements}/6"
        if pairs:
            r = relatedness(memory, measure, pairs)
            line += (f" | WS-353 rel: rho {r['rho_covered']:.3f} on {r['covered']}/{r['pairs']} covered pairs, "
                     f"{r['rho_all']:.3f} with unknown as 0")
        line += f" | {time.perf_counter() - t:.0f} s"
        if misses:
            line += f" | misses: {', '.join(misses)}"
        print(line, flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
