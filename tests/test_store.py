"""The store: atomic builds, manifest, read-only opens from several processes, location rules."""

from __future__ import annotations

import gzip
import json
import os
import subprocess
import time
import sys
from pathlib import Path

import pytest

from htask.core.errors import StoreError
from htask.ontology import store, vocab
from htask.ontology.neighbours import neighbourhood

pytestmark = pytest.mark.slow


def _store_pointing_at(tmp_path: Path, build_dir: Path) -> Path:
    """A store directory whose ``current`` is an existing complete build (no rebuild needed)."""
    target = tmp_path / "store"
    (target / "builds").mkdir(parents=True)
    os.symlink(build_dir, target / "current")
    return target


def _answers(location: Path) -> set[str]:
    return set(neighbourhood(store.open_local(location), "teapot").nodes)


def test_manifest_records_sources_and_checksums(wordnet_store: Path) -> None:
    build = store.current_build(wordnet_store)
    manifest = json.loads((build / store.MANIFEST_NAME).read_text())
    (wordnet,) = manifest["sources"]
    assert wordnet["kind"] == "wordnet" and set(wordnet["sha256"]) >= {"data.noun", "lexnames"}
    assert all(len(v) == 64 for v in wordnet["sha256"].values())
    assert manifest["htask_version"] and manifest["built_at"].endswith("Z")
    assert manifest["counts"]["triples"] > 2_000_000
    # The same manifest is in the graph, for endpoints.
    memory = store.open_local(wordnet_store)
    from rdflib import URIRef

    stored = memory.graph.value(URIRef(vocab.MANIFEST), URIRef(vocab.schema("manifestJson")))
    assert json.loads(str(stored)) == manifest


def test_failed_build_leaves_the_previous_store(tmp_path: Path, wordnet_store: Path) -> None:
    location = _store_pointing_at(tmp_path, store.current_build(wordnet_store))
    before = _answers(location)
    corrupt = tmp_path / "broken.csv.gz"
    good = b"/a/x\t/r/IsA\t/c/en/tea\t/c/en/drink\t{\"weight\": 1.0}\n" * 20000
    corrupt.write_bytes(gzip.compress(good)[: 2000])  # truncated midway
    with pytest.raises(StoreError, match="cannot read ConceptNet data"):
        store.build(location, corrupt)
    assert store.current_build(location) == store.current_build(wordnet_store)
    assert not list((location / "builds").iterdir())  # the partial build was removed
    assert _answers(location) == before and before


def test_interrupted_build_of_a_missing_store(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    notes: list[str] = []

    def interrupt(phase: str, done: float, total: float | None) -> None:
        if done >= 5000:
            raise KeyboardInterrupt

    monkeypatch.setenv("HTASK_STORE", str(tmp_path / "fresh"))  # the default location is built on demand
    with pytest.raises(KeyboardInterrupt):
        store.open_memory(None, notify=notes.append, progress=interrupt)
    assert notes and "building it from WordNet and ConceptNet 4" in notes[0]
    assert store.current_build(tmp_path / "fresh") is None
    assert not list((tmp_path / "fresh" / "builds").iterdir())
    with pytest.raises(StoreError, match="htask ontology build"):
        store.open_memory(tmp_path / "fresh", build_if_missing=False)


def test_an_explicit_location_is_never_built_on_demand(cli, tmp_path: Path) -> None:  # noqa: ANN001
    typo = tmp_path / "typo"
    with pytest.raises(StoreError, match="htask ontology build --store"):
        store.open_memory(typo)
    assert not typo.exists()
    for command in (["ontology", "info"], ["score"], ["ontology", "query", "ASK { ?s ?p ?o }"]):
        result = cli(*command, "--store", typo)
        assert result.code == 1 and "Traceback" not in result.stderr, command
        assert result.stderr.strip().splitlines()[-1].startswith("htask: error: no semantic memory store at")
    assert not typo.exists()


def test_a_folder_of_other_files_is_refused_untouched(cli, tmp_path: Path) -> None:  # noqa: ANN001
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("my own file\n")
    for command in (["ontology", "build", "--no-conceptnet"], ["say", "hi", "--robot", "none"], ["ontology", "info"]):
        result = cli(*command, "--store", mine)
        assert result.code == 1 and "Traceback" not in result.stderr, (command, result.stderr)
    assert "holds other files (notes.txt)" in cli("ontology", "build", "--no-conceptnet", "--store", mine).stderr
    assert sorted(p.name for p in mine.iterdir()) == ["notes.txt"]


def test_a_first_build_waits_for_anothers_and_builds_nothing(tmp_path: Path, wordnet_store: Path) -> None:
    """Two processes that need a first store build it once: the second finds it after the lock."""
    from htask.core.locking import ExclusiveLock

    location = tmp_path / "store"
    (location / "builds").mkdir(parents=True)
    code = ("import json, sys\nfrom pathlib import Path\nfrom htask.ontology import store\n"
            "m = store.build(Path(sys.argv[1]), None, only_if_missing=True)\n"
            "print(json.dumps(m['built_at']))\n")
    with ExclusiveLock(location / "build.lock"):  # "another process" is building
        waiter = subprocess.Popen([sys.executable, "-c", code, str(location)], stdout=subprocess.PIPE, text=True)
        time.sleep(2.0)
        assert waiter.poll() is None  # it waits for the lock
        os.symlink(store.current_build(wordnet_store), location / "current")  # the other build completes
    out, _ = waiter.communicate(timeout=120)
    assert waiter.returncode == 0
    assert json.loads(out) == store.read_manifest(store.current_build(wordnet_store))["built_at"]
    assert list((location / "builds").iterdir()) == []  # it built nothing itself


def test_many_processes_read_one_store(wordnet_store: Path) -> None:
    memory = store.open_local(wordnet_store)  # this process holds it open too
    expected = sorted(neighbourhood(memory, "sugar").nodes)
    code = (
        "import json, sys\n"
        "from pathlib import Path\n"
        "from htask.ontology import store\n"
        "from htask.ontology.neighbours import neighbourhood\n"
        "m = store.open_local(Path(sys.argv[1]))\n"
        "print(json.dumps(sorted(neighbourhood(m, 'sugar').nodes)))\n"
    )
    procs = [
        subprocess.Popen([sys.executable, "-c", code, str(wordnet_store)], stdout=subprocess.PIPE, text=True)
        for _ in range(2)
    ]
    outputs = [p.communicate(timeout=120)[0] for p in procs]
    assert [p.returncode for p in procs] == [0, 0]
    assert [json.loads(o) for o in outputs] == [expected, expected]


def test_locations(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("HTASK_STORE", str(tmp_path / "env"))
    assert store.resolve(None) == tmp_path / "env"
    assert store.resolve(str(tmp_path / "x")) == tmp_path / "x"
    assert store.resolve("http://127.0.0.1:7878/query") == "http://127.0.0.1:7878/query"
    monkeypatch.delenv("HTASK_STORE")
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))
    assert store.resolve(None) == tmp_path / "cache" / "store"


def test_cli_build_refuses_a_missing_conceptnet_file(cli, tmp_path: Path) -> None:  # noqa: ANN001
    result = cli("ontology", "build", "--store", tmp_path / "s", "--conceptnet", tmp_path / "nope.csv.gz")
    assert result.code == 1 and "not found" in result.stderr and result.stdout == ""


def test_a_store_of_an_older_format_is_refused_or_rebuilt(tmp_path: Path, wordnet_store: Path) -> None:
    """An older layout lacks what scoring reads: never used silently."""
    old = tmp_path / "old"
    build = old / "builds" / "b1"
    build.mkdir(parents=True)
    manifest = json.loads((store.current_build(wordnet_store) / store.MANIFEST_NAME).read_text())
    manifest["format"] = store.FORMAT_VERSION - 1
    (build / store.MANIFEST_NAME).write_text(json.dumps(manifest))
    (build / "oxigraph").mkdir()  # refused before the database is opened
    os.symlink(build, old / "current")
    with pytest.raises(StoreError, match="has format"):
        store.open_memory(old, build_if_missing=False)
    with_conceptnet = dict(manifest, conceptnet={"edges": 1})
    (build / store.MANIFEST_NAME).write_text(json.dumps(with_conceptnet))
    with pytest.raises(StoreError, match="--conceptnet FILE"):
        store.open_memory(old)  # a ConceptNet store cannot be rebuilt without its file

