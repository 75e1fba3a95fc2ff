"""The paper's experiment as acceptance tests: ``htask say --policy paper`` end to end, the Baxter in PyBullet DIRECT mode.

``--policy paper`` is Algorithm 1 exactly as published: act on the best
object's skill.  On each of the three table setups the paper's six
statements must make the paper's skill (tea for "I am thirsty", "It is cold
outside", "I need something to drink"; a sandwich for "I am hungry", "I want
to make a sandwich", "I need some food").  For every run: the tree's order
holds, only the chosen skill's objects move, every node on the executed path
ends done, no joint limit is violated; the text and JSON outputs are golden
files (tests/golden/say_e2e/).  (The default, calibrated policy on the same
statements is checked without a robot in tests/test_policy_eval.py: it must
at least offer the paper's skill, never ask.)

Simulation time is kept small: a run is a pure function of (skill, scene,
robots, seed), so each is simulated once per module and every statement that
chooses the same skill on the same scene reuses it.  The robot run is
swapped through :func:`htask.cli.interaction.run_say`'s ``runner`` parameter;
everything else of ``htask say`` runs in full, in-process.
"""

from __future__ import annotations

import contextlib
import io
import json
from typing import Any

import pytest

from htask.agent import assistant
from htask.cli import interaction
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.stages import node_rows, stages_from_events
from htask.recipes.tree import NodeKind, TaskNode

STORE_KIND = "conceptnet"
"""The store the experiment runs on: WordNet 3.0 + ConceptNet, as the paper's semantic memory was.

Its ConceptNet 4 comes from the package index, as on every install.  On WordNet alone the calibrated
policy asks instead of acting for the three feelings ("I am thirsty", "It is
cold outside", "I am hungry"): WordNet ties them to the right skill (see
tests/test_say_none.py), but their lifts (1.5-3.0) are ones that unrelated
remarks reach more than one time in twenty, so the robot asks."""

SCENES = ("table-1", "table-2", "table-3")
STATEMENTS = {"I am thirsty": "tea", "It is cold outside": "tea", "I need something to drink": "tea",
              "I am hungry": "sandwich", "I want to make a sandwich": "sandwich", "I need some food": "sandwich"}
CASES = [(scene, text, skill) for scene in SCENES for text, skill in STATEMENTS.items()]
POLICY = "paper"

DROP_KEYS = {"wall_time_s", "events"}
"""Left out of the JSON golden: wall time is not reproducible; the events are pinned by the text golden's stages."""

RECIPES = load_builtin_recipes()


def slug(scene: str, text: str) -> str:
    return f"{scene}/" + "-".join(text.lower().replace(",", "").split())


def normalise(value: Any) -> Any:
    """Round floats to 3 decimals and drop the nondeterministic keys, so goldens compare on one machine."""
    if isinstance(value, dict):
        return {k: normalise(v) for k, v in value.items() if k not in DROP_KEYS}
    if isinstance(value, list):
        return [normalise(v) for v in value]
    if isinstance(value, float):
        return round(value, 3)
    return value


@pytest.fixture(scope="module")
def sim_cache():
    """Simulate each (skill, scene, robots, seed) once for the whole module: the ``runner`` of run_say."""
    cache: dict[tuple, assistant.Execution] = {}

    def cached(tree, forest, scene, robots, seed, gui, record):  # noqa: ANN001, ANN202
        key = (tree.skill, scene.source, robots, seed)
        if key not in cache:
            cache[key] = assistant.run_in_sim(tree, forest, scene, robots, seed, gui, record)
        return cache[key]

    cached.cache = cache  # type: ignore[attr-defined]
    return cached


def run_say(text: str, scene: str, store: str, runner, as_json: bool,  # noqa: ANN001
            verbose: bool = True) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            interaction.run_say(text, scene=scene, store=store, policy=POLICY, runner=runner, as_json=as_json,
                                verbose=verbose)
        except Exception as exc:  # noqa: BLE001 - reported as the exit status the CLI would give
            code = getattr(exc, "exit_code", 1)
            err.write(f"{exc}\n")
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def location(request) -> str:
    from _store_access import store_location

    return store_location(request, STORE_KIND)


@pytest.fixture(scope="module")
def say(location, sim_cache):
    """``htask say TEXT --scene S --policy paper --verbose`` (text and --json), computed once per case and kept."""
    results: dict[tuple[str, str], tuple[int, str, dict, str]] = {}

    def get(scene: str, text: str) -> tuple[int, str, dict, str]:
        if (scene, text) not in results:
            code, out, err = run_say(text, scene, location, sim_cache, False)
            jcode, jout, jerr = run_say(text, scene, location, sim_cache, True)
            assert code == jcode, err + jerr
            results[(scene, text)] = (code, out, json.loads(jout) if jout.strip() else {}, err + jerr)
        return results[(scene, text)]

    return get


def executed_ok(node: TaskNode, done: dict[str, bool]) -> list[str]:
    """Nodes on the executed path that did not end done (an OR needs exactly one child done)."""
    bad = [] if done.get(node.node_id) else [node.node_id]
    if node.kind is NodeKind.OR:
        chosen = [c for c in node.children if done.get(c.node_id)]
        if len(chosen) != 1:
            bad.append(f"{node.node_id} (OR with {len(chosen)} children done)")
        for c in chosen:
            bad += executed_ok(c, done)
    else:
        for c in node.children:
            bad += executed_ok(c, done)
    return bad


def then_order_violations(node: TaskNode, spans: dict[str, tuple[float, float]]) -> list[str]:
    """THEN children whose actions start before the previous child's actions all ended."""
    out: list[str] = []

    def span(n: TaskNode) -> tuple[float, float] | None:
        found = [spans[leaf.node_id] for leaf in n.leaves() if leaf.node_id in spans]
        return (min(s for s, _ in found), max(e for _, e in found)) if found else None

    if node.kind is NodeKind.THEN:
        previous = None
        for child in node.children:
            here = span(child)
            if here is None:
                continue
            if previous is not None and here[0] < previous[1] - 1e-9:
                out.append(f"{child.node_id} starts at {here[0]} before {previous[1]}")
            previous = here
    for child in node.children:
        out += then_order_violations(child, spans)
    return out


def check_case(say, scene: str, text: str, skill: str) -> tuple[int, str, dict]:
    code, out, doc, err = say(scene, text)
    assert doc["decision"]["policy"] == POLICY
    assert doc.get("skill") == skill, f"{text!r} on {scene}: chose {doc.get('skill')!r} ({doc.get('decision')})\n{err}"
    assert code == 0, err
    return code, out, doc


@pytest.mark.slow
@pytest.mark.parametrize("scene,text,skill", CASES, ids=[slug(s, t) for s, t, _ in CASES])
def test_statement_makes_the_paper_skill(say, golden, scene: str, text: str, skill: str) -> None:
    _, out, doc = check_case(say, scene, text, skill)
    tree = RECIPES[skill]
    feelings = [tree.replies["accept_feeling"].format(feeling=w.lower()) for w in text.split()]
    assert doc["reply"] in [tree.replies["accept"], *feelings]
    assert doc["outcome_reply"] == tree.replies["done"]
    execution = doc["execution"]
    assert execution["skill"] == skill and execution["success"] is True
    assert execution["limit_violations"] == 0
    # the text shows every part the issue lists
    for part in ("Content words:", "Similarity (", "Chosen object:", f"Robot: {doc['reply']}", "Stage 0",
                 "Summary:", f"Robot: {tree.replies['done']}"):
        assert part in out, part
    golden(f"say_e2e/{slug(scene, text)}.txt", out, measured=True)
    golden(f"say_e2e/{slug(scene, text)}.json", json.dumps(normalise(doc), indent=2, ensure_ascii=False) + "\n",
           measured=True)


@pytest.mark.slow
@pytest.mark.parametrize("scene,text,skill", CASES, ids=[slug(s, t) for s, t, _ in CASES])
def test_default_text_is_compact(say, location, sim_cache, golden, scene: str, text: str, skill: str) -> None:
    """Without --verbose: the same turn in a few lines of at most 80 columns, the replies and the outcome kept."""
    _, verbose_out, doc = check_case(say, scene, text, skill)
    code, out, err = run_say(text, scene, location, sim_cache, False, verbose=False)
    assert code == 0, err
    lines = out.splitlines()
    assert max(len(line) for line in lines) <= interaction.COLUMNS, out
    assert len(lines) < len(verbose_out.splitlines()) / 2
    for part in (f"Heard: {text}", f"Decision: act - skill {skill}", f"Robot: {doc['reply']}",
                 f"Robot: {doc['outcome_reply']}", "Summary:"):
        assert part in out, part
    assert "Stage 0" not in out and "Similarity (" not in out  # the tables are --verbose's
    for action in doc["execution"]["actions"]:
        assert f"PicknPlace {action['object']}" in out
    golden(f"say_e2e/{slug(scene, text)}.compact.txt", out, measured=True)


@pytest.mark.slow
@pytest.mark.parametrize("scene,text,skill", CASES, ids=[slug(s, t) for s, t, _ in CASES])
def test_tree_order_objects_and_done(say, sim_cache, scene: str, text: str, skill: str) -> None:
    check_case(say, scene, text, skill)
    tree = RECIPES[skill]
    run = next(ex for (sk, source, _, _), ex in sim_cache.cache.items()
               if sk == skill and source.endswith(f"{scene}.yaml"))
    report = run.to_json()
    spans = {a["node"]: (a["start"], a["end"]) for a in report["actions"] if a["success"]}
    assert then_order_violations(tree.root, spans) == []
    # only this skill's objects move, and every object it placed (not poured) did move
    instances = {leaf.action.obj for leaf in tree.root.leaves()}
    moved = set(report["moved_objects"])
    assert moved <= instances, f"moved objects outside the {skill} skill: {sorted(moved - instances)}"
    placed = {a["object"] for a in report["actions"] if a["success"]
              and tree.node(a["node"]).action.variant == "place"}
    assert placed <= moved
    # every node of the executed path ends done (the paper's Fig. 5, last stage)
    stages = stages_from_events(run.events, node_rows(tree), run.robots)
    last = stages[-1]
    done = {key: last.views[(key, run.robots[0])].done for key, _ in last.views}
    assert executed_ok(tree.root, done) == []
    assert last.status.get("skill") == "succeeded"


@pytest.mark.parametrize("options", [["--robot", "none", "--gui"], ["--robot", "none", "--record", "x.gif"],
                                     ["--robot", "r2d2"], ["--robots", "3"]])
def test_robot_options_are_checked_before_any_work(cli, options: list[str]) -> None:
    result = cli("say", "I am thirsty", *options, "--store", "/nonexistent/never-built")
    assert result.code == 2, result.stderr
