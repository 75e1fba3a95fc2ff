"""Hostile command lines and streams: one clear line, the documented exit code, nothing half-written.

Exit codes: 0 ok, 1 invalid input or failed task, 2 usage error, 130 interrupted.
Cases that need a real process (a closed or full stdout, Ctrl-C) run htask
as a subprocess; the rest run in-process.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from htask.core.errors import ExitCode, InvalidInput
from htask.ontology.sparql import check_read_only

HTASK = [sys.executable, "-m", "htask.cli.main"]


def _process(*args: str, stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, **kw) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONUNBUFFERED="0")
    return subprocess.run([*HTASK, *args], stdout=stdout, stderr=subprocess.PIPE, stdin=stdin, env=env,
                          timeout=120, **kw)


# --------------------------------------------------------------------------- run's options


def test_negative_seed_is_a_usage_error(cli):
    result = cli("run", "tea", "--seed", "-1", "--scene", "table-1")
    assert result.code == ExitCode.USAGE and "--seed" in result.stderr and "Traceback" not in result.stderr


def test_fail_naming_nothing_is_a_usage_error(cli):
    result = cli("run", "tea", "--dry-run", "--fail", "Nothing")
    assert result.code == ExitCode.USAGE
    assert result.stderr.strip() == "htask: error: --fail 'Nothing' names no object instance or node id of the skill"
    assert result.stdout == ""


def test_fail_with_a_close_name_suggests_it(cli):
    result = cli("run", "tea", "--dry-run", "--fail", "Tee")
    assert result.code == ExitCode.USAGE and "(did you mean 'Tea'?)" in result.stderr


def test_fail_naming_an_instance_still_fails_the_run(cli):
    assert cli("run", "tea", "--dry-run", "--fail", "Tea").code == ExitCode.FAILED


def test_trace_to_a_folder_is_refused_before_the_run(cli, tmp_path):
    result = cli("run", "tea", "--dry-run", "--trace", tmp_path)
    assert result.code == ExitCode.USAGE and result.stdout == ""
    assert result.stderr.strip() == f"htask: error: --trace {tmp_path}: is a folder; give a file name"


def test_trace_into_a_missing_folder_is_refused(cli, tmp_path):
    result = cli("run", "tea", "--dry-run", "--trace", tmp_path / "no" / "t.jsonl")
    assert result.code == ExitCode.USAGE and "does not exist" in result.stderr


def test_trace_to_dev_full_is_one_line_and_leaves_nothing(cli):
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    result = cli("run", "tea", "--dry-run", "--trace", "/dev/full")
    assert result.code == ExitCode.FAILED and "Traceback" not in result.stderr
    assert "htask: error: cannot write the trace /dev/full: No space left on device" in result.stderr


def test_a_trace_that_fails_midway_leaves_no_half_file(cli, tmp_path, monkeypatch):
    target = tmp_path / "t.jsonl"
    target.write_text("the previous trace\n")
    from htask.recipes import events

    real = events.JsonlTrace.__call__
    calls = {"n": 0}

    def failing(self, event):  # noqa: ANN001
        calls["n"] += 1
        if calls["n"] == 5:
            raise OSError(28, "No space left on device")
        real(self, event)

    monkeypatch.setattr(events.JsonlTrace, "__call__", failing)
    result = cli("run", "tea", "--dry-run", "--trace", target)
    assert result.code == ExitCode.FAILED and "No space left on device" in result.stderr
    assert target.read_text() == "the previous trace\n"
    assert [p.name for p in tmp_path.iterdir()] == ["t.jsonl"]


def test_trace_written_whole(cli, tmp_path):
    target = tmp_path / "t.jsonl"
    result = cli("run", "tea", "--dry-run", "--trace", target)
    assert result.code == ExitCode.OK
    lines = target.read_text().splitlines()
    assert lines and all(json.loads(line) for line in lines)
    assert f"wrote {len(lines)} events to {target}" in result.stderr


def test_record_needs_a_gif_name_before_the_run(cli, tmp_path):
    result = cli("run", "tea", "--scene", "table-1", "--record", tmp_path / "x.txt")
    assert result.code == ExitCode.USAGE
    assert "the file name must end in .gif" in result.stderr
    assert not (tmp_path / "x.txt").exists()


# --------------------------------------------------------------------------- validate-recipe


def test_unreadable_recipe_is_reported_with_the_others(cli, tmp_path):
    from htask.recipes.loader import builtin_recipe_paths

    folder = tmp_path / "a-folder.yaml"
    folder.mkdir()
    result = cli("validate-recipe", folder, *builtin_recipe_paths())
    assert result.code == ExitCode.FAILED
    assert result.stdout.startswith(f"{folder}:1:1: error: cannot read file: it is a folder")
    assert f"1 of {1 + len(builtin_recipe_paths())} recipe file(s) invalid" in result.stderr


# --------------------------------------------------------------------------- SPARQL


@pytest.mark.parametrize("query, clause", [
    ("SELECT * WHERE { SERVICE <http://127.0.0.1:18777/sparql> { ?s ?p ?o } }", "SERVICE"),
    ("SELECT * WHERE { ?a ?b ?c . { OPTIONAL { SERVICE SILENT ?where { ?s ?p ?o } } } }", "SERVICE"),
    ("SELECT * FROM <http://127.0.0.1:18777/g> WHERE { ?s ?p ?o }", "FROM"),
    ("ASK FROM NAMED <http://127.0.0.1:18777/g> { GRAPH ?g { ?s ?p ?o } }", "FROM"),
])
def test_federation_is_refused_unless_allowed(query, clause):
    with pytest.raises(InvalidInput, match=f"{clause}.*--allow-service"):
        check_read_only(query)
    check_read_only(query, allow_service=True)


def test_service_is_refused_before_any_store_is_opened(cli, tmp_path):
    result = cli("ontology", "query", "--store", tmp_path / "none",
                 "SELECT * WHERE { SERVICE <http://127.0.0.1:18777/sparql> { ?s ?p ?o } }")
    assert result.code == ExitCode.FAILED
    assert result.stderr.startswith("htask: error: SERVICE is refused")
    assert not (tmp_path / "none").exists()  # nothing was built or contacted


def test_errors_while_iterating_rows_are_caught(tmp_path):
    from htask.ontology.sparql import run_read_only

    class Rows:
        type = "SELECT"
        vars = ["s"]

        def __iter__(self):
            yield ["a"]
            raise RuntimeError("SERVICE <http://x/> failed: connection refused")

    class Graph:
        def query(self, sparql):  # noqa: ANN001
            return Rows()

    memory = type("M", (), {"graph": Graph()})()
    with pytest.raises(InvalidInput, match="SPARQL query failed: SERVICE <http://x/> failed: connection refused"):
        run_read_only(memory, "SELECT ?s WHERE { ?s ?p ?o }")


def test_deeply_nested_query_is_one_line():
    with pytest.raises(InvalidInput):
        check_read_only("SELECT * WHERE " + "{ " * 3000 + "?s ?p ?o" + " }" * 3000)


# --------------------------------------------------------------------------- output


def test_json_output_is_strict_utf8_and_says_what_it_replaced(cli, capsys):
    from htask.cli.output import emit_json

    emit_json({"heard": "I am \udcff thirsty"})
    out = capsys.readouterr()
    assert json.loads(out.out) == {"heard": "I am \ufffd thirsty"}
    out.out.encode("utf-8")  # strict: raises on any surrogate
    assert "1 undecodable character(s) replaced with U+FFFD" in out.err


def test_analyze_with_undecodable_bytes_gives_valid_json(request):
    from _store_access import store_location

    # The session's store, not the default one: on an empty cache the default would be built inside
    # this subprocess's timeout.
    location = store_location(request, "wordnet")
    result = _process("analyze", os.fsdecode(b"I am \xff thirsty"), "--json", "--store", location)
    assert result.returncode == ExitCode.OK, result.stderr
    doc = json.loads(result.stdout.decode("utf-8"))  # strict decoding: valid UTF-8
    assert "thirsty" in json.dumps(doc)
    assert b"Traceback" not in result.stderr


def test_score_words_with_undecodable_bytes_is_clean(tmp_path):
    from htask.ontology import vocab

    assert vocab.word("caf\udcffe") == vocab.word("caf\ufffde")  # an IRI that can be written
    blocker = tmp_path / "a-file"
    blocker.write_text("x")  # a store location that holds no store: the command stops there
    result = _process("score", "--words", os.fsdecode(b"tea,\xff\xfe"), "--items", "cup",
                      "--store", str(blocker / "store"), "--json")
    assert b"Traceback" not in result.stderr
    assert b"--words: 2 undecodable byte(s) replaced with U+FFFD" in result.stderr
    assert result.returncode == ExitCode.FAILED and b"no semantic memory store at" in result.stderr


def test_full_stdout_is_one_line():
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    with open("/dev/full", "w") as full:
        result = _process("run", "tea", "--dry-run", "--json", stdout=full)
    assert result.returncode == ExitCode.FAILED
    assert result.stderr.decode().strip() == "htask: error: cannot write to standard output: No space left on device"


def test_closed_stdout_is_one_line():
    result = subprocess.run([*HTASK, "tree", "tea"], stdin=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            stdout=None, close_fds=True, timeout=60,
                            preexec_fn=lambda: os.close(1))
    assert result.returncode == ExitCode.FAILED
    assert result.stderr.decode().strip() == "htask: error: standard output is closed; redirect it to a file or /dev/null"


def test_a_reader_that_goes_away_is_a_quiet_exit():
    process = subprocess.Popen([*HTASK, "run", "tea", "--dry-run", "--json"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    process.stdout.read(10)
    process.stdout.close()
    _, err = process.communicate(timeout=60)
    assert process.returncode == ExitCode.OK and b"Traceback" not in err and b"Exception ignored" not in err


def test_ctrl_c_says_interrupted(cli, monkeypatch):
    from htask.recipes import library

    def interrupted(self, name):  # noqa: ANN001 - as if Ctrl-C arrived while the recipe loads
        os.kill(os.getpid(), signal.SIGINT)
        raise AssertionError("SIGINT was not delivered")

    monkeypatch.setattr(library.Library, "find_recipe", interrupted)
    # A process started in the background of a non-interactive shell inherits SIGINT ignored (as a CI
    # runner may be): give this test the terminal's default, as a person pressing Ctrl-C has it.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        result = cli("tree", "tea")
    finally:
        signal.signal(signal.SIGINT, previous)
    assert result.code == ExitCode.INTERRUPTED
    assert result.stderr.strip() == "htask: error: interrupted"


def test_chat_with_stdin_closed_is_one_line(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")  # never a store: refused before any store is opened
    result = subprocess.run([*HTASK, "chat", "--robot", "none", "--store", str(blocker / "s")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60,
                            preexec_fn=lambda: os.close(0))
    assert result.returncode == ExitCode.FAILED
    assert result.stderr.decode().strip() == ("htask: error: standard input is closed: "
                                              "pipe the lines in, or run chat in a terminal")


def test_say_record_needs_a_gif_name_before_anything_runs(cli, tmp_path):
    result = cli("say", "I am thirsty", "--record", tmp_path / "x.txt", "--store", tmp_path / "never-built")
    assert result.code == ExitCode.USAGE and "the file name must end in .gif" in result.stderr
    assert not (tmp_path / "never-built").exists()


def test_sparql_with_undecodable_bytes_is_one_line():
    with pytest.raises(InvalidInput, match="not UTF-8"):
        check_read_only("SELECT * WHERE { ?s ?p \"\udcff\" }")


def test_text_output_is_valid_utf8_whatever_the_input(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    result = _process("ontology", "neighbours", os.fsdecode(b"te\xffa"), "--store", str(blocker / "s"))
    assert b"Traceback" not in result.stderr
    result.stderr.decode("utf-8")  # the error line names the store, and is valid UTF-8


@pytest.mark.slow
def test_say_json_is_strict_utf8_and_reports_the_replacement(request):
    from _store_access import store_location

    location = store_location(request, "wordnet")
    result = _process("say", os.fsdecode(b"I am thirsty \xff\xfe"), "--robot", "none", "--json", "--store", location)
    assert result.returncode == ExitCode.OK, result.stderr
    doc = json.loads(result.stdout.decode("utf-8"))  # strict: raises on invalid UTF-8
    assert "\ufffd" in json.dumps(doc, ensure_ascii=False)
    assert b"undecodable character(s) replaced with U+FFFD" in result.stderr


@pytest.mark.slow
def test_neighbours_text_output_replaces_undecodable_bytes(request):
    from _store_access import store_location

    location = store_location(request, "wordnet")
    result = _process("ontology", "neighbours", os.fsdecode(b"te\xffa"), "--store", location)
    assert result.returncode == ExitCode.OK, result.stderr
    assert "te\ufffda" in result.stderr.decode("utf-8") + result.stdout.decode("utf-8")


def test_json_output_has_no_nan(capsys):
    from htask.cli.output import emit_json

    emit_json({"score": float("nan"), "rows": [1.0, float("inf")]})
    out = capsys.readouterr()
    assert json.loads(out.out, parse_constant=lambda name: pytest.fail(f"{name} in JSON")) == {
        "score": None, "rows": [1.0, None]}
    assert "not finite" in out.err


def test_schema_to_a_full_device_or_folder_is_one_line(cli, tmp_path):
    result = cli("schema", "--output", tmp_path)
    assert result.code == ExitCode.USAGE and "is a folder" in result.stderr
    if Path("/dev/full").exists():
        result = cli("schema", "--output", "/dev/full")
        assert result.code == ExitCode.FAILED
        assert "htask: error: cannot write the schema /dev/full: No space left on device" in result.stderr
