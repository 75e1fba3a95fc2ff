"""``htask run SKILL``: run a skill's task tree by activation spreading.

Two back ends sit side by side here, each a function returning the executor's
result and events: :func:`_run_dry` (the scripted fake robot, ``--dry-run``)
and, later, the PyBullet Baxter (``--scene FILE``).  Everything after the run -
stage display, summary, ``--json`` document, ``--trace`` file - is shared and
built by library code (:mod:`htask.recipes.stages`, :mod:`htask.recipes.report`).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from htask.cli.output import emit_json, note
from htask.core.errors import TaskFailed, UsageError

if TYPE_CHECKING:
    from htask.recipes.events import Event
    from htask.recipes.spreading import RunResult
    from htask.recipes.tree import SkillTree


def _load_forest(skill: str) -> tuple["SkillTree", list["SkillTree"]]:
    """The chosen skill and every skill the SkillNode sits over (built-ins plus a recipe file)."""
    from htask.recipes.loader import find_recipe, load_builtin_recipes

    chosen = find_recipe(skill)
    forest = dict(load_builtin_recipes())
    forest[chosen.skill] = chosen
    return chosen, list(forest.values())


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


# The PyBullet back end goes here: a `_run_sim(chosen, forest, scene, seed, gui, record)`
# returning (RunResult, events) like _run_dry, selected in `run` below by --scene.


def _show(chosen: "SkillTree", result: "RunResult", events: list["Event"], as_json: bool) -> None:
    from htask.cli.output import stdout
    from htask.recipes.report import build_run_report, render_summary
    from htask.recipes.stages import node_rows, render_stages, stages_from_events

    report = build_run_report(result, events)
    if as_json:
        emit_json(report)
        return
    rows = node_rows(chosen)
    stages = stages_from_events(events, rows, result.robots)
    stdout.print(f"Skill {chosen.skill}: {chosen.name} - robots {', '.join(result.robots)}", markup=False)
    stdout.print("", markup=False)
    stdout.print(render_stages(stages, rows, result.robots), markup=False)
    stdout.print(render_summary(report), markup=False)


def run(
    skill: str = typer.Argument(..., help="Skill id of a built-in recipe (tea, sandwich, ...) or a recipe file."),
    dry_run: bool = typer.Option(False, "--dry-run", help="Run on the scripted fake robot (no physics)."),
    robots: int = typer.Option(2, "--robots", min=1, max=2, help="How many robots (Baxter's arms): 1 or 2."),
    trace: Path | None = typer.Option(None, "--trace", help="Write every event as JSON lines to this file."),
    fail: list[str] = typer.Option(
        [], "--fail", help="Dry run only: this object instance or node id fails (repeatable), to see fallback."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document: skill, success, actions, events."),
) -> None:
    """Run a skill's task tree; prints every node's state per stage (the paper's Fig. 5), then a summary."""
    if not dry_run:
        raise UsageError("physics runs need --scene FILE or --dry-run for now")
    chosen, forest = _load_forest(skill)
    result, events = _run_dry(chosen, forest, robots, fail)
    if trace is not None:
        from htask.recipes.events import write_trace

        count = write_trace(events, trace)
        note(f"wrote {count} events to {trace}")
    _show(chosen, result, events, as_json)
    if not result.success:
        raise TaskFailed(f"skill {result.skill} failed: {result.reason}")


def register(app: typer.Typer) -> None:
    app.command("run")(run)
