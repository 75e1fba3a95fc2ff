"""Property-based checks: random THEN/AND/OR trees (depth <= 4), random fake-robot outcomes.

Whatever the tree and outcomes, a run must end, respect THEN order, complete
every child of a done AND and exactly one child of a done OR, never run a node
twice or on two robots, and succeed exactly when the tree's logic says the
scripted outcomes allow it (OR falls back until an alternative works).
"""

from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from _tree_shapes import tree_shapes

from htask.recipes.events import CLAIMED, DONE
from htask.recipes.spreading import Executor
from htask.recipes.synthetic import tree_from_spec
from htask.recipes.tree import NodeKind, TaskNode
from htask.robot.fake import FakeTeam, Scripted

shapes = tree_shapes(max_children=3, max_leaves=24)


def depth(shape) -> int:
    return 0 if shape == "leaf" else 1 + max(depth(c) for c in shape[1])


def to_spec(shape, counter):
    if shape == "leaf":
        counter[0] += 1
        return f"O{counter[0] - 1}"
    kind, children = shape
    return (kind, *(to_spec(c, counter) for c in children))


outcomes = st.builds(
    Scripted,
    success=st.sampled_from([True, True, True, False]),
    duration_s=st.integers(min_value=1, max_value=4).map(float),
    feasible_for=st.sampled_from([None, None, None, ("left",), ("right",), ()]),
)


def oracle(node: TaskNode, script: dict[str, Scripted], robots: tuple[str, ...]) -> bool:
    """What the tree's logic says, from the scripted outcome of each leaf alone."""
    if node.is_leaf:
        entry = script[node.action.obj]
        feasible = entry.feasible_for is None or any(r in entry.feasible_for for r in robots)
        return feasible and entry.success
    results = [oracle(c, script, robots) for c in node.children]
    return any(results) if node.kind is NodeKind.OR else all(results)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(shape=shapes.filter(lambda s: s != "leaf" and depth(s) <= 4), robots=st.integers(1, 3), data=st.data())
def test_invariants_hold_on_random_trees_and_outcomes(shape, robots, data):
    tree = tree_from_spec(to_spec(shape, [0]))
    leaves = tree.root.leaves()
    script = {leaf.action.obj: data.draw(outcomes, label=leaf.action.obj) for leaf in leaves}
    team = FakeTeam(robots, script=script)
    executor = Executor(tree, team)
    events = list(executor.events())
    result = executor.result

    # It ends, within its bound.
    assert result is not None and result.ticks <= executor.max_ticks

    # A node runs at most once, on the robot that claimed it, never on two robots.
    started = Counter(action.node_id for _, action, _ in team.started)
    assert all(n == 1 for n in started.values())
    claims = {e.node: e.new for e in events if e.field == CLAIMED}
    assert len(claims) == sum(1 for e in events if e.field == CLAIMED)
    assert {a.node_id: r for r, a, _ in team.started} == claims
    for robot in team.robots:
        mine = sorted((f.start_s, f.end_s) for f in team.history if f.robot == robot)
        assert all(b[0] >= a[1] for a, b in zip(mine, mine[1:]))

    done_at: dict[str, float] = {}
    for e in events:
        if e.field == DONE and e.new:
            done_at.setdefault(e.node, e.time)
    start_of = {a.node_id: t for _, a, t in team.started}

    for node in tree.root.walk():
        kids = node.children
        if node.kind is NodeKind.THEN:
            # No step starts before the step before it is done.
            for prev, nxt in zip(kids, kids[1:]):
                starts = [start_of[l.node_id] for l in nxt.leaves() if l.node_id in start_of]
                if starts:
                    assert prev.node_id in done_at and min(starts) >= done_at[prev.node_id]
        if node.node_id in done_at and node.kind is NodeKind.AND:
            assert all(c.node_id in done_at for c in kids)
        if node.kind is NodeKind.OR:
            assert sum(c.node_id in done_at for c in kids) <= 1
            if node.node_id in done_at:
                assert sum(c.node_id in done_at for c in kids) == 1

    # Success exactly when the logic of the tree allows it: fallback is complete.
    assert result.success == oracle(tree.root, script, team.robots)
    assert result.success == ("0" in done_at)
