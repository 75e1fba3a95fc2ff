"""Derived caches are named by their store and pruned when no store needs them."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from htask.ontology import derived, store


def _store_with(tmp_path: Path, name: str, counts: dict[str, int]) -> Path:
    """A store folder in the documented layout; only its manifest matters to the caches."""
    build = tmp_path / name / "builds" / "b1"
    (build / "oxigraph").mkdir(parents=True)
    (build / store.MANIFEST_NAME).write_text(json.dumps({"format": store.FORMAT_VERSION, "sources": [], "counts": counts}))
    os.symlink(os.path.relpath(build, tmp_path / name), tmp_path / name / "current")
    return tmp_path / name


def test_gc_keeps_live_stores_caches_and_removes_the_rest(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                         cli) -> None:  # noqa: ANN001
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(derived, "_registered", set())
    live, gone = _store_with(tmp_path, "live", {"triples": 1}), _store_with(tmp_path, "gone", {"triples": 2})
    files = {}
    for label, where in (("live", live), ("gone", gone)):
        manifest = store.read_manifest(store.current_build(where))
        key = derived.store_key(manifest)
        derived.register(key, str(where))
        files[label] = derived.cache_path("ppr", "graph", key, 3)
        files[label].parent.mkdir(parents=True, exist_ok=True)
        files[label].write_bytes(b"x" * 1000)
    old_scheme = files["live"].with_name("graph-0123456789abcdef0123.npz")  # names from before keys were parsed
    old_scheme.write_bytes(b"y" * 10)
    assert derived.key_of(files["live"]) == derived.store_key(store.read_manifest(store.current_build(live)))
    for path in (gone / "current", *sorted((gone / "builds").rglob("*"), reverse=True), gone / "builds", gone):
        path.unlink() if path.is_symlink() or path.is_file() else path.rmdir()
    dry = cli("ontology", "gc", "--dry-run", "--json")
    assert dry.code == 0 and sorted(json.loads(dry.stdout)["removed"]) == sorted([str(files["gone"]), str(old_scheme)])
    assert files["gone"].exists()
    result = cli("ontology", "gc", "--json")
    doc = json.loads(result.stdout)
    assert doc["kept"] == 1 and doc["freed_bytes"] == 1010 and doc["stores"] == [str(live)]
    assert files["live"].exists() and not files["gone"].exists() and not old_scheme.exists()
    registry = json.loads((tmp_path / "cache" / derived.REGISTRY_NAME).read_text())
    assert [entry["location"] for entry in registry.values()] == [str(live)]


def test_a_store_rebuilt_with_other_data_loses_its_old_caches(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(derived, "_registered", set())
    where = _store_with(tmp_path, "s", {"triples": 1})
    key = derived.store_key(store.read_manifest(store.current_build(where)))
    derived.register(key, str(where))
    cache = derived.cache_path("ppr", "background-x", key, 1)
    cache.parent.mkdir(parents=True)
    cache.write_bytes(b"z")
    assert derived.collect_garbage().removed == []
    manifest_path = store.current_build(where) / store.MANIFEST_NAME
    manifest_path.write_text(json.dumps({"format": store.FORMAT_VERSION, "sources": [], "counts": {"triples": 9}}))
    assert derived.collect_garbage().removed == [str(cache)] and not cache.exists()


def test_node_index_finds_every_name_and_nothing_else() -> None:
    import random

    from htask.ontology.node_index import NodeIndex

    rng = random.Random(5)
    names = list(dict.fromkeys(f"http://x.invalid/{rng.choice(['a', 'é', 'z', '漢'])}{rng.randrange(10**6)}"
                               for _ in range(3000)))
    index = NodeIndex.from_names(names)
    assert len(index) == len(names) and list(index) == names
    assert all(index[name] == row and index.name(row) == name for row, name in enumerate(names))
    assert index.get("http://x.invalid/missing") is None and "http://x.invalid/" not in index
    with pytest.raises(KeyError):
        index["nope"]


def test_a_newer_format_of_a_live_stores_cache_supersedes_the_older(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(derived, "_registered", set())
    where = _store_with(tmp_path, "s", {"triples": 1})
    key = derived.store_key(store.read_manifest(store.current_build(where)))
    derived.register(key, str(where))
    old_graph, new_graph = (derived.cache_path("ppr", "graph", key, v).with_suffix("") for v in (6, 7))
    for folder in (old_graph, new_graph):
        folder.mkdir(parents=True)
        (folder / "data.npy").write_bytes(b"x")
    background = derived.cache_path("ppr", "background-x", key, 1)  # another cache, its only format
    background.write_bytes(b"z")
    assert derived.collect_garbage().removed == [str(old_graph)]
    assert new_graph.is_dir() and background.exists() and not old_graph.exists()
