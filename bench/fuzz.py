"""Fuzz htask's readers and commands: a clean error or a valid result, never an unexpected exception.

``python -m bench.fuzz --minutes N [--store DIR] [--seed S]`` runs every
target for about N minutes in all and prints, per target, how many cases ran,
how many were accepted or cleanly refused, and any failure (with the input
that caused it, shrunk by hypothesis).  ``tests/test_fuzz.py`` runs the same
targets with a small, fixed number of cases per target in the test suite.

Targets (issue 15, item 6):

* ``recipe_bytes`` / ``scene_bytes``: random and adversarial bytes (mutations of
  the built-in files plus hostile fragments: NUL, invalid UTF-8, BOMs, tags,
  aliases, deep brackets, huge numbers, surrogate escapes) through the recipe
  and scene readers, and a dry run of any recipe that comes out valid;
* ``recipe_tree``: random recipe documents through validate, compile and a dry
  run on the fake robot with random failures;
* ``scene_doc``: random scene documents through the scene checker;
* ``analyze_text``: any text (lone surrogates included) through lingual perception;
* ``say`` / ``score`` / ``chat``: the commands in-process (``say --robot none
  --json``, ``score --json``, ``chat --json`` fed random bytes), which need a store.

A case passes when the code returns a result or raises htask's own error
(:class:`~htask.core.errors.HtaskError`) with one-line diagnostics, and, for
commands, exits 0 or 1 with no traceback and, with ``--json``, prints valid
strict UTF-8 JSON.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.errors import HypothesisException

HOSTILE = [
    b"\x00", b"\xff", b"\xfe\xff", b"\xef\xbb\xbf", b"\xed\xa0\x80", b"\x1b[31m", b"\r", b"\t", b"\x85",
    b"&a ", b"*a", b"!!float abc", b"!!int abc", b"!!binary aGk=", b"!!python/object:os.system x",
    b"!!timestamp ", b"2001-13-45", b"1" + b"0" * 400, b"9" * 5000, b".inf", b".nan", b"-.inf", b"0x" + b"f" * 40,
    b"[" * 200, b"{a: " * 150, b"]", b"}", b"- ", b": ", b"? ", b"\n  ", b"\"\\ud800\"", b"\"\\0\"",
    b"'", b"\"", b"#", b"---\n", b"...\n", b"%YAML 1.1\n", b"<<: ", b"~", b"null", b"true", b"\xc3\x28",
]

CATEGORIES = ["cup", "tea", "sugar", "bread", "meat", "lettuce", "cheese", "teapot", "x", ""]
PLACES = ["serving_area", "plate", "nowhere"]
SHAPES = ["box", "cylinder", "sphere", "cone", 3]


def _builtin(kind: str) -> list[bytes]:
    from htask.recipes.loader import builtin_recipe_paths
    from htask.recipes.scene import builtin_scene_names, builtin_scene_path

    if kind == "recipe":
        return [p.read_bytes() for p in builtin_recipe_paths()]
    return [builtin_scene_path(n).read_bytes() for n in builtin_scene_names()]


def mutated(seeds: list[bytes]) -> st.SearchStrategy[bytes]:
    """A built-in file with a few random edits: inserted hostile or random bytes, cuts, flips, repeats."""
    edit = st.one_of(
        st.tuples(st.just("insert"), st.floats(0, 1), st.sampled_from(HOSTILE)),
        st.tuples(st.just("insert"), st.floats(0, 1), st.binary(min_size=1, max_size=8)),
        st.tuples(st.just("cut"), st.floats(0, 1), st.integers(1, 200)),
        st.tuples(st.just("flip"), st.floats(0, 1), st.integers(0, 255)),
        st.tuples(st.just("repeat"), st.floats(0, 1), st.integers(1, 50)),
        st.tuples(st.just("truncate"), st.floats(0, 1), st.just(0)),
    )

    def apply(seed: bytes, edits: list[tuple[str, float, Any]]) -> bytes:
        data = bytearray(seed)
        for op, where, arg in edits:
            at = int(where * len(data))
            if op == "insert":
                data[at:at] = arg
            elif op == "cut":
                del data[at:at + arg]
            elif op == "flip" and data:
                data[min(at, len(data) - 1)] = arg
            elif op == "repeat":
                data[at:at] = bytes(data[at:at + 20]) * arg
            elif op == "truncate":
                del data[at:]
        return bytes(data)

    return st.builds(apply, st.sampled_from(seeds), st.lists(edit, min_size=1, max_size=6))


def any_bytes(seeds: list[bytes]) -> st.SearchStrategy[bytes]:
    return st.one_of(mutated(seeds), st.binary(max_size=2000),
                     st.lists(st.sampled_from(HOSTILE), max_size=40).map(b"".join))


# Any code point, lone surrogates (how Python carries undecodable argv/stdin bytes) and controls included.
ANY_CHAR = st.one_of(st.characters(), st.integers(0xD800, 0xDFFF).map(chr), st.integers(0, 0x1F).map(chr),
                     st.sampled_from(["\ufeff", "\u202e", "\u0085", "\u2028", "\ufffd"]))
ANY_TEXT = st.one_of(st.text(ANY_CHAR, max_size=300), st.text(ANY_CHAR, min_size=900, max_size=1100),
                     st.lists(st.sampled_from(["I", "am", "thirsty", "hungry", "tea", "cold", ",", "."]),
                              max_size=12).map(" ".join))
WORDISH = st.text(ANY_CHAR, min_size=0, max_size=30)


# --------------------------------------------------------------------------- checks shared by targets


class Failure(AssertionError):
    """A case that broke a rule: an unexpected exception, a traceback, a bad exit code or bad JSON."""


def _check_diagnostics(lines: list[str], path: str) -> None:
    for line in lines:
        if "\n" in line or not line.startswith(path + ":"):
            raise Failure(f"diagnostic is not one path:line:col line: {line!r}")
        line.encode("utf-8")


def _refused(exc: BaseException, path: str | None = None) -> str:
    from htask.core.errors import HtaskError, InvalidInput

    if not isinstance(exc, HtaskError):
        raise Failure(f"unexpected {type(exc).__name__}: {exc}") from exc
    if path is not None and isinstance(exc, InvalidInput):
        _check_diagnostics(exc.diagnostics, path)
    return "refused"


_WORK: tempfile.TemporaryDirectory[str] | None = None
"""Where the targets write their inputs: made on first use and removed when the process exits (its
finaliser), so no run - the test suite's workers included - leaves a folder behind."""


def work_folder() -> Path:
    """The process's folder for the targets' inputs (see :data:`_WORK`)."""
    global _WORK
    if _WORK is None:
        _WORK = tempfile.TemporaryDirectory(prefix="htask-fuzz-")
    return Path(_WORK.name)


def _file(data: bytes, name: str) -> Path:
    path = work_folder() / name
    path.write_bytes(data)
    return path


def _dry_run(tree: Any, failing: list[str] | None = None) -> None:
    from htask.recipes.loader import load_builtin_recipes
    from htask.recipes.spreading import Executor
    from htask.robot.fake import FakeTeam, Scripted

    forest = dict(load_builtin_recipes())
    forest[tree.skill] = tree
    team = FakeTeam(2, script={name: Scripted(success=False) for name in failing or []})
    result = Executor(list(forest.values()), team, skill=tree.skill).run(lambda event: None)
    if not isinstance(result.success, bool):
        raise Failure("a dry run returned no success flag")


# --------------------------------------------------------------------------- file targets


def recipe_bytes(data: bytes) -> str:
    from htask.recipes.loader import read_recipe

    path = _file(data, "recipe.yaml")
    try:
        tree, problems = read_recipe(path)
    except Exception as exc:  # noqa: BLE001 - the point of fuzzing
        return _refused(exc, str(path))
    _check_diagnostics([str(p) for p in problems], str(path))
    if tree is None:
        return "refused"
    _dry_run(tree)
    return "ok"


def scene_bytes(data: bytes) -> str:
    from htask.recipes.scene import load_scene

    path = _file(data, "scene.yaml")
    try:
        load_scene(path)
    except Exception as exc:  # noqa: BLE001
        return _refused(exc, str(path))
    return "ok"


CATALOG = [("cup", "Cup"), ("tea", "Tea"), ("sugar", "Sugar"), ("bread", "Bread1"), ("bread", "Bread2"),
           ("meat", "Meat"), ("lettuce", "Lettuce"), ("teapot", "Pot")]
SPOILERS = [None, "", 0, -1, 1.5, [], {}, "X", "then", "\ud800", "Cup", "serving_area", "1" * 30]


@st.composite
def recipe_document(draw: st.DrawFn) -> dict[str, Any]:
    """A recipe that is usually valid (declared objects, leaves that use them), then sometimes spoilt."""
    chosen = draw(st.lists(st.sampled_from(CATALOG), min_size=1, max_size=6, unique=True))
    names = [name for _, name in chosen]
    by_category: dict[str, list[str]] = {}
    for category, name in chosen:
        by_category.setdefault(category, []).append(name)

    def leaf() -> st.SearchStrategy[dict[str, Any]]:
        def make(obj: str, to: str, pour: bool) -> dict[str, Any]:
            action: dict[str, Any] = {"object": obj, "to": to}
            if pour and to in names and to != obj:
                action["variant"] = "pour"
            return {"pick_and_place": action}
        return st.builds(make, st.sampled_from(names), st.sampled_from(names + PLACES[:2]), st.booleans())

    task = draw(st.recursive(
        leaf(),
        lambda inner: st.builds(lambda kind, kids: {kind: kids}, st.sampled_from(["then", "and", "or"]),
                                st.lists(inner, min_size=2, max_size=4)),
        max_leaves=10,
    ))
    document: dict[str, Any] = {
        "htask_format": 1,
        "skill": draw(st.sampled_from(["fuzzed", "fuzz_two", "tea"])),
        "name": "A fuzzed skill",
        "objects": [{"category": c, "instances": n} for c, n in by_category.items()],
        "replies": {"accept": "OK.", "accept_feeling": "You sound {feeling}. OK.", "done": "Done.", "failed": "Sorry."},
        "task": task,
    }
    for _ in range(draw(st.integers(0, 2))):  # spoil a value here and there
        key = draw(st.sampled_from(sorted(document)))
        document[key] = draw(st.one_of(st.sampled_from(SPOILERS), WORDISH))
    return document


def recipe_tree(document: dict[str, Any], failing: list[str]) -> str:
    import yaml

    from htask.recipes.loader import read_recipe

    text = yaml.safe_dump(document, allow_unicode=True, sort_keys=False)
    path = _file(text.encode("utf-8", "surrogatepass"), "tree.yaml")
    try:
        tree, problems = read_recipe(path)
    except Exception as exc:  # noqa: BLE001
        return _refused(exc, str(path))
    _check_diagnostics([str(p) for p in problems], str(path))
    if tree is None:
        return "refused"
    _dry_run(tree, failing)
    return "ok"


NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30),
                   st.floats(-2, 2), st.sampled_from([0, 0.0, -0.0, 1e-300, 1e300, True, "1", None]))
SIZES = {"box": 3, "cylinder": 2, "sphere": 1}


@st.composite
def scene_document(draw: st.DrawFn) -> dict[str, Any]:
    """A scene that is usually valid (objects on a grid on the table), then sometimes spoilt."""
    count = draw(st.integers(1, 15))
    cells = draw(st.lists(st.integers(0, 99), min_size=count, max_size=count, unique=True))
    objects = []
    for index, cell in enumerate(cells):
        shape = draw(st.sampled_from(sorted(SIZES)))
        objects.append({
            "instance": f"Thing{index}",
            "category": draw(st.sampled_from(CATEGORIES[:-2])),
            "tag": index + 1,
            "pose": {"position": [0.5 + 0.06 * (cell % 10), -0.5 + 0.1 * (cell // 10)],
                     "yaw_deg": draw(st.floats(-360, 360))},
            "shape": shape,
            "size": [draw(st.floats(0.005, 0.02)) for _ in range(SIZES[shape])],
            "mass_kg": draw(st.floats(0.01, 2.0)),
        })
    document: dict[str, Any] = {
        "htask_scene": 1, "name": "fuzzed",
        "table": {"top_height_m": 0.775, "center": [0.8, 0.0], "size": [0.7, 1.2]},
        "places": {"serving_area": [0.62, 0.1]},
        "objects": objects,
    }
    for _ in range(draw(st.integers(0, 3))):  # spoil a field of one object, or a top-level value
        if draw(st.booleans()):
            target = objects[draw(st.integers(0, len(objects) - 1))]
            key = draw(st.sampled_from(["instance", "category", "tag", "pose", "shape", "size", "mass_kg", "colour"]))
        else:
            target = document
            key = draw(st.sampled_from(["htask_scene", "name", "table", "places", "objects"]))
        target[key] = draw(st.one_of(NUMBER, st.sampled_from(SPOILERS), WORDISH,
                                     st.lists(NUMBER, min_size=1, max_size=3)))
    return document


def scene_doc(document: dict[str, Any]) -> str:
    import yaml

    text = yaml.safe_dump(document, allow_unicode=True, sort_keys=False)
    return scene_bytes(text.encode("utf-8", "surrogatepass"))


def analyze_text(text: str) -> str:
    from htask.core.reading import clean_text
    from htask.ontology.analysis import analyze

    try:
        result = analyze(text)
    except Exception as exc:  # noqa: BLE001
        return _refused(exc)
    with contextlib.redirect_stderr(io.StringIO()):
        # The analysis must be a strict JSON document once the output layer's cleaning is applied.
        clean_text(json.dumps(result.to_json(), ensure_ascii=False, allow_nan=False))[0].encode("utf-8")
    return "ok"


# --------------------------------------------------------------------------- command targets (need a store)


def _program() -> Callable[[list[str]], int]:
    """The installed ``htask`` program, in-process, through its console-script entry point.

    ``bench`` never imports ``cli`` (tests/test_layers.py): the fuzz drives the
    command line as a user does, by the program's public entry point.
    """
    from importlib.metadata import entry_points

    (entry,) = entry_points(group="console_scripts", name="htask")
    main = entry.load()

    def run(argv: list[str]) -> int:
        try:
            return main(argv)
        except SystemExit as stop:
            return stop.code if isinstance(stop.code, int) else int(stop.code is not None)

    return run


def _cli(argv: list[str], stdin: bytes | None = None, json_lines: bool = False) -> str:
    run = _program()
    out, err = io.StringIO(), io.StringIO()
    old_stdin = sys.stdin
    if stdin is not None:
        sys.stdin = io.TextIOWrapper(io.BytesIO(stdin), encoding="utf-8")
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = run(argv)
    except BaseException as exc:  # noqa: BLE001
        raise Failure(f"htask {argv!r} raised {type(exc).__name__}: {exc}") from exc
    finally:
        sys.stdin = old_stdin
    if "Traceback" in err.getvalue():
        raise Failure(f"htask {argv!r} printed a traceback")
    if code not in (0, 1):
        raise Failure(f"htask {argv!r} exited {code}: {err.getvalue()[-300:]}")
    if code == 0 and "--json" in argv:
        text = out.getvalue()
        text.encode("utf-8")  # strict: no lone surrogates
        documents = text.splitlines() if json_lines else [text]
        for document in documents:
            json.loads(document)
    return "ok" if code == 0 else "refused"


STORE: dict[str, str] = {}


def say(text: str) -> str:
    return _cli(["say", "--robot", "none", "--json", "--store", STORE["location"], "--", text])


def score(words: str, items: str) -> str:
    return _cli(["score", "--json", "--store", STORE["location"], "--words", words, "--items", items])


def chat(lines: list[bytes]) -> str:
    return _cli(["chat", "--robot", "none", "--json", "--store", STORE["location"]],
                stdin=b"\n".join(lines) + b"\n", json_lines=True)


CSV_WORDS = st.lists(st.one_of(st.sampled_from(["tea", "cup", "hungry", "bread"]), WORDISH), min_size=0, max_size=5).map(",".join)
LINES = st.lists(st.one_of(st.sampled_from([b"I am thirsty", b"tea, please", b"yes", b"no", b"bye", b"\x01\x02"]),
                           st.binary(max_size=80), st.sampled_from(HOSTILE)), max_size=6)


@dataclass
class Target:
    name: str
    check: Callable[..., str]
    strategies: tuple[st.SearchStrategy[Any], ...]
    needs_store: bool = False
    counts: dict[str, int] = field(default_factory=lambda: {"cases": 0, "ok": 0, "refused": 0})


def targets() -> list[Target]:
    recipes, scenes = _builtin("recipe"), _builtin("scene")
    return [
        Target("recipe_bytes", recipe_bytes, (any_bytes(recipes),)),
        Target("scene_bytes", scene_bytes, (any_bytes(scenes),)),
        Target("recipe_tree", recipe_tree, (recipe_document(),
                                            st.lists(st.sampled_from([n for _, n in CATALOG] + ["0.0", "0.1"]), max_size=3))),
        Target("scene_doc", scene_doc, (scene_document(),)),
        Target("analyze_text", analyze_text, (ANY_TEXT,)),
        Target("say", say, (ANY_TEXT,), needs_store=True),
        Target("score", score, (CSV_WORDS, CSV_WORDS), needs_store=True),
        Target("chat", chat, (LINES,), needs_store=True),
    ]


def property_of(target: Target, examples: int, seed: int | None = None) -> Callable[[], None]:
    """A hypothesis test running ``target`` on ``examples`` cases, counting them in ``target.counts``."""

    def case(values: tuple[Any, ...]) -> None:
        outcome = target.check(*values)
        target.counts["cases"] += 1
        target.counts[outcome] += 1

    test = settings(max_examples=examples, deadline=None, database=None, derandomize=False,
                    suppress_health_check=list(HealthCheck))(given(st.tuples(*target.strategies))(case))
    if seed is not None:
        from hypothesis import seed as with_seed

        test = with_seed(seed)(test)
    return test


PER_ROUND = {"recipe_bytes": 200, "scene_bytes": 200, "recipe_tree": 60, "scene_doc": 40, "chat": 15}
"""Cases per target in each round of ``main`` (cheap targets get more; the rest 25)."""


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.fuzz", description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=1.0, help="Total time to fuzz for (default 1).")
    parser.add_argument("--store", default=None, help="Store for say/score/chat (default: $HTASK_STORE or the cache).")
    parser.add_argument("--seed", type=int, default=None, help="Hypothesis seed, to repeat a run.")
    parser.add_argument("--only", nargs="*", default=None, help="Run only these targets.")
    args = parser.parse_args(argv)
    from htask.ontology.store import open_memory, resolve

    chosen = [t for t in targets() if args.only is None or t.name in args.only]
    if any(t.needs_store for t in chosen):
        location = resolve(args.store)
        open_memory(args.store, notify=lambda m: print(m, file=sys.stderr))  # built once, before the clock starts
        STORE["location"] = str(location)
    budget = args.minutes * 60.0
    started = time.monotonic()
    failures: list[str] = []
    rounds = 0
    while time.monotonic() - started < budget:
        rounds += 1
        for target in chosen:
            left = budget - (time.monotonic() - started)
            if left <= 0:
                break
            try:
                property_of(target, PER_ROUND.get(target.name, 25), None if args.seed is None else args.seed + rounds)()
            except (Failure, HypothesisException, Exception) as exc:  # noqa: BLE001 - reported, then go on
                failures.append(f"{target.name}: {type(exc).__name__}: {str(exc)[:2000]}")
    elapsed = time.monotonic() - started
    total = sum(t.counts["cases"] for t in chosen)
    print(f"fuzzed {total} cases in {elapsed:.0f} s ({len(failures)} failure(s))")
    print(f"{'target':<14}{'cases':>8}{'ok':>8}{'refused':>9}")
    for target in chosen:
        c = target.counts
        print(f"{target.name:<14}{c['cases']:>8}{c['ok']:>8}{c['refused']:>9}")
    for failure in failures:
        print("FAILURE " + failure)
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
