"""Locate, build and open the semantic memory store.

Layout of a store directory (``--store``, ``HTASK_STORE``, or the user cache dir)::

    <store>/current          symlink -> builds/<build id>   (the store readers open)
    <store>/builds/<id>/oxigraph/        the Oxigraph (RocksDB) database
    <store>/builds/<id>/manifest.json    sources, their sha256, counts, version, time
    <store>/builds/<id>/check.json       the database's exact triple count (``htask ontology check``)
    <store>/build.lock                   held while a build runs

A build writes a fresh ``builds/<id>`` and only then swaps ``current`` with one
``os.replace`` of a symlink, which is atomic: a build that fails or is
interrupted leaves ``current`` pointing at the previous, complete store.  The
previous build is kept (a reader may still have it open) and older ones are
removed.  Readers open the database read-only, so any number of processes can
read at once; nothing ever writes into a build that ``current`` names.

Bulk loading goes through pyoxigraph directly for speed; reading and querying
go through rdflib's API (:attr:`SemanticMemory.graph`) over oxrdflib.
"""

from __future__ import annotations

import itertools
import json
import os
import shutil
import time
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.core.errors import StoreError, UsageError
from htask.core.locking import ExclusiveLock
from htask.ontology import vocab

if TYPE_CHECKING:  # pragma: no cover
    import pyoxigraph
    import rdflib
    from htask.ontology import ppr
    from htask.ontology.triple_tap import PredicateTap

MANIFEST_NAME = "manifest.json"
CHECK_NAME = "check.json"  # the database's exact triple count, written after loading
FORMAT_VERSION = 2  # 2: sense tag counts (hs:count)
WORDNET_SYNSETS_TOTAL = 117_659  # for the progress bar only

# The paper's figures for its semantic memory, shown next to ours by `htask ontology info`.
PAPER_FIGURES = {
    "synsets": 117_659,
    "lemmas": 157_300,
    "concepts": 1_653_804,
    "relationships": 3_730_567,
    "relation_types": 54,
}

Progress = Callable[[str, float, float | None], None]
"""``progress(phase, done, total)``: a build's advance; ``total`` None when unknown."""


def is_endpoint(location: str | os.PathLike[str]) -> bool:
    """Whether ``--store`` names a SPARQL endpoint URL rather than a directory."""
    text = str(location)
    return text.startswith("http://") or text.startswith("https://")


def default_location() -> Path:
    """``HTASK_STORE``, else ``<user cache dir>/htask/store``."""
    explicit = os.environ.get("HTASK_STORE")
    if explicit:
        return Path(explicit)
    from htask.ontology.wordnet_source import cache_dir

    return cache_dir() / "store"


def resolve(location: str | os.PathLike[str] | None) -> str | Path:
    """The store a command uses: an endpoint URL (str) or a store directory (Path)."""
    if location is None or str(location) == "":
        return default_location()
    if is_endpoint(location):
        return str(location)
    text = str(location)
    if "://" in text:
        raise UsageError(f"--store {text}: not a folder or an http(s) SPARQL endpoint URL")
    return Path(location).expanduser()


def current_build(store_dir: Path) -> Path | None:
    """The complete build ``current`` names, or None when the store was never built."""
    link = store_dir / "current"
    try:
        if not link.is_symlink():
            return None  # missing, or a real folder that ``build`` replaces
        target = link.resolve(strict=True)
        if not (target / MANIFEST_NAME).is_file() or not (target / "oxigraph").is_dir():
            return None
    except (OSError, RuntimeError):  # a dangling link, a loop, a file where a folder should be
        return None
    return target


DAMAGED_HINT = "rebuild it with `htask ontology build`"


def damaged(where: Path | str, detail: str) -> StoreError:
    """The one message for a store that exists but cannot be used as it is."""
    detail = " ".join(str(detail).split())
    if len(detail) > 200:
        detail = detail[:197] + "..."
    return StoreError(f"the store at {where} is damaged ({detail}): {DAMAGED_HINT}")


def read_manifest(build_dir: Path) -> dict[str, Any]:
    path = build_dir / MANIFEST_NAME
    try:
        manifest = json.loads(path.read_bytes()[:MAX_MANIFEST_BYTES + 1].decode("utf-8"))
    except (OSError, ValueError) as exc:
        raise damaged(build_dir, f"its manifest is unreadable: {exc}") from exc
    if not isinstance(manifest, dict):
        raise damaged(build_dir, "its manifest is not a JSON object")
    return manifest


MAX_MANIFEST_BYTES = 10_000_000


# --------------------------------------------------------------------------- build


@dataclass
class BuildStats:
    """What a build loaded; becomes the manifest's ``counts``."""

    triples: int = 0
    synsets: int = 0
    senses: int = 0
    words: int = 0
    concepts: int = 0
    conceptnet_edges: int = 0
    relations: Counter[str] = field(default_factory=Counter)
    conceptnet: dict[str, Any] | None = None  # the ConceptNet reader's own counts

    def as_dict(self) -> dict[str, Any]:
        return {
            "triples": self.triples,
            "synsets": self.synsets,
            "lemmas": self.senses,
            "words": self.words,
            "concepts": self.concepts,
            "conceptnet_edges": self.conceptnet_edges,
            "relationships": sum(self.relations.values()),
            "relation_types": len(self.relations),
            "relations": dict(sorted(self.relations.items())),
        }


def _wordnet_lines(stats: BuildStats, progress: Progress | None, known_words: set[str]) -> Iterator[str]:
    from htask.ontology import wordnet_source

    counts = wordnet_source.WordNetCounts()
    if progress is not None:
        progress("WordNet", 0, WORDNET_SYNSETS_TOTAL)  # now: opening NLTK's reader takes seconds before synset 1
    for n, chunk in enumerate(wordnet_source.iter_ntriples(counts=counts, known_words=known_words), 1):
        if progress is not None and n % 5000 == 0:
            progress("WordNet", n, WORDNET_SYNSETS_TOTAL)
        yield chunk
    stats.triples += counts.triples
    stats.synsets += counts.synsets
    stats.senses += counts.senses
    stats.words += counts.words
    for key, count in counts.relations.items():
        stats.relations["wn:" + key] += count
    if progress is not None:
        progress("WordNet", counts.synsets, WORDNET_SYNSETS_TOTAL)


def _conceptnet_lines(path: Path, stats: BuildStats, progress: Progress | None, known_words: set[str]) -> Iterator[str]:
    from htask.ontology import conceptnet_source

    reader = conceptnet_source.ConceptNetReader(path)
    if progress is not None:
        progress("ConceptNet", 0, reader.total_bytes)
    for n, chunk in enumerate(reader.iter_ntriples(known_words=known_words), 1):
        if progress is not None and n % 20000 == 0:
            progress("ConceptNet", reader.bytes_read, reader.total_bytes)
        stats.triples += chunk.count("\n")
        yield chunk
    stats.concepts += reader.counts.concepts
    stats.words += reader.counts.new_words
    stats.conceptnet_edges += reader.counts.edges
    for relation, count in reader.counts.relations.items():
        stats.relations["cn:" + relation] += count
    stats.conceptnet = reader.counts.as_dict()
    if progress is not None:
        progress("ConceptNet", reader.total_bytes, reader.total_bytes)


def _sha256(path: Path) -> str:
    import hashlib

    digest = hashlib.sha256()
    with open(path, "rb") as fp:
        for block in iter(lambda: fp.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _conceptnet_source(path: Path) -> dict[str, Any]:
    """The manifest's record of a ConceptNet file: where it is, its sha256, and where it came from.

    A file made by ``htask ontology fetch-conceptnet`` has a ``.source.json``
    beside it (package, version, the archive's sha256, licence); it is copied
    as ``origin`` so that ``htask ontology info`` can name the data.
    """
    from htask.ontology.conceptnet4 import provenance_of

    source: dict[str, Any] = {"kind": "conceptnet", "path": str(path.resolve()), "sha256": _sha256(path)}
    origin = provenance_of(path)
    if origin is not None:
        source["origin"] = origin
    return source


def _htask_version() -> str:
    from importlib import metadata

    try:
        return metadata.version("htask")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a bare checkout
        return "unknown"


def build(
    store_dir: Path,
    conceptnet: Path | None = None,
    progress: Progress | None = None,
    *,
    only_if_missing: bool = False,
) -> dict[str, Any]:
    """Build WordNet (+ a ConceptNet assertions file) into ``store_dir`` atomically; return the manifest.

    A location that cannot be written (read-only, a file, below a file) is a
    :class:`StoreError` before any work; so is a build that fails part-way
    (a full disk), after its partial files are removed: the previous store is
    untouched.  Before swapping, ``current`` is repaired if it is a real
    folder or a broken link, and stray temporaries of killed builds go.
    A folder that holds anything but a store is refused untouched: a store
    never writes among a user's files.  ``only_if_missing`` (a first build on
    demand) returns the store another process finished while this one waited
    for the lock, instead of building it twice.
    """
    if conceptnet is not None and not Path(conceptnet).is_file():
        raise StoreError(f"ConceptNet file not found: {conceptnet}")
    store_dir = Path(store_dir)
    builds = store_dir / "builds"
    if store_dir.exists() and not store_dir.is_dir():
        raise StoreError(f"cannot build the store at {store_dir}: it is a file, not a folder "
                         "(choose a folder with --store or HTASK_STORE)")
    _refuse_foreign_folder(store_dir)
    try:
        store_dir.mkdir(parents=True, exist_ok=True)
        builds.mkdir(exist_ok=True)
        if not os.access(store_dir, os.W_OK | os.X_OK) or not os.access(builds, os.W_OK | os.X_OK):
            raise PermissionError(13, "Permission denied")
    except OSError as exc:
        raise StoreError(f"cannot build the store at {store_dir}: {exc.strerror or exc} "
                         "(choose a writable folder with --store or HTASK_STORE)") from None
    started = time.time()
    with ExclusiveLock(store_dir / "build.lock"):
        if only_if_missing and current_build(store_dir) is not None:
            return read_manifest(current_build(store_dir))  # another process built it while we waited
        build_id = time.strftime("%Y%m%dT%H%M%S", time.gmtime(started)) + f"-{os.getpid()}"
        tmp = builds / f".partial-{build_id}"
        final = builds / build_id
        shutil.rmtree(tmp, ignore_errors=True)
        from htask.ontology import ppr
        from htask.ontology.triple_tap import PredicateTap

        tap = PredicateTap(ppr.graph_predicates())
        made: list[ppr.WalkGraph] = []

        def graph_while_loading() -> None:
            try:
                if len(tap):
                    made.append(ppr.graph_from_pairs(tap.pairs))
            except Exception:  # noqa: BLE001 - the store is complete without it; made again after the swap
                made.clear()

        try:
            tmp.mkdir()
            manifest = _build_into(tmp, conceptnet, progress, started, tap, graph_while_loading)
            _record_stored_triples(tmp, manifest)
            os.replace(tmp, final)
            _swap_current(store_dir, final)
        except BaseException as exc:
            shutil.rmtree(tmp, ignore_errors=True)
            if final.exists() and current_build(store_dir) != final.resolve():
                shutil.rmtree(final, ignore_errors=True)  # moved into place, but never made current
            if isinstance(exc, (OSError, RuntimeError)) and not isinstance(exc, RecursionError):
                # RocksDB reports a full disk as RuntimeError("IO error: No space left on device ...").
                detail = " ".join(str(exc).split())[:200]
                raise StoreError(f"the build of the store at {store_dir} failed ({detail}); "
                                 "the previous store, if any, is unchanged") from exc
            raise
        _prune(store_dir)
        _prepare_walk_graph(store_dir, tap, made[0] if made else None)
    from htask.ontology.derived import collect_garbage

    collect_garbage()  # caches of stores that are gone; this one's stay if its data did not change
    return manifest


def _prepare_walk_graph(store_dir: Path, tap: PredicateTap, made: ppr.WalkGraph | None) -> None:
    """Write the new store's walk graph, made from the triples the build kept: no second pass over the store.

    ``made`` is the graph the writer made while Oxigraph loaded the last
    pieces; without it (it failed) the graph is made from the tap now.  The
    store is complete without it; a graph that cannot be written now is
    computed from the store when first needed.
    """
    from htask.ontology import ppr

    if not len(tap):
        return  # nothing flowed past it (a build whose loading was replaced, as tests do)
    try:
        ppr.load_graph(open_local(store_dir), tap.pairs, made)
    except OSError:
        pass


STORE_ENTRIES = ("current", "builds", "build.lock")
"""What a store folder holds (besides ``.current-*`` links of a swap in progress)."""


def _refuse_foreign_folder(store_dir: Path) -> None:
    try:
        entries = [p.name for p in store_dir.iterdir()] if store_dir.is_dir() else []
    except OSError:
        return  # unreadable: the writability check below says so
    foreign = [n for n in entries if n not in STORE_ENTRIES and not n.startswith(".current-")]
    if foreign:
        raise StoreError(f"{store_dir} holds other files ({', '.join(sorted(foreign)[:3])}"
                         f"{', ...' if len(foreign) > 3 else ''}): a store needs an empty folder or an existing store")


def _record_stored_triples(build_dir: Path, manifest: dict[str, Any]) -> None:
    """Write the database's exact triple count beside the manifest (``check.json``), for ``htask ontology check``.

    ``counts.triples`` counts what the sources produced (a few repeat); the
    store's own count after loading is what a later check can compare.  It is
    a file of its own so that the manifest stays identical to the copy in the
    graph (endpoints serve that copy).
    """
    import pyoxigraph as ox

    db = ox.Store.read_only(str(build_dir / "oxigraph"))
    try:
        count = len(db)
    finally:
        del db
    (build_dir / CHECK_NAME).write_text(json.dumps({"stored_triples": count}) + "\n", encoding="utf-8")


def _timed(phase: str, phases: dict[str, float], made: Iterator[bytes]) -> Iterator[bytes]:
    """``made``, noting in ``phases`` how long it took to write (its loading overlaps the next phase)."""
    t0 = time.time()
    yield from made
    phases[phase] = round(time.time() - t0, 2)


def _build_into(tmp: Path, conceptnet: Path | None, progress: Progress | None, started: float,
                tap: PredicateTap | None = None, after_sources: Callable[[], None] | None = None) -> dict[str, Any]:
    """The store's files in ``tmp``; ``tap`` sees every N-Triples chunk on its way into Oxigraph.

    ``after_sources`` runs in the writing thread once every source is written,
    while Oxigraph loads the last pieces (the walk graph is made there).
    """
    import pyoxigraph as ox

    from htask.ontology import bulk_loading, wordnet_source

    def flowing(chunks: Iterator[str]) -> Iterator[str]:
        return chunks if tap is None else tap.tapped(chunks)

    wn_root = wordnet_source.wordnet_root()
    sources: list[dict[str, Any]] = [
        {"kind": "wordnet", "version": "3.0", "path": str(wn_root), "sha256": wordnet_source.source_checksums(wn_root)}
    ]
    if conceptnet is not None:
        sources.append(_conceptnet_source(Path(conceptnet)))
    stats = BuildStats()
    db = ox.Store(str(tmp / "oxigraph"))
    words: set[str] = set()  # normalised words given a node so far, shared by both sources
    phases: dict[str, float] = {}
    try:
        # ConceptNet first: a corrupt or truncated file then fails the build in
        # seconds, not after the WordNet half.  One thread writes both sources'
        # pieces in that order while this one loads them (bulk_loading).
        made: list[Iterator[bytes]] = []
        if conceptnet is not None:
            made.append(_timed("conceptnet", phases, bulk_loading.pieces(
                flowing(_conceptnet_lines(Path(conceptnet), stats, progress, words)), per_piece=50_000)))
        made.append(_timed("wordnet", phases, bulk_loading.pieces(
            flowing(_wordnet_lines(stats, progress, words)), per_piece=12_000)))  # ~250k triples a piece
        if after_sources is not None:
            made.append(bulk_loading.then(after_sources))
        bulk_loading.load_overlapped(db, itertools.chain.from_iterable(made))
        if conceptnet is not None:
            sources[-1]["edges_kept"] = stats.conceptnet_edges
        manifest: dict[str, Any] = {
            "format": FORMAT_VERSION,
            "htask_version": _htask_version(),
            "built_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(started)),
            "build_seconds": round(time.time() - started, 2),
            "phase_seconds": phases,
            "sources": sources,
            "counts": stats.as_dict(),
        }
        if stats.conceptnet is not None:
            manifest["conceptnet"] = stats.conceptnet
        text = json.dumps(manifest, indent=2, sort_keys=False)
        # The manifest also lives in the graph, so an endpoint loaded from an export carries it.
        db.add(ox.Quad(ox.NamedNode(vocab.MANIFEST), ox.NamedNode(vocab.schema("manifestJson")), ox.Literal(text)))
        db.flush()
    finally:
        del db
    (tmp / MANIFEST_NAME).write_text(text + "\n", encoding="utf-8")
    return manifest


def _swap_current(store_dir: Path, final: Path) -> None:
    """Point ``current`` at ``final`` with one atomic rename (repairing a ``current`` that is a real folder)."""
    link = store_dir / "current"
    tmp_link = store_dir / f".current-{os.getpid()}"
    if tmp_link.is_symlink() or tmp_link.exists():
        tmp_link.unlink()
    if link.is_dir() and not link.is_symlink():
        # Not a store htask wrote (it always writes a link): set it aside, then drop it.
        aside = store_dir / "builds" / f".replaced-current-{os.getpid()}"
        os.replace(link, aside)
        shutil.rmtree(aside, ignore_errors=True)
    elif link.exists() and not link.is_symlink():
        link.unlink()  # a plain file named current
    os.symlink(os.path.relpath(final, store_dir), tmp_link)
    try:
        os.replace(tmp_link, link)
    except BaseException:
        tmp_link.unlink(missing_ok=True)
        raise


def _prune(store_dir: Path) -> None:
    """Keep the current build and the one before it (a reader may still have it open)."""
    current = current_build(store_dir)
    builds = sorted(
        (p for p in (store_dir / "builds").iterdir() if p.is_dir() and not p.name.startswith(".")),
        key=lambda p: p.stat().st_mtime,
    )
    keep = {current} | set(builds[-2:])
    for path in builds:
        if path not in keep:
            shutil.rmtree(path, ignore_errors=True)
    for pattern in (".partial-*", ".replaced-current-*"):
        for path in (store_dir / "builds").glob(pattern):
            # Left by a build that was killed; it holds the lock no more (we hold it now).
            shutil.rmtree(path, ignore_errors=True)
    for path in store_dir.glob(".current-*"):
        if path.is_symlink():  # a swap killed between its two steps
            path.unlink(missing_ok=True)


# --------------------------------------------------------------------------- open


@dataclass
class SemanticMemory:
    """An open store: rdflib's API for reading, plus pyoxigraph's for fast pattern lookups.

    ``db`` is None for a SPARQL endpoint; code that wants speed checks it and
    falls back to SPARQL through ``graph`` otherwise.  A local store's rdflib
    view is made on first use: importing rdflib's SPARQL machinery (through
    oxrdflib) costs a fifth of a second, and a remark's analysis and scoring
    read through ``db`` alone.
    """

    location: str
    manifest: dict[str, Any]
    db: pyoxigraph.Store | None = None
    cache: dict[Any, Any] = field(default_factory=dict)
    rdf: rdflib.Graph | None = None
    """rdflib's view (an endpoint's, or one made on first use of :attr:`graph`)."""
    _derived_key: str | None = field(default=None, repr=False, compare=False)
    """:func:`htask.ontology.derived.store_key` of this store's manifest, computed on first use."""

    @property
    def graph(self) -> rdflib.Graph:
        """The store through rdflib's API (over oxrdflib for a local store)."""
        if self.rdf is None:
            if self.db is None:
                raise StoreError(f"{self.location}: no rdflib view and no database")
            self.rdf = rdflib_view(self.db)
        return self.rdf

    @property
    def is_endpoint(self) -> bool:
        return self.db is None

    def query(self, sparql: str, bindings: dict[str, Any] | None = None) -> Any:
        """Run a read-only SPARQL query with values bound by rdflib (never pasted into the text)."""
        return self.graph.query(sparql, initBindings=bindings or {})

    def derived_cache_file(self, folder: str, stem: str, format_version: int) -> Path:
        """Where a cache derived from this store lives (:mod:`htask.ontology.derived`).

        Its name carries the store's key (the manifest's sources and counts)
        and the cache's own format version, so a rebuilt or different store
        never reads another's cache; the store itself stays the source of
        truth, and ``htask ontology gc`` prunes what no store needs.
        """
        from htask.ontology import derived

        if self._derived_key is None:  # a hash of the manifest: once per open store, not once per lookup
            self._derived_key = derived.store_key(self.manifest, self.location if self.is_endpoint else None)
        derived.register(self._derived_key, self.location)
        return derived.cache_path(folder, stem, self._derived_key, format_version)


def _existing_build(store_dir: Path) -> Path:
    """The build ``current`` names; StoreError saying whether the store is missing or damaged."""
    build_dir = current_build(store_dir)
    if build_dir is not None:
        return build_dir
    link = store_dir / "current"
    if link.is_symlink() or link.exists():
        raise damaged(store_dir, "`current` does not name a complete build")
    raise StoreError(f"no semantic memory store at {store_dir} (run `htask ontology build`)")


def rdflib_view(db: pyoxigraph.Store) -> rdflib.Graph:
    """An Oxigraph database as an rdflib graph (oxrdflib), on the default graph.

    The default graph's identifier, so rdflib's queries run on the data, not on
    an empty named graph.
    """
    import rdflib
    from oxrdflib import OxigraphStore
    from rdflib.graph import DATASET_DEFAULT_GRAPH_ID

    return rdflib.Graph(store=OxigraphStore(store=db), identifier=DATASET_DEFAULT_GRAPH_ID)


def open_local(store_dir: Path) -> SemanticMemory:
    """Open a built store read-only; StoreError when it is missing or unreadable."""
    import pyoxigraph as ox

    build_dir = _existing_build(store_dir)
    manifest = read_manifest(build_dir)
    try:
        db = ox.Store.read_only(str(build_dir / "oxigraph"))
    except (OSError, RuntimeError, ValueError) as exc:  # RocksDB: "Corruption: ...", "IO error: ..."
        raise damaged(store_dir, str(exc)) from exc
    memory = SemanticMemory(location=str(store_dir), manifest=manifest, db=db)
    from htask.ontology import lexicon

    lexicon.share(memory)  # WordNet questions of this process are answered from the store from now on
    return memory


def build_default(
    store_dir: Path,
    progress: Progress | None = None,
    notify: Callable[[str], None] | None = None,
    *,
    only_if_missing: bool = False,
) -> dict[str, Any]:
    """Build the default store: WordNet 3.0 + ConceptNet 4, fetched from the package index if not cached."""
    from htask.ontology import conceptnet4

    data = conceptnet4.ensure(progress=progress, notify=notify)
    return build(store_dir, data.path, progress=progress, only_if_missing=only_if_missing)


def _rebuildable_by_default(manifest: dict[str, Any]) -> bool:
    """Whether a store's sources are the default ones, so it can be rebuilt without asking."""
    kinds = [s.get("kind") for s in manifest.get("sources", [])]
    conceptnet = [s for s in manifest.get("sources", []) if s.get("kind") == "conceptnet"]
    return kinds == ["wordnet", "conceptnet"] and all("origin" in s for s in conceptnet)


def open_memory(
    location: str | os.PathLike[str] | None = None,
    *,
    build_if_missing: bool = True,
    notify: Callable[[str], None] | None = None,
    progress: Progress | None = None,
) -> SemanticMemory:
    """Open the store a command should use, building the default one first if it is missing.

    The default store is WordNet + ConceptNet 4 (:func:`build_default`), and
    only the default location (``HTASK_STORE``, else the user cache) is built
    on demand; an explicit ``location`` must already hold a store.
    ``notify`` receives the one-line messages saying a build or fetch is
    starting (the CLI sends them to stderr); an endpoint URL is opened as a
    SPARQL store.
    """
    where = resolve(location)
    if isinstance(where, str):
        from htask.ontology.endpoint import open_endpoint

        return open_endpoint(where)
    existing = current_build(where)
    if existing is None:
        if not build_if_missing:
            raise StoreError(f"no semantic memory store at {where} (run `htask ontology build`)")
        if location is not None and str(location) != "" and where != default_location():
            # Only the default location is built on demand: a mistyped --store must
            # not become a 300 MB store wherever it points.
            raise StoreError(f"no semantic memory store at {where}: build one there with "
                             f"`htask ontology build --store {where}`, or leave out --store for the default")
        if notify is not None:
            notify(f"no semantic memory store at {where}; building it from WordNet and ConceptNet 4 "
                   "(about two minutes, once)...")
        build_default(where, progress=progress, notify=notify, only_if_missing=True)
    else:
        manifest = read_manifest(existing)
        if manifest.get("format") != FORMAT_VERSION:
            # An older layout lacks what scoring reads (format 2 added sense
            # counts), so it would score silently worse: rebuild or refuse.
            wordnet_only = ([s.get("kind") for s in manifest.get("sources", [])] == ["wordnet"]
                            and "conceptnet" not in manifest)
            if not build_if_missing or not (wordnet_only or _rebuildable_by_default(manifest)):
                raise StoreError(
                    f"the store at {where} has format {manifest.get('format')}, this htask needs "
                    f"{FORMAT_VERSION}: rebuild it with `htask ontology build"
                    f"{' --conceptnet FILE' if 'conceptnet' in manifest else ''}`")
            if notify is not None:
                notify(f"the store at {where} has an older format; rebuilding it (about two minutes)...")
            if wordnet_only:
                build(where, None, progress=progress)
            else:
                build_default(where, progress=progress, notify=notify)
    return open_local(where)


# --------------------------------------------------------------------------- check


def check(store_dir: Path) -> dict[str, Any]:
    """Verify the store at ``store_dir`` against its manifest: triple count and source checksums.

    Returns a report (``ok`` and one entry per check); a store that cannot be
    opened or counted at all is a :class:`StoreError` saying it is damaged.
    Reading every key for the count also makes RocksDB verify the block
    checksums of one full index.  A source that is no longer on disk is
    reported as not checked, not as a failure: the store does not need it.
    """
    import pyoxigraph as ox

    store_dir = Path(store_dir)
    build_dir = _existing_build(store_dir)
    manifest = read_manifest(build_dir)
    checks: list[dict[str, Any]] = []
    try:
        db = ox.Store.read_only(str(build_dir / "oxigraph"))
        found = len(db)
        del db
    except (OSError, RuntimeError, ValueError) as exc:
        raise damaged(store_dir, str(exc)) from exc
    exact = _stored_triples(build_dir)
    counted = (manifest.get("counts") or {}).get("triples")
    if isinstance(exact, int):
        checks.append({"check": "triples", "expected": exact, "found": found, "ok": found == exact})
    elif isinstance(counted, int):
        # Older builds recorded only what the sources produced (a few repeat) plus the manifest triple.
        ok = counted * 0.999 <= found <= counted + 1
        checks.append({"check": "triples", "expected": counted, "found": found, "ok": ok, "approximate": True})
    else:
        checks.append({"check": "triples", "expected": None, "found": found, "ok": False})
    for source in manifest.get("sources") or []:
        checks.append(_check_source(source))
    return {"store": str(store_dir), "build": str(build_dir), "ok": all(c["ok"] for c in checks), "checks": checks}


def _stored_triples(build_dir: Path) -> int | None:
    try:
        value = json.loads((build_dir / CHECK_NAME).read_bytes()[:10_000].decode("utf-8")).get("stored_triples")
    except (OSError, ValueError, AttributeError):
        return None
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def _check_source(source: dict[str, Any]) -> dict[str, Any]:
    kind = str(source.get("kind"))
    path = Path(str(source.get("path")))
    expected = source.get("sha256")
    entry: dict[str, Any] = {"check": f"{kind} source", "path": str(path)}
    try:
        if kind == "wordnet" and isinstance(expected, dict):
            from htask.ontology import wordnet_source

            found = wordnet_source.source_checksums(path)
            changed = sorted(name for name, digest in expected.items() if found.get(name) != digest)
            entry.update(ok=not changed, changed=changed)
        elif isinstance(expected, str):
            entry.update(ok=_sha256(path) == expected)
        else:
            entry.update(ok=False, detail="the manifest has no checksum for it")
    except OSError as exc:
        entry.update(ok=True, checked=False, detail=f"not checked: {exc.strerror or exc}")
    return entry
