"""Calibrate when the robot should not act: thresholds from a null distribution of random words.

``python -m bench.calibrate_policy [--store DIR] [--measure M] [--scene S] [--size N] [--seed K] [--write]``

A fixed, seeded sample of WordNet lemmas (single alphabetic words of at least
three letters; nouns, verbs and adjectives; the scene's own item names left
out) is scored against the scene's items with the same scorer ``htask say``
uses.  Random words are what "nothing in particular was asked for" looks like,
so :mod:`htask.agent.policy` sets

* ``min_score`` = the 95th percentile of their best skill scores, and
* ``max_ratio`` = the 95th percentile of their second-skill / best-skill
  ratios (among those relating to at least one skill; unset with fewer than
  ``MIN_RATIO_SAMPLES`` of them).

For ``ppr`` the strength check is on the *lift* instead
(:mod:`htask.ontology.background`): the same random lemmas, as remarks, are
scored against ``NULL_OBJECTS`` random objects (nouns made as ``objects.ttl``
makes objects, a different seed from the background's), and ``min_lift`` per
table size ``k`` is the 95th percentile of the best lift on random tables of
``k`` of those objects (:func:`htask.agent.policy.lift_thresholds`).

With ``--write`` the numbers and their provenance (sample size, seed,
population, the store's manifest sources and counts, the items, the null
quantiles, the run time) go into ``ontology/data/policy.json``, replacing the
entry for the same measure and store kind.  The paper's six statements are
then shown with the new thresholds, for information only: nothing here is
fitted to them.
"""

from __future__ import annotations

import argparse
import json
import random
import time
from pathlib import Path
from typing import Any

from bench.eval_relatedness import STATEMENTS

QUANTILES = (5, 25, 50, 75, 90, 95, 99)
NULL_OBJECTS = 256
NULL_OBJECT_SEED = 1216
TABLE_SIZES = tuple(range(1, 25))
TABLE_DRAWS = 20


def population(exclude: set[str]) -> list[tuple[str, str]]:
    """Every eligible (WordNet lemma, part of speech), sorted, so a seed always draws the same sample.

    A remark's content word is walked from its senses of the part of speech its
    sentence gives it (``Scorer.seeds``), so a null word is too: each lemma is
    drawn with one of its parts of speech, as a tagger would have given it.
    """
    from htask.ontology.wordnet_source import open_wordnet

    wn = open_wordnet()
    pairs: set[tuple[str, str]] = set()
    for pos in ("n", "v", "a"):
        for name in wn.all_lemma_names(pos=pos):
            if name.isalpha() and name.islower() and len(name) >= 3 and name not in exclude:
                pairs.add((name, pos))
    return sorted(pairs)


def lift_null(memory: Any, scorer: Any, word_terms: list[Any]) -> Any:
    """Lifts of random remarks (rows) against random objects (columns), as :meth:`Scorer.lifts` computes them."""
    import numpy as np

    from htask.ontology import background, ppr, ppr_profiles

    graph = ppr.load_graph(memory)
    yardstick = scorer.background()
    objects = background.random_objects(graph, NULL_OBJECTS, NULL_OBJECT_SEED)
    walks = [w for w in ppr_profiles.item_walks(memory, graph, [s for _, s in objects], persist=[False] * len(objects))
             if w is not None and w.norm > 0]
    fields = np.stack([w.field for w in walks], axis=1)
    norms = np.array([w.norm for w in walks])
    bases = np.array([yardstick.item_baseline(w) for w in walks])
    rows = []
    for term in word_terms:
        walk = scorer.row_profile(term)
        scorer.forget_row(term)
        if walk is None or walk.norm == 0:
            continue
        cosines = (walk.mass @ fields[walk.nodes, :]) / (walk.norm * norms)  # ppr_profiles.cosine, per column
        word_base = yardstick.word_baseline(walk)
        rows.append([yardstick.lift(float(c), word_base, float(b)) for c, b in zip(cosines, bases)])
    return np.array(rows, dtype=float), len(walks)


def calibrate(memory: Any, scene: Any, measure: str, size: int, seed: int) -> dict[str, Any]:
    from htask.agent import policy
    from htask.ontology.objects import skill_uses
    from htask.ontology.similarity import Scorer

    started = time.perf_counter()
    items = list(scene.categories)
    words = population(set(items))
    sample = random.Random(seed).sample(words, min(size, len(words)))
    scorer = Scorer(memory, measure)
    item_terms = [scorer.item_term(i) for i in items]
    word_terms = [scorer.word_term(w, pos) for w, pos in sample]
    scorer.preload(columns=item_terms)
    rows = []
    for term in word_terms:
        row = scorer.score_terms(term, item_terms)
        rows.append(None if all(v is None for v in row.values()) else row)
        scorer.forget_row(term)
    from htask.recipes.loader import load_builtin_recipes

    uses = {s: tuple(c for c in cats if c in items) for s, cats in skill_uses(load_builtin_recipes()).items()}
    uses = {s: c for s, c in uses.items() if c}
    null = policy.null_statistics(rows, uses)
    min_score, max_ratio = policy.thresholds_from_null(null)
    rule = {
        "min_score": f"{policy.MIN_SCORE_PERCENTILE:g}th percentile of the random lemmas' best skill scores",
        "max_ratio": f"{policy.MARGIN_PERCENTILE:g}th percentile of their second-skill/best-skill ratios "
                     "(lemmas relating to at least one skill)",
    }
    lift_entry: dict[str, Any] = {}
    if measure == "ppr":
        lifts, objects = lift_null(memory, scorer, word_terms)
        min_lift = policy.lift_thresholds(lifts, TABLE_SIZES, TABLE_DRAWS, seed)
        rule["min_lift"] = (f"{policy.MIN_SCORE_PERCENTILE:g}th percentile of the best lift of a random lemma on a "
                            f"table of k random objects ({TABLE_DRAWS} tables per lemma and k)")
        import numpy as np

        lift_entry = {
            "min_lift": {str(k): round(v, 4) for k, v in min_lift.items()},
            "lift_null": {"remarks": int(lifts.shape[0]), "objects": objects, "object_seed": NULL_OBJECT_SEED,
                          "pair_quantiles": {str(q): round(float(np.percentile(lifts, q)), 4) for q in QUANTILES}},
        }
        min_score = None  # the lift replaces the raw score's check (htask.agent.policy)
        rule.pop("min_score")
    return {
        "measure": measure,
        "store": policy.store_key(memory.manifest),
        "min_score": None if min_score is None else round(min_score, 6),
        "max_ratio": None if max_ratio is None else round(max_ratio, 6),
        **lift_entry,
        "rule": rule,
        "sample": {
            "size": len(sample), "seed": seed, "population_size": len(words),
            "population": "WordNet 3.0 (lemma, part of speech) pairs (n, v, a), alphabetic, lower case, >= 3 letters, "
                          "not an item name; each walked from its senses of that part of speech",
            "unknown": null.unknown, "relating_to_a_skill": len(null.ratios),
            "scoring_zero": sum(1 for b in null.best if b <= 0),
        },
        "null_quantiles": {
            "best": {str(q): round(policy.percentile(null.best, q), 6) for q in QUANTILES} if null.best else {},
            "ratio": {str(q): round(policy.percentile(null.ratios, q), 6) for q in QUANTILES} if null.ratios else {},
        },
        "scene": {"name": scene.name, "items": items},
        "skills": {s: list(c) for s, c in sorted(uses.items())},
        "store_manifest": {
            "sources": memory.manifest.get("sources", []),
            "counts": {k: v for k, v in memory.manifest.get("counts", {}).items() if k != "relations"},
            "built_at": memory.manifest.get("built_at"),
        },
        "seconds": round(time.perf_counter() - started, 1),
    }


def write(entry: dict[str, Any], path: Path) -> None:
    from htask.agent.policy import POLICY_FORMAT

    doc: dict[str, Any] = {"format": POLICY_FORMAT, "calibrations": []}
    if path.exists():
        doc = json.loads(path.read_text(encoding="utf-8"))
    doc["format"] = POLICY_FORMAT  # format 2 adds min_lift; format-1 entries read the same
    doc["description"] = ("Thresholds of htask.agent.policy, set from a null distribution of random WordNet "
                          "lemmas by `python -m bench.calibrate_policy --write`; do not edit by hand.")
    keep = [e for e in doc.get("calibrations", [])
            if (e.get("measure"), e.get("store")) != (entry["measure"], entry["store"])]
    doc["calibrations"] = sorted(keep + [entry], key=lambda e: (e["measure"], e["store"]))
    path.write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


def main(argv: list[str]) -> None:
    from htask.ontology.objects import skill_uses
    from htask.agent.choice import understand
    from htask.agent.policy import decide, policy_path, thresholds_of
    from htask.ontology.similarity import DEFAULT_MEASURE
    from htask.ontology.store import open_memory
    from htask.recipes.loader import load_builtin_recipes
    from htask.recipes.scene import resolve_scene

    parser = argparse.ArgumentParser(prog="python -m bench.calibrate_policy", description=__doc__.split("\n")[0])
    parser.add_argument("--store", default=None)
    parser.add_argument("--measure", default=DEFAULT_MEASURE)
    parser.add_argument("--scene", default="table-1")
    parser.add_argument("--size", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=20240601)
    parser.add_argument("--write", action="store_true", help="update ontology/data/policy.json")
    args = parser.parse_args(argv)

    memory = open_memory(args.store, build_if_missing=False)
    scene = resolve_scene(args.scene)
    entry = calibrate(memory, scene, args.measure, args.size, args.seed)
    print(json.dumps({k: entry[k] for k in ("measure", "store", "min_score", "max_ratio", "min_lift", "sample",
                                            "null_quantiles", "seconds") if k in entry}, indent=2))
    if args.write:
        write(entry, policy_path())
        print(f"wrote {policy_path()}")
    thresholds = thresholds_of(entry)
    recipes = load_builtin_recipes()
    print(f"{'statement':<28} {'proposed':<9} {'decision':<16} {'best':>8} {'lift':>6} {'ratio':>6}")
    for text in STATEMENTS:
        u = understand(text, scene, memory, measure=args.measure, uses=skill_uses(recipes))
        d = decide(u, scene, recipes, thresholds)
        best = d.skill_scores.get(d.proposed or "", 0.0)
        ratio = "-" if d.ratio is None else f"{d.ratio:.2f}"
        lift = "-" if d.lift is None else f"{d.lift:.2f}"
        print(f"{text:<28} {str(d.proposed):<9} {d.kind:<16} {best:>8.4f} {lift:>6} {ratio:>6}")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
