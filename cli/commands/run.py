"""``htask run SKILL``: run a skill's task tree by activation spreading.

Two back ends sit side by side here, each a function returning the executor's
result and events: :func:`_run_dry` (the scripted fake robot, ``--dry-run``)
and :func:`_run_sim` (the PyBullet Baxter, ``--scene FILE`` or ``--seed``).
Everything after the run - stage display, summary, ``--json`` document,
``--trace`` file - is shared: one :class:`~htask.recipes.report.RunReport`
built from the events, rendered by library code (:mod:`htask.recipes.stages`,
:mod:`htask.recipes.report`).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from htask.cli.options import check_display, json_option, recipes_option
from htask.cli.output import emit_json, note
from htask.core.errors import TaskFailed, UsageError

if TYPE_CHECKING:
    from htask.recipes.events import Event
    from htask.recipes.report import RunReport
    from htask.recipes.spreading import RunResult
    from htask.recipes.library import Library
    from htask.recipes.tree import SkillTree


def _load_forest(skill: str, recipe_dirs: list[Path]) -> tuple["SkillTree", list["SkillTree"], "Library"]:
    """The chosen skill and every skill the SkillNode sits over (the user's and built-in skills, or a file)."""
    from htask.recipes.library import load_library

    library = load_library(recipe_dirs, notify=note)
    chosen = library.find_recipe(skill)
    forest = dict(library.recipes)
    forest[chosen.skill] = chosen
    return chosen, list(forest.values()), library


def _run_dry(
    chosen: "SkillTree", forest: list["SkillTree"], robots: int, failing: list[str]
) -> tuple["RunResult", list["Event"]]:
    """Run on the fake robot: every action succeeds after the documented model duration,
    except those named by ``--fail`` (object instance or node id), which fail."""
    from htask.recipes.spreading import Executor
    from htask.robot.fake import FakeTeam, Scripted

    team = FakeTeam(robots, script={name: Scripted(success=False) for name in failing})
    executor = Executor(forest, team, skill=chosen.skill)
    events: list[Event] = []
    result = executor.run(events.append)
    return result, events


def _check_failing(forest: list["SkillTree"], failing: list[str]) -> None:
    """UsageError for a --fail name that is neither an object instance nor a node id of the skills run."""
    from htask.core.sourcefile import did_you_mean

    known = {n.node_id for tree in forest for n in tree.root.walk()}
    known |= {name for tree in forest for use in tree.objects for name in use.instances}
    for name in failing:
        if name not in known:
            raise UsageError(f"--fail {name!r} names no object instance or node id of the skill{did_you_mean(name, known)}")


def _run_sim(
    chosen: "SkillTree", forest: list["SkillTree"], scene_name: str | None, seed: int | None, robots: int,
    gui: bool, record: Path | None, as_json: bool, perturb: list[str] = (), remove: list[str] = (),
) -> tuple["RunResult", list["Event"]]:
    """Run in PyBullet (DIRECT unless --gui): a scene file, or a random scene from --seed.

    What the arms are doing is said on stderr as it happens (:func:`narrated_run`); the events end
    with the world's account (placement errors, moved objects, limit violations, times).
    """
    from htask.cli.output import stderr
    from htask.cli.progress import narrated_run, show_stages
    from htask.recipes.scene import resolve_scene

    show_stages()  # writing a --record animation takes seconds after the run: say so
    from htask.robot.sim_run import run_skill_in_sim

    if scene_name is None:
        from htask.robot.scene_random import random_scene

        scene = random_scene(seed or 0)
    else:
        scene = resolve_scene(scene_name)
    from htask.robot.faults import check_instances, parse_perturb, parse_remove

    faults = [parse_perturb(text) for text in perturb] + [parse_remove(text) for text in remove]
    check_instances(faults, [o.instance for o in scene.objects])
    quiet = as_json and not stderr.is_terminal  # a program reads the JSON; a person reads the spinner
    with narrated_run(chosen, f"{chosen.skill} on {scene.name}") as narrate:
        run = run_skill_in_sim(chosen, forest, scene, robots=robots, seed=seed or 0, gui=gui, record=record,
                               on_event=None if quiet else narrate, faults=faults)
    account = run.run_report.account
    if record is not None and account is not None and account.recording is not None:
        note(f"wrote {run.frames} frames to {record} ({round(account.recording[1], 3):.2f} s at real time, "
             f"{round(account.sim_time_s, 6):.2f} s simulated)")
    elif record is not None:
        note(f"wrote {run.frames} frames to {record}")
    return run.result, run.events


def _sim_table(report: "RunReport") -> None:
    from rich.table import Table

    from htask.cli.output import stdout

    account = report.account
    assert account is not None, "a physics run's events end with the world's account"
    table = Table(title=f"{report.skill} in simulation: "
                        f"{'succeeded' if report.success else 'failed'}, {round(account.sim_time_s, 6):.1f} s "
                        f"simulated in {round(account.wall_time_s, 3):.1f} s, "
                        f"{account.limit_violations} limit violations")
    for column in ("action", "arm", "duration (s)", "success", "placement error (cm)"):
        table.add_column(column)
    for a in report.actions:
        err = a.placement_error_m
        table.add_row(f"PicknPlace {a.obj} ({a.node})", a.arm, f"{round(a.end_s - a.start_s, 6):.2f}",
                      "yes" if a.success else f"no: {a.failure}", "-" if err is None else f"{err * 100:.1f}")
    for a in report.actions:
        if not a.success and a.message:
            stdout.print(f"{a.node} {a.obj}: {a.failure}: {a.message}", markup=False)
    stdout.print(table)
    stdout.print(f"moved objects: {', '.join(account.moved_objects) or 'none'}", markup=False)


def _show(chosen: "SkillTree", report: "RunReport", events: list["Event"], as_json: bool) -> None:
    from htask.cli.output import stdout
    from htask.recipes.report import render_summary
    from htask.recipes.stages import node_rows, render_stages, stages_from_events

    if as_json:
        emit_json(report.to_json())
        return
    rows = node_rows(chosen)
    stages = stages_from_events(events, rows, report.robots)
    stdout.print(f"Skill {chosen.skill}: {chosen.name} - robots {', '.join(report.robots)}", markup=False)
    stdout.print("", markup=False)
    stdout.print(render_stages(stages, rows, report.robots), markup=False)
    stdout.print(render_summary(report), markup=False)


def run(
    skill: str = typer.Argument(..., help="Skill id of a built-in recipe (tea, sandwich, ...) or a recipe file."),
    dry_run: bool = typer.Option(False, "--dry-run", help="Run on the scripted fake robot (no physics)."),
    robots: int = typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2."),
    trace: Path | None = typer.Option(None, "--trace", help="Write every event as JSON lines to this file."),
    fail: list[str] = typer.Option(
        [], "--fail", help="Dry run only: this object instance or node id fails (repeatable), to see fallback."
    ),
    as_json: bool = json_option("Print one JSON document: skill, success, actions, events."),
    scene: str | None = typer.Option(None, "--scene", help="Scene file (or built-in name) to run in PyBullet."),
    seed: int | None = typer.Option(None, "--seed", min=0, max=2**32 - 1, help="Random scene from this seed (without --scene); perception noise seed."),
    gui: bool = typer.Option(False, "--gui", help="Show the PyBullet window."),
    record: Path | None = typer.Option(None, "--record", help="Write an animated GIF of the run (fixed camera)."),
    perturb: list[str] = typer.Option(
        [], "--perturb", help='Physics runs: move an object by DX,DY m at a time, e.g. "Cup:+0.05,0@1.3s" (repeatable).'
    ),
    remove: list[str] = typer.Option(
        [], "--remove", help='Physics runs: take an object out of the world at a time, e.g. "Meat@5s" (repeatable).'
    ),
    recipes: list[Path] | None = recipes_option(),
) -> None:
    """Run a skill's task tree; prints every node's state per stage (the paper's Fig. 5), then a summary."""
    if not dry_run and scene is None and seed is None:
        raise UsageError("physics runs need --scene FILE or --dry-run for now")  # text pinned by test_run_dry_run
    if dry_run and (scene is not None or gui or record is not None or perturb or remove):
        raise UsageError("--scene, --gui, --record, --perturb and --remove are for physics runs, not --dry-run")
    if fail and not dry_run:
        raise UsageError("--fail is for --dry-run only")
    check_display(gui)
    from htask.core.writing import check_output_path

    if trace is not None:
        check_output_path(trace, "--trace")
    if record is not None:
        check_output_path(record, "--record", (".gif",))
    chosen, forest, library = _load_forest(skill, recipes or [])
    _check_failing(forest, fail)
    if scene is not None and library.scene_path(scene) is not None:
        scene = str(library.scene_path(scene))  # a scene of the user's folders, by name
    from htask.recipes.events import write_trace
    from htask.recipes.report import RunReport

    if dry_run:
        result, events = _run_dry(chosen, forest, robots, fail)
    else:
        result, events = _run_sim(chosen, forest, scene, seed, robots, gui, record, as_json, perturb, remove)
    if trace is not None:
        note(f"wrote {write_trace(events, trace)} events to {trace}")
    report = RunReport.from_events(events, keep_events=True)
    _show(chosen, report, events, as_json)
    if report.account is not None and not as_json:
        _sim_table(report)
    if not result.success:
        raise TaskFailed(f"skill {result.skill} failed: {result.reason}")


def register(app: typer.Typer) -> None:
    app.command("run")(run)
