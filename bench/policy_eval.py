"""The decision measured: confusion matrices on the development remarks, their held-out third, and a null.

``python -m bench.policy_eval [--store DIR ...] [--policy P] [--null-size N] [--json] [--list]``

For each store (give ``--store`` twice for WordNet and WordNet + ConceptNet),
the remarks of ``bench/data/remarks.tsv`` are run on their scenes through the
same path as ``htask say --robot none`` (understand, then
:func:`htask.agent.decision.decide`) and counted as

* **act right** / **act wrong**: a skill started; right when it is the label;
* **offer right** / **offer wrong**: one skill offered (yes/no);
* **ask**: an open question; **decline**: "not something I can do";
* **missing**: "I have no ... here" (right for a skill this table cannot serve).

The rows are the development two thirds (what the calibration saw), the
held-out third (scored only here), and the **null**: a seeded sample of
WordNet 3.0's example sentences ("he rode a bicycle to work"), written for
no robot, where any start is a false start.  Then the targets of issue 11
item 5 on table-1, and the paper's six statements on its three tables.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from typing import Any

from bench.calibrate_decision import Bench
from bench.null import NULL_SEED, NULL_SIZE, example_sentences
from bench.eval_relatedness import STATEMENTS
from bench.remarks import NONE, read_remarks

CELLS = ("act right", "act wrong", "offer right", "offer wrong", "ask", "decline", "missing")


def cell(kind: str, skill: str | None, label: str) -> str:
    from htask.agent.policy import ACT, DECLINE, MISSING, OFFER

    if kind == ACT:
        return "act right" if skill == label else "act wrong"
    if kind == OFFER:
        return "offer right" if skill == label else "offer wrong"
    if kind == DECLINE:
        return "decline"
    if kind == MISSING:
        return "missing"
    return "ask"


class Evaluator:
    def __init__(self, memory: Any, policy: str) -> None:
        from htask.agent.decision import load_model

        self.bench = Bench(memory)
        self.policy = policy
        self.model = load_model("ppr", memory.manifest)

    def decide(self, text: str, scene: str) -> Any:
        from htask.agent.decision import decide

        u = self.bench.understand(text, scene)
        return decide(u, self.bench.scenes[scene], self.bench.recipes, self.bench.thresholds, self.model, self.policy)

    def scene_of(self, name: str) -> Any:
        if name not in self.bench.scenes:
            from htask.recipes.scene import resolve_scene

            self.bench.scenes[name] = resolve_scene(name)
        return self.bench.scenes[name]


def confusion(ev: Evaluator, rows: list[tuple[str, str, str]]) -> tuple[Counter, list[str]]:
    """(scene, label, text) rows -> cell counts, and one line per row for --list."""
    counts: Counter = Counter()
    lines = []
    for scene, label, text in rows:
        d = ev.decide(text, scene)
        skill = d.skill if d.kind == "act" else d.proposed
        c = cell(d.kind, skill, label)
        if c == "missing" and label != NONE and label in [s for s, _ in d.missing] + [d.proposed]:
            c = "missing"
        counts[c] += 1
        p = "" if d.probability is None else f" p={d.probability:.2f}"
        lines.append(f"{c:11s} {scene:12s} {label:8s} {text!r} -> {d.kind} {skill or ''}{p}")
    return counts, lines


def targets(ev: Evaluator, held: list[tuple[str, str, str]], null_counts: Counter, null_n: int) -> dict[str, Any]:
    """Issue 11 item 5 on table-1 (held-out third) and on the null."""
    need = [r for r in held if r[0] == "table-1" and r[1] in ("tea", "sandwich")]
    none = [r for r in held if r[0] == "table-1" and r[1] == NONE]
    need_c, _ = confusion(ev, need)
    none_c, _ = confusion(ev, none)
    n = max(len(need), 1)
    return {
        "need_remarks": len(need), "none_remarks": len(none),
        "right_started": round(need_c["act right"] / n, 4),
        "right_started_or_offered": round((need_c["act right"] + need_c["offer right"]) / n, 4),
        "wrong_started": need_c["act wrong"],
        "started_on_none": round(none_c["act wrong"] / max(len(none), 1), 4),
        "started_on_null": round(null_counts["act wrong"] / max(null_n, 1), 4),
    }


def statements(ev: Evaluator) -> dict[str, dict[str, str]]:
    out: dict[str, dict[str, str]] = {}
    for scene in ("table-1", "table-2", "table-3"):
        ev.scene_of(scene)
        for text, skill in STATEMENTS.items():
            d = ev.decide(text, scene)
            out.setdefault(scene, {})[text] = cell(d.kind, d.skill if d.kind == "act" else d.proposed, skill)
    return out


def evaluate(memory: Any, policy: str, null_size: int) -> dict[str, Any]:
    ev = Evaluator(memory, policy)
    remarks = read_remarks()
    dev = [(r.scene, r.label, r.text) for r in remarks if not r.held_out]
    held = [(r.scene, r.label, r.text) for r in remarks if r.held_out]
    null = [("table-1", NONE, t) for t in example_sentences(null_size, NULL_SEED)]
    report: dict[str, Any] = {"store": ev.bench.thresholds.store, "policy": policy,
                              "model": None if ev.model is None else {"act_at": ev.model.act_at,
                                                                      "offer_at": ev.model.offer_at}}
    lists: dict[str, list[str]] = {}
    started = time.perf_counter()
    for name, rows in (("development", dev), ("held-out", held), ("null", null)):
        counts, lines = confusion(ev, rows)
        report[name] = {"remarks": len(rows), **{c: counts[c] for c in CELLS}}
        lists[name] = lines
    report["ms_per_remark"] = round(1000 * (time.perf_counter() - started) / (len(dev) + len(held) + len(null)), 2)
    report["targets_held_out"] = targets(ev, held, Counter({"act wrong": report["null"]["act wrong"]}), len(null))
    report["statements"] = statements(ev)
    report["lists"] = lists
    return report


def print_report(report: dict[str, Any], show: bool) -> None:
    print(f"store {report['store']}, policy {report['policy']}, model {report['model']}, "
          f"{report['ms_per_remark']} ms per remark")
    print(f"  {'':12s} {'n':>5s} " + " ".join(f"{c:>11s}" for c in CELLS))
    for name in ("development", "held-out", "null"):
        row = report[name]
        print(f"  {name:12s} {row['remarks']:5d} " + " ".join(f"{row[c]:11d}" for c in CELLS))
    t = report["targets_held_out"]
    print(f"  held-out table-1: right skill started {100 * t['right_started']:.1f}% of {t['need_remarks']} needs "
          f"(target >= 90%), started or offered {100 * t['right_started_or_offered']:.1f}% (>= 97%), "
          f"wrong skill started {t['wrong_started']} (0), started on none {100 * t['started_on_none']:.1f}% of "
          f"{t['none_remarks']} (<= 2%); null: started on {100 * t['started_on_null']:.1f}% (<= 3%)")
    cells = Counter(c for scene in report["statements"].values() for c in scene.values())
    print(f"  the paper's six statements on three tables: " + ", ".join(f"{c} {n}" for c, n in sorted(cells.items())))
    for scene, rows in report["statements"].items():
        for text, c in rows.items():
            if c != "act right":
                print(f"    {scene}: {text!r} -> {c}")
    if show:
        for name, lines in report["lists"].items():
            print(f"  -- {name}")
            for line in lines:
                if not line.startswith("act right") or name != "null":
                    print(f"    {line}")


def main(argv: list[str]) -> None:
    from htask.agent.decision import DEFAULT_POLICY, POLICIES
    from htask.ontology.store import open_memory

    parser = argparse.ArgumentParser(prog="python -m bench.policy_eval", description=__doc__.split("\n")[0])
    parser.add_argument("--store", action="append", default=None, help="a store directory (repeat for several)")
    parser.add_argument("--policy", default=DEFAULT_POLICY, choices=POLICIES)
    parser.add_argument("--null-size", type=int, default=NULL_SIZE)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--list", action="store_true", help="one line per remark")
    args = parser.parse_args(argv)
    reports = []
    for store in args.store or [None]:
        report = evaluate(open_memory(store, build_if_missing=False), args.policy, args.null_size)
        reports.append(report)
        if not args.json:
            print_report(report, args.list)
    if args.json:
        for r in reports:
            r.pop("lists", None) if not args.list else None
        print(json.dumps(reports, indent=2))


if __name__ == "__main__":
    main(sys.argv[1:])
