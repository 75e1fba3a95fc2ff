"""Success of the simulated Baxter on seeded random reachable scenes, per skill and number of arms.

``python -m bench.random_scenes [--seeds N] [--first S] [--skills tea,sandwich] [--arms 1,2] [--json FILE]``

Why: the paper's three tables are three layouts; the generator
(:func:`htask.robot.scene_random.random_scene`) gives any number of
reproducible ones.  For every (skill, arms) population this runs ``N`` seeds
(the same seed is the scene, the perception noise and the run) and reports:

* success (the executor's verdict; every action's outcome is judged by the
  oracle on the true world state, :mod:`htask.robot.oracle`);
* crashes: a run that raised instead of ending with a verdict (the exception
  type and the seed);
* limit excursions: runs with any commanded sample over Baxter's limits
  (trajectory samples and finite differences of what the world received);
* clearance violations: runs whose arms came closer than the documented
  clearance (checked every physics step);
* placement error from the true final poses (median, p95, max) over the
  successful place actions;
* each failure kind with the seeds that reproduce it
  (``htask run SKILL --seed S --robots A``).

A measurement to report, never a pass/fail test.  Runs go through worker
processes (one by default; ``--jobs`` on a machine with idle cores), so a run
that kills its process counts as a crash of its seed.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import traceback
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np


def run_one(skill: str, robots: int, seed: int) -> dict[str, Any]:
    """One seeded run, as a small dict (picklable, for worker processes)."""
    from htask.recipes.loader import find_recipe, load_builtin_recipes
    from htask.robot.scene_random import random_scene
    from htask.robot.sim_run import run_skill_in_sim

    started = time.perf_counter()
    out: dict[str, Any] = {"skill": skill, "robots": robots, "seed": seed}
    try:
        chosen = find_recipe(skill)
        forest = dict(load_builtin_recipes())
        forest[chosen.skill] = chosen
        run = run_skill_in_sim(chosen, list(forest.values()), random_scene(seed), robots=robots, seed=seed)
    except Exception as exc:  # a crash is what this benchmark counts
        out.update(success=False, crash=f"{type(exc).__name__}: {exc}", failures=[],
                   trace=traceback.format_exc(limit=4), wall_s=time.perf_counter() - started)
        return out
    report = run.report
    out.update(
        success=bool(report["success"]), crash=None,
        failures=[a["failure"] for a in report["actions"] if not a["success"]],
        placement_errors=[a["placement_error_m"] for a in report["actions"]
                          if a["success"] and a.get("placement_error_m") is not None],
        limit_violations=int(report["limit_violations"]),
        clearance_violations=int(report.get("clearance_violations", report.get("arm_proximity_events", 0))),
        min_arm_distance_m=report.get("min_arm_distance_m"),
        sim_s=float(report["sim_time_s"]), wall_s=time.perf_counter() - started,
        reason=run.result.reason,
    )
    return out


def run_all(tasks: list[tuple[str, int, int]], jobs: int) -> list[dict[str, Any]]:
    """Every task in worker processes, so that a run that kills its process (a segfault in the physics)
    is counted as a crash of that seed instead of ending the benchmark.  When a worker dies the pool
    breaks for every task it had; those are run again one process each, and one that dies again is
    the crash."""
    from concurrent.futures.process import BrokenProcessPool

    results: dict[int, dict[str, Any]] = {}
    broken: list[int] = []
    with ProcessPoolExecutor(jobs) as pool:
        futures = [pool.submit(run_one, *task) for task in tasks]
        for index, future in enumerate(futures):
            try:
                results[index] = future.result()
                r = results[index]
                print(f"{r['skill']} x{r['robots']} seed {r['seed']}: "
                      f"{'ok' if r['success'] else 'FAILED ' + _run_kind(r)}", file=sys.stderr, flush=True)
            except BrokenProcessPool:
                broken.append(index)
    for index in broken:
        skill, robots, seed = tasks[index]
        try:
            with ProcessPoolExecutor(1) as pool:
                results[index] = pool.submit(run_one, skill, robots, seed).result()
        except BrokenProcessPool:
            results[index] = {"skill": skill, "robots": robots, "seed": seed, "success": False, "failures": [],
                              "crash": "ProcessDied: the run killed its process (signal)", "trace": "", "wall_s": 0.0}
    return [results[i] for i in range(len(tasks))]


def _run_kind(r: dict[str, Any]) -> str:
    """One failure kind per failed run: the crash, else the last failed action's kind."""
    if r["crash"]:
        return "crash:" + r["crash"].split(":")[0]
    if r["failures"]:
        return str(r["failures"][-1])
    return "failed"


def summarize(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    groups: dict[tuple[str, int], list[dict[str, Any]]] = defaultdict(list)
    for r in results:
        groups[(r["skill"], r["robots"])].append(r)
    rows = []
    for (skill, robots), rs in sorted(groups.items()):
        errors = [e for r in rs for e in r.get("placement_errors", [])]
        kinds: dict[str, list[int]] = defaultdict(list)
        for r in rs:
            if not r["success"]:
                kinds[_run_kind(r)].append(r["seed"])
        rows.append({
            "skill": skill, "robots": robots, "runs": len(rs),
            "success": sum(r["success"] for r in rs),
            "crashes": sum(bool(r["crash"]) for r in rs),
            "limit_excursion_runs": sum(r.get("limit_violations", 0) > 0 for r in rs),
            "clearance_violation_runs": sum(r.get("clearance_violations", 0) > 0 for r in rs),
            "placement_error_cm": {
                "median": round(float(np.median(errors)) * 100, 2) if errors else None,
                "p95": round(float(np.percentile(errors, 95)) * 100, 2) if errors else None,
                "max": round(float(np.max(errors)) * 100, 2) if errors else None,
            },
            "failure_seeds": {k: v for k, v in sorted(kinds.items())},
            "wall_s": round(sum(r["wall_s"] for r in rs), 1),
        })
    return rows


def _print(rows: list[dict[str, Any]]) -> None:
    print(f"{'skill':9} {'arms':>4} {'success':>12} {'crash':>5} {'limits':>6} {'clear':>5} "
          f"{'err med/p95/max cm':>20} {'wall s':>7}")
    for row in rows:
        e = row["placement_error_cm"]
        err = "-" if e["p95"] is None else f"{e['median']:.2f}/{e['p95']:.2f}/{e['max']:.2f}"
        rate = 100.0 * row["success"] / row["runs"]
        print(f"{row['skill']:9} {row['robots']:>4} {row['success']:>4}/{row['runs']:<3} {rate:5.1f}% "
              f"{row['crashes']:>5} {row['limit_excursion_runs']:>6} {row['clearance_violation_runs']:>5} "
              f"{err:>20} {row['wall_s']:>7.1f}")
    for row in rows:
        for kind, seeds in row["failure_seeds"].items():
            print(f"  {row['skill']} x{row['robots']} {kind}: seeds {', '.join(map(str, seeds))}")


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.random_scenes", description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=100, help="seeds per population (default 100)")
    parser.add_argument("--first", type=int, default=1, help="first seed (default 1)")
    parser.add_argument("--skills", default="tea,sandwich")
    parser.add_argument("--arms", default="1,2")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--json", default=None, help="also write every run and the summary to this file")
    args = parser.parse_args(argv)
    tasks = [(skill, int(arms), seed) for skill in args.skills.split(",") for arms in args.arms.split(",")
             for seed in range(args.first, args.first + args.seeds)]
    started = time.perf_counter()
    results = run_all(tasks, max(1, args.jobs))
    rows = summarize(results)
    _print(rows)
    for r in results:
        if r["crash"]:
            print(f"crash {r['skill']} x{r['robots']} seed {r['seed']}: {r['trace']}", file=sys.stderr)
    print(f"{len(results)} runs in {time.perf_counter() - started:.0f} s wall")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"summary": rows, "runs": results}, fh, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:])
