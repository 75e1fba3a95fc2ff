"""Simulation benchmark: speed of full skill runs, trajectory timing quality, one arm vs two.

``python -m bench.sim [--quick]`` prints:

1. real-time factor (simulated s / wall s, and simulated s / CPU s of this
   process, which is less sensitive to other load on a shared machine) of tea
   and sandwich on the three paper scenes in DIRECT mode, with the wall time
   split into planning (IK + TOPP-RA + collision checks) and the rest
   (physics, control, perception); and the bare physics step cost of the
   world for reference;
2. TOPP-RA planning time per segment (all segments of those runs);
3. each executed segment's duration against the optimum under the *full*
   limits (margin 1.0 on toppra's own grid: the honest reference, since the
   timing itself runs at 0.95 of the limits), against the TOPP-RA optimum of the
   same scaled limits, and against
   a constant-path-speed baseline over the same spline (whole run totals), and
   the optimum on our coarser TOPP-RA grid against toppra's own finer grid;
4. the cost of ``--record`` (GIF) against the same run unrecorded, and the
   GIF's frame count and playing time against the simulated time;
5. makespan with one arm at a time (``--robots 1``) and with two arms, on the
   paper scenes and on a variant of table-1 with the sugar moved to the
   right arm's half (where the AND of tea can run on both arms at once).

Numbers depend on the machine's load; run on a quiet machine to compare.
"""

from __future__ import annotations

import dataclasses
import statistics
import sys
import time

from htask.core.rates import STEPS_PER_SECOND, TIME_STEP_S

SCENES = ("table-1", "table-2", "table-3")
SKILLS = ("tea", "sandwich")


def _run(skill: str, scene, robots: int):
    from htask.recipes.loader import find_recipe
    from htask.robot.sim_run import run_skill_in_sim

    return run_skill_in_sim(find_recipe(skill), None, scene, robots=robots, seed=0)


def _timed_run(skill: str, scene, robots: int):
    """A run and the CPU seconds this process spent on it."""
    started = time.process_time()
    run = _run(skill, scene, robots)
    return run, time.process_time() - started


def _split_scene():
    from htask.recipes.scene import resolve_scene

    scene = resolve_scene("table-1")
    objects = tuple(dataclasses.replace(o, position=(0.60, -0.52)) if o.instance == "Sugar" else o
                    for o in scene.objects)
    return dataclasses.replace(scene, name="table-1-split", objects=objects)


def _step_cost(scene) -> float:
    from htask.robot.sim_team import SOLVER_ITERATIONS
    from htask.robot.world import World

    with World(scene) as world:
        world.client.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS)
        world.step(STEPS_PER_SECOND)
        started = time.perf_counter()
        world.step(1200)
        return (time.perf_counter() - started) / 1200


def _recording_cost(scene) -> None:
    """Wall time of tea on ``scene`` recorded to a GIF against the same run unrecorded (same process)."""
    import tempfile
    from pathlib import Path

    from htask.recipes.loader import find_recipe
    from htask.robot.sim_run import run_skill_in_sim

    plain = min(_timed_wall(lambda: _run("tea", scene, 2)) for _ in range(2))
    with tempfile.TemporaryDirectory() as folder:
        gif = Path(folder) / "tea.gif"
        started = time.perf_counter()
        run = run_skill_in_sim(find_recipe("tea"), None, scene, robots=2, seed=0, record=gif)
        recorded = time.perf_counter() - started
    rec = run.report.get("recording", {})
    print(f"recording (--record, tea on {scene.name}): {recorded:.2f} s wall against {plain:.2f} s unrecorded "
          f"= {recorded / plain:.2f}x; {rec.get('frames')} frames playing {rec.get('playing_time_s')} s for "
          f"{run.report['sim_time_s']:.2f} s simulated")


def _timed_wall(fn) -> float:
    started = time.perf_counter()
    fn()
    return time.perf_counter() - started


def main(argv: list[str]) -> None:
    from htask.recipes.scene import resolve_scene
    from htask.robot.trajectory import constant_velocity_duration, time_parametrize

    quick = "--quick" in argv
    scenes = SCENES[:1] if quick else SCENES
    step = _step_cost(resolve_scene("table-1"))
    print(f"bare physics step (table-1 world, no control): {step * 1e3:.3f} ms (= {TIME_STEP_S / step:.1f}x real time at most)")
    print()
    import toppra  # noqa: F401  (the one-off toppra/scipy import is not part of any run)

    print(f"{'skill':<9}{'scene':<10}{'ok':<4}{'sim s':>7}{'wall s':>8}{'cpu s':>7}{'plan s':>8}{'RTF':>7}"
          f"{'RTF cpu':>9}{'RTF excl. plan':>16}{'bare-step ceiling':>19}{'violations':>12}")
    seg_times, executed, optimum, baseline = [], 0.0, 0.0, 0.0
    fine_total, grid_ratio, grids, fine_grids = 0.0, [], [], []
    full_optimum = 0.0
    action_plan, action_real = 0.0, 0.0
    makespans: dict[tuple[str, str], dict[int, float]] = {}
    for scene_name in scenes:
        scene = resolve_scene(scene_name)
        for skill in SKILLS:
            run, cpu = _timed_run(skill, scene, 2)
            r = run.report
            plan_s = run.team.stats.plan_time_s
            sim, wall = r["sim_time_s"], r["wall_time_s"]
            print(f"{skill:<9}{scene_name:<10}{'yes' if r['success'] else 'NO':<4}{sim:>7.1f}{wall:>8.1f}{cpu:>7.1f}"
                  f"{plan_s:>8.1f}{sim / wall:>7.1f}{sim / cpu:>9.1f}{sim / max(1e-9, wall - plan_s):>16.1f}"
                  f"{TIME_STEP_S / step:>19.1f}{r['limit_violations']:>12}")
            makespans.setdefault((skill, scene_name), {})[2] = sim
            for plan in run.team.plans_used:
                action_plan += plan.duration_s
                for seg in [plan.to_hover, plan.descend] + plan.after_grasp + plan.after_release:
                    traj = seg.traj
                    if traj.empty or traj.waypoints is None:
                        continue
                    seg_times.append(traj.plan_time_s)
                    executed += traj.duration_s
                    optimum += traj.optimal_duration_s
                    baseline += constant_velocity_duration(traj.waypoints)
                    fine = time_parametrize(traj.waypoints, library_grid=True)
                    fine_total += fine.optimal_duration_s
                    # The honest reference: the optimum under the *full* limits (the timing uses 0.95 of them).
                    full_optimum += time_parametrize(traj.waypoints, margin=1.0, library_grid=True).optimal_duration_s
                    grid_ratio.append(traj.optimal_duration_s / fine.optimal_duration_s - 1)
                    grids.append(traj.gridpoints)
                    fine_grids.append(fine.gridpoints)
            action_real += sum(a.end_s - a.start_s for a in run.run_report.actions)
    print()
    if seg_times:
        ms = sorted(t * 1e3 for t in seg_times)
        print(f"TOPP-RA per segment: n={len(ms)}, median {statistics.median(ms):.1f} ms, "
              f"mean {statistics.mean(ms):.1f} ms, max {ms[-1]:.1f} ms")
    print(f"segment durations, all runs: executed (240 Hz samples) {executed:.2f} s, TOPP-RA optimum "
          f"{optimum:.2f} s (+{(executed / optimum - 1) * 100:.2f} %), constant-speed baseline {baseline:.2f} s "
          f"(TOPP-RA optimum is {(1 - optimum / baseline) * 100:.0f} % shorter)")
    if full_optimum:
        print(f"executed against the optimum under the full limits (margin 1.0, toppra's own grid): "
              f"{full_optimum:.2f} s, ratio {executed / full_optimum:.4f} (+{(executed / full_optimum - 1) * 100:.2f} %; "
              f"the timing keeps 5 % of each limit for the samples between grid points)")
    if grids:
        print(f"TOPP-RA grid: median {statistics.median(grids):.0f} points per segment (toppra's own grid: "
              f"{statistics.median(fine_grids):.0f}); optimum on it {(optimum / fine_total - 1) * 100:+.2f} % in total, "
              f"worst segment {max(grid_ratio) * 100:+.2f} %")
    print(f"whole actions: planned {action_plan:.1f} s, executed {action_real:.1f} s "
          f"(includes lock waits; approach re-targets)")
    _recording_cost(resolve_scene("table-1"))
    print()
    print(f"{'makespan':<10}{'scene':<15}{'1 arm s':>9}{'2 arms s':>10}{'speed-up':>10}")
    extra = [] if quick else [("tea", _split_scene())]
    for skill, scene in [(k, resolve_scene(s)) for s in scenes for k in SKILLS] + extra:
        one = _run(skill, scene, 1).report
        two = makespans.get((skill, scene.name), {}).get(2)
        if two is None:
            two = _run(skill, scene, 2).report["sim_time_s"]
        print(f"{skill:<10}{scene.name:<15}{one['sim_time_s']:>9.1f}{two:>10.1f}{one['sim_time_s'] / two:>10.2f}"
              f"{'' if one['success'] else '  (1 arm failed)'}")


if __name__ == "__main__":
    main(sys.argv[1:])
