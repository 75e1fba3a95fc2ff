"""Every command, every path option, given paths that cannot work: one clear line, exit 1 or 2, no traceback.

The commands and their options are read from the typer application itself, so
a command added later is walked too.  Each run points ``--store`` at a folder
that holds no store (unless ``--store`` is the option under test), so nothing
is ever built.
"""

from __future__ import annotations

from pathlib import Path

import pytest

BAD_PATHS = {
    "--store": ["/nonexistent/never-built", "/dev/null", "ftp://x/y", "/proc/htask-store"],
    "--scene": ["/nonexistent/scene.yaml"],
    "--trace": ["/nonexistent-dir/t.jsonl"],
    "--record": ["/nonexistent-dir/x.gif", "x.txt"],
    "--output": ["/nonexistent-dir/out"],
    "--recipes": ["/nonexistent/recipes"],
    "--conceptnet": ["/nonexistent/cn.csv.gz"],
}
ARGUMENTS = {"text": "I am thirsty", "recipe": "tea", "skill": "tea", "files": "/nonexistent/r.yaml",
             "sparql": "ASK { ?s ?p ?o }", "word": "tea"}
NEEDS = {"run": ["--dry-run"]}
CREATABLE = {("ontology", "build"): "/nonexistent/never-built"}  # building there is what ontology build is for  # run's trace is checked on the dry run too; the physics run has its own tests


def _commands() -> list[tuple[tuple[str, ...], list]]:
    import typer.main

    from htask.cli.app import load_commands

    def walk(command, prefix):  # noqa: ANN001, ANN202
        if hasattr(command, "commands"):
            for name, sub in command.commands.items():
                yield from walk(sub, (*prefix, name))
        else:
            yield prefix, command.params

    return list(walk(typer.main.get_command(load_commands()), ()))


def _cases() -> list[tuple[list[str], str]]:
    cases = []
    for path, params in _commands():
        options = {p.opts[0] for p in params if p.opts[0].startswith("--")}
        required = [ARGUMENTS[p.name] for p in params if not p.opts[0].startswith("--") and p.required]
        for option, values in BAD_PATHS.items():
            if option not in options:
                continue
            for value in values:
                if CREATABLE.get(path) == value and option == "--store":
                    continue
                argv = [*path, *required, *NEEDS.get(path[0], []), option, value]
                if option != "--store" and "--store" in options:
                    argv += ["--store", "/nonexistent/never-built"]
                cases.append((argv, f"{' '.join(path)} {option} {value}"))
    return cases


CASES = _cases()


def test_the_walk_covers_every_command_with_a_path_option() -> None:
    walked = {label.split(" --")[0] for _, label in CASES}
    with_paths = {" ".join(path) for path, params in _commands()
                  if any(p.opts[0] in BAD_PATHS for p in params)}
    assert walked == with_paths and len(walked) >= 12


@pytest.mark.parametrize("argv", [c[0] for c in CASES], ids=[c[1] for c in CASES])
def test_bad_paths_are_one_clear_line(cli, argv: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("HTASK_STORE", raising=False)
    monkeypatch.chdir(tmp_path)
    result = cli(*argv)
    assert result.code in (1, 2), (argv, result.code, result.stdout, result.stderr)
    assert "Traceback" not in result.stderr + result.stdout
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("htask: error: ") or "Error" in last or "Invalid value" in last, result.stderr
    assert not (tmp_path / "cache" / "store").exists()  # nothing was built on the way


@pytest.mark.parametrize("argv", [["say", "I am thirsty", "--gui"], ["run", "tea", "--scene", "table-1", "--gui"]])
def test_gui_without_a_display_says_so_before_anything_runs(cli, argv: list[str], monkeypatch: pytest.MonkeyPatch,
                                                            tmp_path: Path) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = cli(*argv, "--store", tmp_path / "never-built") if argv[0] == "say" else cli(*argv)
    assert result.code == 2 and result.stdout == ""
    assert result.stderr.strip() == ("htask: error: --gui needs a display, and DISPLAY is not set; "
                                     "leave out --gui to run without a window")


def test_help_shows_the_choices(cli) -> None:
    for command in (["say"], ["chat"]):
        text = " ".join(cli(*command, "--help").stdout.split())
        assert "[sim|none]" in text and "[calibrated|paper|lift]" in text and "[jaccard|weighted-jaccard|p" in text
    assert cli("-h").code == 0 and "--install-completion" in cli("--help").stdout
