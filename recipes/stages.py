"""The paper's Fig. 5 as text: every node's state, per robot, stage by stage.

A pure function of the executor's events (and the tree, for names and layout):
replaying the events rebuilds each robot's copy of each node after every tick.
A *stage* is a tick in which something happened - an action started or ended,
an OR chose, a leaf turned out infeasible - so the display shows the moments
the paper's figure shows and nothing in between.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Sequence

from htask.core.failures import INFEASIBLE_KIND
from htask.recipes.events import (
    ACTIVE,
    CLAIMED,
    COMMITTED,
    DONE,
    FAILED,
    LEVEL,
    PENDING,
    POTENTIAL,
    RUN,
    SKILL_NODE,
    STATUS,
    Event,
)
from htask.recipes.tree import SkillTree

TEAM_FIELDS = (CLAIMED, STATUS, COMMITTED, RUN)


@dataclass(frozen=True)
class NodeRow:
    key: str
    label: str
    depth: int


def node_rows(tree: SkillTree) -> list[NodeRow]:
    """The SkillNode, then the skill's nodes depth first, as the table lists them."""
    rows = [NodeRow(SKILL_NODE, f"SkillNode ({tree.skill})", 0)]
    stack = [(tree.root, 1)]
    while stack:
        node, depth = stack.pop()
        rows.append(NodeRow(node.node_id, node.label, depth))
        stack.extend((child, depth + 1) for child in reversed(node.children))
    return rows


@dataclass
class NodeView:
    """One robot's copy of one node, as displayed."""

    level: float = 0.0
    potential: float = 0.0
    active: bool = False
    done: bool = False
    failed: bool = False


@dataclass
class Stage:
    index: int
    tick: int
    time: float
    notes: list[str]
    views: dict[tuple[str, str], NodeView]
    status: dict[str, str] = field(default_factory=dict)


def stages_from_events(events: Iterable[Event], rows: Sequence[NodeRow], robots: Sequence[str]) -> list[Stage]:
    """Replay ``events`` and snapshot the state after every tick in which something happened."""
    labels = {row.key: row.label for row in rows}
    views = {(row.key, robot): NodeView() for row in rows for robot in robots}
    status: dict[str, str] = {row.key: "" for row in rows}
    stages: list[Stage] = []
    notes: list[str] = []
    tick: int | None = None
    time = 0.0

    def snapshot() -> None:
        if tick is not None and notes:
            stages.append(
                Stage(
                    len(stages),
                    tick,
                    time,
                    list(notes),
                    {k: NodeView(**vars(v)) for k, v in views.items()},
                    dict(status),
                )
            )
        notes.clear()

    for event in events:
        if event.tick != tick:
            snapshot()
            tick = event.tick
        time = max(time, event.time)
        if event.field in TEAM_FIELDS:
            note = _note(event, labels)
            if note:
                notes.append(note)
            _team_status(event, status)
            continue
        view = views.get((event.node, event.robot or ""))
        if view is None:
            continue
        if event.field == LEVEL:
            view.level = float(event.new or 0.0)
        elif event.field == POTENTIAL:
            view.potential = float(event.new or 0.0)
        elif event.field == ACTIVE:
            view.active = bool(event.new)
        elif event.field == DONE:
            view.done = bool(event.new)
        elif event.field == FAILED:
            view.failed = bool(event.new)
    snapshot()
    return stages


def _note(event: Event, labels: dict[str, str]) -> str:
    label = labels.get(event.node, event.node)
    who = event.robot or "team"
    if event.field == STATUS:
        if event.new == "running":
            return f"{who} starts {label} ({event.node}) at {event.time:.1f} s"
        if event.new == "succeeded":
            return f"{who} finished {label} ({event.node}) at {event.time:.1f} s"
        if event.reason == INFEASIBLE_KIND:
            return f"no robot can do {label} ({event.node}): infeasible"
        return f"{who} failed {label} ({event.node}) at {event.time:.1f} s: {event.reason}"
    if event.field == COMMITTED:
        if event.new is None:
            return f"OR {event.node} falls back from {event.old}"
        return f"OR {event.node} chooses {event.new} ({labels.get(str(event.new), event.new)})"
    if event.field == RUN:
        if event.new == "running":
            return "the SkillNode activates the skill"
        tail = f": {event.reason}" if event.reason else ""
        return f"skill {event.new}{tail}"
    return ""  # CLAIMED is shown by the start it comes with


def _team_status(event: Event, status: dict[str, str]) -> None:
    if event.field == STATUS:
        if event.new == PENDING:
            status[event.node] = ""
        elif event.reason == INFEASIBLE_KIND:
            status[event.node] = INFEASIBLE_KIND
        else:
            status[event.node] = f"{event.new} {event.robot}" if event.robot else str(event.new)
    elif event.field == COMMITTED:
        status[event.node] = f"chose {event.new}" if event.new is not None else "fell back"
    elif event.field == RUN:
        status[event.node] = str(event.new)


def _cell(view: NodeView) -> str:
    done = "fail" if view.failed else ("yes" if view.done else "no")
    return f"{view.level:>5.2f} {view.potential:>6.3f} {'yes' if view.active else 'no':<4}{done:<4}"


def render_stages(stages: Sequence[Stage], rows: Sequence[NodeRow], robots: Sequence[str]) -> str:
    """Fixed-width text (no terminal-dependent layout), so golden files stay stable."""
    key_w = max(len("node"), *(len(r.key) for r in rows))
    task_w = max(len("task"), *(2 * r.depth + len(r.label) for r in rows))
    status_w = max(len("status"), *(len(s) for st in stages for s in st.status.values()), 1)
    cell_w = len(_cell(NodeView()))
    head1 = f"  {'':<{key_w}}  {'':<{task_w}}  {'':<{status_w}}" + "".join(
        f" | {r:<{cell_w}}" for r in robots
    )
    head2 = f"  {'node':<{key_w}}  {'task':<{task_w}}  {'status':<{status_w}}" + "".join(
        f" | {'level':>5} {'pot':>6} {'act':<4}{'done':<4}" for _ in robots
    )
    lines: list[str] = []
    for stage in stages:
        lines.append(f"Stage {stage.index}  (tick {stage.tick}, t = {stage.time:.1f} s)")
        lines.extend(f"  - {note}" for note in stage.notes)
        lines.append(head1.rstrip())
        lines.append(head2.rstrip())
        for row in rows:
            task = "  " * row.depth + row.label
            cells = "".join(f" | {_cell(stage.views[(row.key, r)])}" for r in robots)
            lines.append(f"  {row.key:<{key_w}}  {task:<{task_w}}  {stage.status.get(row.key, ''):<{status_w}}{cells}".rstrip())
        lines.append("")
    return "\n".join(lines)
