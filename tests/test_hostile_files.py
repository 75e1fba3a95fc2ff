"""Hostile recipe and scene files: each is one clear ``path:line:col`` line, exit 1, no traceback.

The cases are the ones issue 15 found breaking (NUL bytes, impossible dates,
``!!float abc``, 5,000-digit integers, lone surrogates, huge masses, deep
nesting, /dev/zero, FIFOs), read through the one reading layer
(:mod:`htask.core.reading`).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from htask.core import reading
from htask.core.errors import ExitCode
from htask.core.sourcefile import SourceError, parse_yaml, read_yaml
from htask.recipes.loader import builtin_recipe_paths
from htask.recipes.scene import builtin_scene_path, load_scene

TEA = next(p for p in builtin_recipe_paths() if p.name == "tea.yaml").read_text(encoding="utf-8")
_LAST = TEA.count("\n")  # the shipped recipe's last line: what is appended starts on the next


def _line_of(fragment: str) -> int:
    """The 1-based line of the shipped tea recipe that holds ``fragment`` (positions follow the file, not a copy)."""
    return next(n for n, line in enumerate(TEA.splitlines(), 1) if fragment in line)
SCENE = builtin_scene_path("table-1").read_text(encoding="utf-8")


def _one_error(result, path: Path | str) -> str:
    """The single diagnostic line of a failed command; no traceback anywhere."""
    assert result.code == ExitCode.FAILED, (result.stdout, result.stderr)
    assert "Traceback" not in result.stderr + result.stdout
    lines = [line for line in result.stderr.splitlines() if line.startswith(str(path))]
    assert len(lines) == 1, result.stderr
    return lines[0]


RECIPE_CASES = {
    "nul_byte": (TEA.replace("name: Make tea", "name: Make\0tea"), "4:11", "NUL byte"),
    "float_abc": (TEA.replace("htask_format: 1", "htask_format: !!float abc"), "2:15", "not a valid float"),
    "int_abc": (TEA.replace("htask_format: 1", "htask_format: !!int abc"), "2:15", "not a valid int"),
    "huge_int": (TEA.replace("htask_format: 1", "htask_format: " + "7" * 5000), "2:15", "5000 digits"),
    "lone_surrogate": (TEA.replace('"Your tea is ready."', '"Your tea \\ud800 is ready."'), f"{_line_of('Your tea is ready')}:9",
                       "lone surrogate"),
    "timestamp_tag": (TEA.replace("name: Make tea", "name: !!timestamp 2001-01-01"), "4:7", "not allowed"),
    "infinite": (TEA.replace("htask_format: 1", "htask_format: .inf"), "2:15", "not finite"),
    "deep_nesting": (TEA + "extra: " + "[" * 10_000 + "]" * 10_000 + "\n", f"{_LAST + 1}:72", "nested more than 64"),
    "deep_mapping": (TEA + "extra: " + "{a: " * 10_000 + "1" + "}" * 10_000 + "\n", f"{_LAST + 1}:", "nested more than 64"),
    "bad_utf8": (None, "4:7", "not valid UTF-8"),
    "utf16": (None, "1:1", "UTF-16"),
    "stray_bom": (TEA.replace("name: Make tea", "name: Make\ufefftea"), "4:11", "byte-order mark"),
    # A scalar that spans lines (here through bare carriage returns) is quoted with its break escaped.
    "multiline_scalar": (".\r\r!", "1:1", "'.\\n!'"),
}


@pytest.mark.parametrize("case", sorted(RECIPE_CASES))
@pytest.mark.parametrize("command", ["validate-recipe", "tree", "run"])
def test_hostile_recipe_is_one_line(cli, tmp_path, case, command):
    text, where, fragment = RECIPE_CASES[case]
    path = tmp_path / f"{case}.yaml"
    if case == "bad_utf8":
        path.write_bytes(TEA.replace("name: Make tea", "name: \xff").encode("latin-1"))
    elif case == "utf16":
        path.write_bytes(TEA.encode("utf-16"))
    else:
        path.write_bytes(text.encode("utf-8", "surrogatepass"))
    args = {"validate-recipe": [command, path], "tree": [command, path], "run": [command, path, "--dry-run"]}[command]
    result = cli(*args)
    if command == "validate-recipe":  # the problems are the result: on stdout
        assert result.code == ExitCode.FAILED and "Traceback" not in result.stderr
        line = result.stdout.strip()
        assert "\n" not in line
    else:
        line = _one_error(result, path)
    assert line.startswith(f"{path}:{where}"), line
    assert fragment in line


def test_impossible_date_is_text_not_a_crash(cli, tmp_path):
    """``name: 2001-13-45`` is a name like any other (no implicit dates, as in YAML 1.2)."""
    path = tmp_path / "date.yaml"
    path.write_text(TEA.replace("name: Make tea", "name: 2001-13-45"), encoding="utf-8")
    result = cli("tree", path, "--json")
    assert result.code == ExitCode.OK, result.stderr
    assert '"2001-13-45"' in result.stdout


def test_a_leading_utf8_bom_is_accepted(cli, tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + TEA.encode("utf-8"))
    assert cli("validate-recipe", path).code == ExitCode.OK
    assert parse_yaml("\ufeffa: 1\n", "t.yaml").data == {"a": 1}


@pytest.mark.parametrize("special", ["/dev/zero", "fifo", "folder"])
def test_non_regular_files_are_refused_without_reading(cli, tmp_path, special):
    if special == "fifo":
        path = tmp_path / "pipe.yaml"
        os.mkfifo(path)  # no writer: opening it for reading would block forever
    elif special == "folder":
        path = tmp_path / "folder.yaml"
        path.mkdir()
    else:
        path = Path(special)
        if not path.exists():
            pytest.skip("no /dev/zero here")
    result = cli("validate-recipe", path, builtin_recipe_paths()[0])
    assert result.code == ExitCode.FAILED
    assert result.stdout.strip().startswith(f"{path}:1:1: error: cannot read file: it is ")
    assert "not a regular file" in result.stdout
    assert "1 of 2 recipe file(s) invalid" in result.stderr  # the other file is still checked


def test_oversized_file_reads_one_byte_past_the_limit(tmp_path, monkeypatch):
    path = tmp_path / "big.yaml"
    path.write_bytes(b"a: 1\n" + b"#" * 100)
    reads: list[int] = []
    real_read = os.read

    def counting_read(fd: int, n: int) -> bytes:
        data = real_read(fd, n)
        reads.append(len(data))
        return data

    monkeypatch.setattr(os, "read", counting_read)
    with pytest.raises(reading.UnreadableInput, match="larger than 20 bytes"):
        reading.read_bounded(path, limit=20)
    assert sum(reads) == 21


def test_unreadable_file_is_a_problem_and_the_rest_are_checked(cli, tmp_path):
    missing = tmp_path / "gone" / "x.yaml"
    result = cli("validate-recipe", missing, *builtin_recipe_paths())
    assert result.code == ExitCode.FAILED
    assert result.stdout.startswith(f"{missing}:1:1: error: cannot read file: ")
    assert f"1 of {1 + len(builtin_recipe_paths())} recipe file(s) invalid" in result.stderr


SCENE_CASES = {
    "huge_mass": (SCENE.replace("mass_kg: 0.12", "mass_kg: 1" + "0" * 400, 1), "integer of 401 digits"),
    "nul_byte": (SCENE.replace("name: table-1", "name: table\0-1"), "NUL byte"),
    "lone_surrogate": (SCENE.replace("name: table-1", 'name: "t\\udfff"'), "lone surrogate"),
    "float_abc": (SCENE.replace("htask_scene: 1", "htask_scene: !!float abc"), "not a valid float"),
    "deep": (SCENE + "extra: " + "[" * 5000 + "]" * 5000 + "\n", "nested more than 64"),
    "nan_mass": (SCENE.replace("mass_kg: 0.12", "mass_kg: .nan", 1), "not finite"),
}


@pytest.mark.parametrize("case", sorted(SCENE_CASES))
def test_hostile_scene_is_one_line(cli, tmp_path, case):
    text, fragment = SCENE_CASES[case]
    path = tmp_path / f"{case}.yaml"
    path.write_bytes(text.encode("utf-8"))
    with pytest.raises(Exception) as info:
        load_scene(path)
    assert info.type.__name__ == "InvalidInput"
    assert len(info.value.diagnostics) == 1 and fragment in info.value.diagnostics[0]
    result = cli("run", "tea", "--scene", path)
    line = _one_error(result, path)
    assert fragment in line and line.count(":") >= 4


@pytest.mark.parametrize("special", ["/dev/zero", "fifo"])
def test_scene_from_a_device_or_fifo_is_refused(cli, tmp_path, special):
    path = Path(special)
    if special == "fifo":
        path = tmp_path / "scene.yaml"
        os.mkfifo(path)
    result = cli("run", "tea", "--scene", path)
    assert "not a regular file" in _one_error(result, path)


def test_reading_layer_positions_and_rules():
    with pytest.raises(reading.UnreadableInput) as info:
        reading.decode_strict(b"a: 1\nbb: \x00\n", "f")
    assert (info.value.line, info.value.col) == (2, 5)
    with pytest.raises(reading.UnreadableInput) as info:
        reading.decode_strict(b"a\nxy\xed\xa0\x80", "f")  # an encoded surrogate is not UTF-8
    assert (info.value.line, info.value.col) == (2, 3)
    assert reading.decode_strict(b"\xef\xbb\xbfa", "f") == "a"
    assert reading.clean_text("a\udcffb\ud800") == ("a\ufffdb\ufffd", 2)
    with pytest.raises(SourceError, match="not a regular file"):
        read_yaml("/dev/null")
