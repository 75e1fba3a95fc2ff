"""Damaged, odd and unwritable stores: one clear line each, never a traceback; ``ontology check``.

The stores here are tiny (a few hundred triples written with pyoxigraph in the
layout :mod:`htask.ontology.store` reads), so no WordNet build is needed;
``build`` itself is exercised with its loading step replaced by a tiny one,
since what is tested is what happens around it (locations, ``current``,
temporaries, failures).
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from htask.core.errors import ExitCode, StoreError
from htask.ontology import store


def _tiny_build(build_dir: Path, triples: int = 300, record_exact: bool = True) -> dict:
    import pyoxigraph as ox

    db = ox.Store(str(build_dir / "oxigraph"))
    for i in range(triples):
        db.add(ox.Quad(ox.NamedNode(f"http://example.org/s{i}"), ox.NamedNode("http://example.org/p"),
                       ox.Literal("x" * 40)))
    db.flush()
    del db
    manifest = {"format": store.FORMAT_VERSION, "counts": {"triples": triples}, "sources": []}
    if record_exact:
        (build_dir / store.CHECK_NAME).write_text(json.dumps({"stored_triples": triples}), encoding="utf-8")
    (build_dir / store.MANIFEST_NAME).write_text(json.dumps(manifest), encoding="utf-8")
    return manifest


def tiny_store(root: Path, triples: int = 300) -> Path:
    build_dir = root / "builds" / "b1"
    build_dir.mkdir(parents=True)
    _tiny_build(build_dir, triples)
    os.symlink(os.path.join("builds", "b1"), root / "current")
    return root


def _database(root: Path) -> Path:
    return store.current_build(root) / "oxigraph"


def _truncate_sst(db: Path) -> None:
    for sst in db.glob("*.sst"):
        data = sst.read_bytes()
        sst.write_bytes(data[: len(data) // 2])


DAMAGE = {
    "truncated_sst": _truncate_sst,
    "emptied_manifest": lambda db: next(db.glob("MANIFEST-*")).write_bytes(b""),
    "garbage_current": lambda db: (db / "CURRENT").write_bytes(b"\x00garbage\n"),
}


@pytest.mark.parametrize("case", sorted(DAMAGE))
@pytest.mark.parametrize("command", [("ontology", "info"), ("ontology", "check"), ("neighbours",),
                                     ("ontology", "query", "ASK { ?s ?p ?o }")])
def test_a_damaged_store_says_so(cli, tmp_path, case, command):
    root = tiny_store(tmp_path / "store")
    if not list(_database(root).glob("*.sst")):
        import pyoxigraph as ox

        ox.Store(str(_database(root))).optimize()  # make sure there are table files to damage
    DAMAGE[case](_database(root))
    args = list(command)
    if args == ["neighbours"]:
        args = ["ontology", "neighbours", "tea"]
    result = cli(*args, "--store", root)
    assert result.code == ExitCode.FAILED
    assert "Traceback" not in result.stderr
    (line,) = [ln for ln in result.stderr.splitlines() if ln.startswith("htask: error:")]
    assert line.startswith(f"htask: error: the store at {root} is damaged (")
    assert line.endswith("rebuild it with `htask ontology build`")


def test_a_manifest_that_is_not_json_is_damage(cli, tmp_path):
    root = tiny_store(tmp_path / "store")
    (store.current_build(root) / store.MANIFEST_NAME).write_bytes(b"\xff{not json")
    result = cli("ontology", "info", "--store", root)
    assert result.code == ExitCode.FAILED and "is damaged (its manifest is unreadable" in result.stderr


def test_a_current_without_its_database_is_damage(tmp_path):
    root = tiny_store(tmp_path / "store")
    shutil.rmtree(_database(root))
    with pytest.raises(StoreError, match="is damaged .`current` does not name a complete build"):
        store.open_local(root)


def test_check_passes_on_a_sound_store_and_fails_on_a_wrong_count(cli, tmp_path):
    root = tiny_store(tmp_path / "store", triples=120)
    result = cli("ontology", "check", "--store", root, "--json")
    assert result.code == ExitCode.OK, result.stderr
    report = json.loads(result.stdout)
    assert report["ok"] and report["checks"][0] == {"check": "triples", "expected": 120, "found": 120, "ok": True}
    (store.current_build(root) / store.CHECK_NAME).write_text(json.dumps({"stored_triples": 121}))
    result = cli("ontology", "check", "--store", root)
    assert result.code == ExitCode.FAILED
    assert "triples" in result.stdout and "FAILED" in result.stdout
    assert "does not match its manifest (triples)" in result.stderr


def test_check_verifies_source_checksums(tmp_path):
    root = tiny_store(tmp_path / "store")
    source = tmp_path / "assertions.csv"
    source.write_bytes(b"one\n")
    manifest_path = store.current_build(root) / store.MANIFEST_NAME
    manifest = json.loads(manifest_path.read_text())
    manifest["sources"] = [{"kind": "conceptnet", "path": str(source), "sha256": store._sha256(source)}]
    manifest_path.write_text(json.dumps(manifest))
    assert store.check(root)["ok"]
    source.write_bytes(b"two\n")
    report = store.check(root)
    assert not report["ok"] and report["checks"][1]["check"] == "conceptnet source"
    source.unlink()  # gone: reported as not checked, not as a mismatch
    entry = store.check(root)["checks"][1]
    assert entry["ok"] and entry["checked"] is False


@pytest.fixture
def tiny_builds(monkeypatch):
    """``store.build`` with its loading step replaced by a tiny database (what is tested is around it)."""

    def fake_build_into(tmp: Path, conceptnet, progress, started, tap=None, after_sources=None):  # noqa: ANN001
        return _tiny_build(tmp, record_exact=False)

    monkeypatch.setattr(store, "_build_into", fake_build_into)


def test_build_replaces_a_current_that_is_a_real_folder(tmp_path, tiny_builds):
    root = tmp_path / "store"
    (root / "current").mkdir(parents=True)
    (root / "current" / "junk").write_text("x")
    os.symlink("nowhere", root / ".current-999999")  # left by a swap that was killed
    (root / "builds").mkdir()
    (root / "builds" / ".partial-old").mkdir()
    store.build(root)
    assert (root / "current").is_symlink() and store.current_build(root) is not None
    report = store.check(root)
    assert report["ok"] and report["checks"][0] == {"check": "triples", "expected": 300, "found": 300, "ok": True}
    assert sorted(p.name for p in (root / "builds").iterdir()) == [store.current_build(root).name]
    assert not list(root.glob(".current-*"))


def test_a_failed_build_leaves_the_previous_store_and_no_temporaries(tmp_path, tiny_builds, monkeypatch):
    root = tiny_store(tmp_path / "store")
    before = store.current_build(root)

    def full_disk(tmp, conceptnet, progress, started, tap=None, after_sources=None):  # noqa: ANN001
        (tmp / "oxigraph").mkdir()
        (tmp / "oxigraph" / "000001.sst").write_bytes(b"half")
        raise RuntimeError("IO error: No space left on device: While appending to file: 000001.sst")

    monkeypatch.setattr(store, "_build_into", full_disk)
    with pytest.raises(StoreError, match=r"failed \(IO error: No space left on device.*previous store, if any, is unchanged"):
        store.build(root)
    assert store.current_build(root) == before
    assert sorted(p.name for p in (root / "builds").iterdir()) == ["b1"]
    assert store.open_local(root).db is not None


@pytest.mark.parametrize("where", ["file", "below_file"])
def test_a_store_location_that_is_a_file_fails_cleanly(cli, tmp_path, where, tiny_builds):
    blocker = tmp_path / "blocker"
    blocker.write_text("x")
    location = blocker if where == "file" else blocker / "store"
    result = cli("ontology", "build", "--store", location)
    assert result.code == ExitCode.FAILED and "Traceback" not in result.stderr
    assert f"htask: error: cannot build the store at {location}: " in result.stderr
    assert blocker.read_text() == "x"


def test_a_read_only_location_fails_cleanly(cli, tmp_path, tiny_builds):
    if os.geteuid() == 0:
        pytest.skip("root writes into read-only folders")
    parent = tmp_path / "ro"
    parent.mkdir()
    parent.chmod(0o555)
    try:
        result = cli("ontology", "build", "--store", parent / "store")
    finally:
        parent.chmod(0o755)
    assert result.code == ExitCode.FAILED
    assert "cannot build the store at" in result.stderr and "Permission denied" in result.stderr
    assert not (parent / "store").exists()


def test_htask_store_pointing_at_a_file_fails_cleanly(cli, tmp_path, monkeypatch, tiny_builds):
    blocker = tmp_path / "blocker"
    blocker.write_text("x")
    monkeypatch.setenv("HTASK_STORE", str(blocker / "below"))
    result = cli("ontology", "info")
    assert result.code == ExitCode.FAILED and "Traceback" not in result.stderr
    assert "cannot build the store at" in result.stderr and "Not a directory" in result.stderr


def test_a_read_only_file_system_fails_cleanly(cli, tiny_builds):
    """/sys is mounted read-only in containers and refuses even root."""
    location = Path("/sys/htask-test-store")
    try:
        location.mkdir()
    except OSError:
        pass
    else:  # pragma: no cover - a writable /sys: nothing to test here
        location.rmdir()
        pytest.skip("/sys is writable here")
    result = cli("ontology", "build", "--store", location)
    assert result.code == ExitCode.FAILED and "Traceback" not in result.stderr
    assert f"htask: error: cannot build the store at {location}: " in result.stderr


def test_a_store_without_wordnet_does_not_become_the_processs_wordnet(tmp_path: Path) -> None:
    """Opening a store makes it answer the process's WordNet questions (``lexicon.share``) only when it holds
    WordNet: a store of 300 unrelated triples would have answered "no such word" to every later question."""
    from htask.ontology import lexicon

    before = lexicon._shared
    memory = store.open_local(tiny_store(tmp_path / "tiny"))
    assert memory.db is not None
    assert lexicon._shared is before
