"""Caches derived from a store (walk graphs, backgrounds, item fields), and their pruning.

A derived cache is only ever a copy of what the store implies, so it is named
by the store it came from: ``<cache>/<folder>/<stem>@<store key>.v<format>.npz``
(or a folder of that name without ``.npz``, for memory-mapped arrays),
where the store key hashes the manifest's sources and counts (and, for an
endpoint, its URL).  A rebuilt store with the same sources keeps its caches; a
different one never reads another's.

Caches of stores that no longer exist would pile up (a walk graph is 40-75 MB),
so every store whose caches are written is recorded in ``<cache>/stores.json``
(key -> location), and :func:`collect_garbage` removes the files of keys whose
store is gone or now holds other data, files that a newer format of the same
cache supersedes, and files of older naming schemes.
``htask ontology gc`` runs it, and so does every build.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from htask.core.locking import ExclusiveLock
from htask.ontology.cache import remove

FOLDERS = ("ppr", "neighbours")
"""The cache folders that hold derived files."""

REGISTRY_NAME = "stores.json"
_STALE_TMP_S = 3600.0  # a temporary file older than this belongs to a process that died


def _cache_dir() -> Path:
    from htask.ontology.wordnet_source import cache_dir

    return cache_dir()


def store_key(manifest: dict[str, Any], endpoint: str | None = None) -> str:
    """Which data a store holds, as 16 hex digits (equal for rebuilds from the same sources)."""
    key: dict[str, Any] = {"sources": manifest.get("sources"), "counts": manifest.get("counts")}
    if endpoint is not None:
        key["endpoint"] = endpoint  # an endpoint may serve part of a store under that store's manifest
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:16]


def cache_path(folder: str, stem: str, key: str, format_version: int) -> Path:
    return _cache_dir() / folder / f"{stem}@{key}.v{format_version}.npz"


def _name_parts(path: Path) -> tuple[str, str, int] | None:
    """(stem, store key, format version) of a derived file's name; None for a name of an older scheme."""
    name = path.name[:-len(".npz")] if path.name.endswith(".npz") else path.name
    stem, at, rest = name.rpartition("@")
    key, dot_v, version = rest.partition(".v")
    if not at or not dot_v or not version.isdigit():
        return None
    return stem, key, int(version)


def _superseded(paths: list[Path]) -> set[Path]:
    """Files that a newer format of the same cache (same folder, stem and store key) replaces.

    A format change (the walk graph's 6 -> 7) writes a new file beside the old
    one; the old one is never read again, though its store lives on.
    """
    versions: dict[Path, tuple[tuple[Path, str, str], int]] = {}
    for path in paths:
        parts = _name_parts(path)
        if parts is not None:
            versions[path] = ((path.parent, parts[0], parts[1]), parts[2])
    newest: dict[tuple[Path, str, str], int] = {}
    for slot, version in versions.values():
        newest[slot] = max(newest.get(slot, version), version)
    return {path for path, (slot, version) in versions.items() if version < newest[slot]}


def key_of(path: Path) -> str | None:
    """The store key in a derived file's name; None for a name of an older scheme."""
    name = path.name
    if "@" not in name:
        return None
    return name.rsplit("@", 1)[1].split(".", 1)[0] or None


_registered: set[str] = set()


def register(key: str, location: str) -> None:
    """Record that ``key``'s caches belong to the store at ``location`` (once per process and key)."""
    if key in _registered:
        return
    _registered.add(key)
    if not location.startswith(("http://", "https://")):
        location = os.path.abspath(location)
    root = _cache_dir()
    try:
        root.mkdir(parents=True, exist_ok=True)
        with ExclusiveLock(root / (REGISTRY_NAME + ".lock")):
            entries = _load(root)
            if entries.get(key, {}).get("location") == location:
                return
            entries[key] = {"location": location, "registered_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
            _save(root, entries)
    except OSError:
        pass  # an unwritable cache only costs recomputation later, never the answer


def _load(root: Path) -> dict[str, dict[str, Any]]:
    try:
        data = json.loads((root / REGISTRY_NAME).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _save(root: Path, entries: dict[str, dict[str, Any]]) -> None:
    tmp = root / f".{REGISTRY_NAME}.{os.getpid()}.tmp"
    tmp.write_text(json.dumps(entries, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, root / REGISTRY_NAME)


def _alive(key: str, location: str) -> bool:
    """Whether the store at ``location`` still holds the data ``key`` names (endpoints: assumed so)."""
    from htask.ontology import store

    if store.is_endpoint(location):
        return True
    build = store.current_build(Path(location))
    if build is None:
        return False
    try:
        return store_key(store.read_manifest(build)) == key
    except Exception:  # noqa: BLE001 - a damaged store's caches are worthless either way
        return False


def _size(path: Path) -> int:
    if path.is_dir():
        return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())
    return path.stat().st_size


@dataclass
class GarbageReport:
    kept: int = 0
    removed: list[str] = field(default_factory=list)
    freed_bytes: int = 0
    stores: list[str] = field(default_factory=list)  # locations whose caches are kept

    def to_json(self) -> dict[str, Any]:
        return {"kept": self.kept, "removed": self.removed, "freed_bytes": self.freed_bytes, "stores": self.stores}


def collect_garbage(*, dry_run: bool = False) -> GarbageReport:
    """Remove derived files whose store is gone or changed, and stale temporaries."""
    root = _cache_dir()
    report = GarbageReport()
    if not root.is_dir():
        return report
    with ExclusiveLock(root / (REGISTRY_NAME + ".lock")):
        entries = _load(root)
        alive = {key: entry for key, entry in entries.items() if _alive(key, str(entry.get("location", "")))}
        report.stores = sorted({str(e["location"]) for e in alive.values()})
        now = time.time()
        for folder in FOLDERS:
            paths = sorted((root / folder).glob("*")) if (root / folder).is_dir() else []
            superseded = _superseded([p for p in paths if ".tmp" not in p.name])
            for path in paths:
                stale_tmp = ".tmp" in path.name and now - path.stat().st_mtime > _STALE_TMP_S
                ours = path.suffix == ".npz" or (path.is_dir() and "@" in path.name)  # files, or array folders
                if ours and not stale_tmp and key_of(path) in alive and path not in superseded:
                    report.kept += 1
                    continue
                if not ours and not stale_tmp:
                    continue  # not ours to judge
                report.freed_bytes += _size(path)
                report.removed.append(str(path))
                if not dry_run:
                    remove(path)
        if not dry_run and alive != entries:
            _save(root, alive)
    return report
