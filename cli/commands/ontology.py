"""``htask ontology ...``: build, inspect and query the semantic memory store.

Results go to stdout (one JSON document with ``--json``); progress bars and
"building the store" notes go to stderr.  Heavy imports (rdflib, pyoxigraph,
NLTK) happen inside the commands.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from htask.cli.options import json_option, store_option
from htask.cli.output import emit_json, note, stdout
from htask.core.errors import InvalidInput, UsageError

ontology_app = typer.Typer(
    name="ontology",
    help="Build, inspect and query the semantic memory (WordNet 3.0 + ConceptNet).",
    no_args_is_help=True,
)


class _ProgressBar:
    """A rich progress bar on stderr, one task per build phase."""

    def __init__(self) -> None:
        from rich.progress import BarColumn, Progress, TaskProgressColumn, TextColumn, TimeElapsedColumn

        from htask.cli.output import stderr

        self._progress = Progress(
            TextColumn("{task.description:<10}"),
            BarColumn(),
            TaskProgressColumn(),
            TimeElapsedColumn(),
            console=stderr,
            transient=False,
        )
        self._tasks: dict[str, Any] = {}

    def __enter__(self) -> _ProgressBar:
        return self  # the bar appears with its first phase, so quick commands print nothing

    def __exit__(self, *exc: object) -> None:
        if self._tasks:
            self._progress.stop()

    def __call__(self, phase: str, done: float, total: float | None) -> None:
        task = self._tasks.get(phase)
        if task is None:
            if not self._tasks:
                self._progress.start()
            task = self._tasks[phase] = self._progress.add_task(phase, total=total)
        self._progress.update(task, completed=done, total=total)


def _local_store(store: str | None) -> Path:
    from htask.ontology import store as store_mod

    where = store_mod.resolve(store)
    if isinstance(where, str):
        raise UsageError("this command needs a store directory, not a SPARQL endpoint")
    return where


def _open(store: str | None):  # noqa: ANN202 - SemanticMemory, imported lazily
    from htask.ontology.store import open_memory

    with _ProgressBar() as bar:
        return open_memory(store, notify=note, progress=bar)


@ontology_app.command("build")
def build_command(
    conceptnet: Path | None = typer.Option(
        None, "--conceptnet", help="A ConceptNet 5 assertions file (.csv or .gz) to add to WordNet."
    ),
    store: str | None = store_option(),
    json_out: bool = json_option("Print the new store's manifest as JSON."),
) -> None:
    """Build the store from WordNet 3.0 (and a ConceptNet file); the old store stays until the new one is complete."""
    from htask.ontology import store as store_mod

    where = _local_store(store)
    note(f"building the semantic memory in {where}")
    with _ProgressBar() as bar:
        manifest = store_mod.build(where, conceptnet, progress=bar)
    if json_out:
        emit_json(manifest)
        return
    counts = manifest["counts"]
    stdout.print(
        f"built {where}: {counts['triples']:,} triples, {counts['synsets']:,} synsets, "
        f"{counts['lemmas']:,} lemmas, {counts['concepts']:,} concepts, "
        f"{counts['relationships']:,} relationships in {manifest['build_seconds']:.1f} s"
    )


def info_document(manifest: dict[str, Any], location: str) -> dict[str, Any]:
    """``htask ontology info --json``: our counts next to the paper's."""
    from htask.ontology.store import PAPER_FIGURES

    counts = manifest.get("counts", {})
    return {
        "store": location,
        "built_at": manifest.get("built_at"),
        "htask_version": manifest.get("htask_version"),
        "sources": manifest.get("sources", []),
        "counts": {
            key: {"store": counts.get(key), "paper": PAPER_FIGURES.get(key)}
            for key in ("synsets", "lemmas", "words", "concepts", "relationships", "relation_types", "triples")
        },
        "relations": counts.get("relations", {}),
    }


@ontology_app.command("info")
def info_command(
    store: str | None = store_option(),
    json_out: bool = json_option(),
) -> None:
    """Counts of synsets, lemmas, concepts and relations by type, next to the paper's figures."""
    memory = _open(store)
    doc = info_document(memory.manifest, memory.location)
    if json_out:
        emit_json(doc)
        return
    stdout.print(f"store      {doc['store']}  (built {doc['built_at']}, htask {doc['htask_version']})")
    for source in doc["sources"]:
        stdout.print(f"source     {source['kind']}: {source.get('path')}")
    stdout.print(f"{'':<16}{'this store':>14}{'paper':>14}")
    for key, pair in doc["counts"].items():
        ours = "-" if pair["store"] is None else f"{pair['store']:,}"
        paper = "-" if pair["paper"] is None else f"{pair['paper']:,}"
        stdout.print(f"{key:<16}{ours:>14}{paper:>14}")
    stdout.print("relations by type:")
    for key, count in doc["relations"].items():
        stdout.print(f"  {key:<34}{count:>10,}")


@ontology_app.command("query")
def query_command(
    sparql: str = typer.Argument(..., help="A SPARQL SELECT, ASK, CONSTRUCT or DESCRIBE query (read-only)."),
    store: str | None = store_option(),
    json_out: bool = json_option("Print the results as one JSON document."),
    limit: int = typer.Option(1000, "--limit", min=0, help="Print at most this many rows (0: all)."),
    allow_service: bool = typer.Option(
        False, "--allow-service", help="Allow SERVICE and FROM clauses, which fetch data from other endpoints."
    ),
) -> None:
    """Run a read-only SPARQL query against the store (no outbound requests unless --allow-service)."""
    from htask.ontology.sparql import check_read_only, run_read_only

    check_read_only(sparql, allow_service=allow_service)  # before a store is opened, or built
    memory = _open(store)
    result = run_read_only(memory, sparql, limit=limit or None, allow_service=allow_service)
    if json_out:
        emit_json(result.as_dict())
        return
    if result.kind == "ASK":
        stdout.print("true" if result.boolean else "false")
        return
    if result.kind == "SELECT":
        stdout.print("\t".join(result.variables))
    for row in result.rows:
        stdout.print("\t".join("" if v is None else v for v in row), markup=False)
    if result.truncated:
        note(f"(showing the first {len(result.rows)} rows; --limit 0 shows all)")


@ontology_app.command("check")
def check_command(
    store: str | None = store_option(),
    json_out: bool = json_option("Print the report as one JSON document."),
) -> None:
    """Verify the store against its manifest: the triple count and the sources' checksums."""
    from htask.core.errors import StoreError
    from htask.ontology import store as store_mod

    where = _local_store(store)
    report = store_mod.check(where)
    if json_out:
        emit_json(report)
    else:
        stdout.print(f"store      {report['store']}", markup=False)
        for entry in report["checks"]:
            state = "ok" if entry["ok"] else "FAILED"
            if entry["check"] == "triples":
                detail = f"{entry['found']:,} found, {entry['expected']} expected" + (
                    " (approximately: an older build)" if entry.get("approximate") else "")
            else:
                detail = entry.get("detail") or entry["path"]
                if entry.get("changed"):
                    detail += f" (changed: {', '.join(entry['changed'])})"
            stdout.print(f"{entry['check']:<20}{state:<8}{detail}", markup=False)
    if not report["ok"]:
        failed = ", ".join(e["check"] for e in report["checks"] if not e["ok"])
        raise StoreError(f"the store at {where} does not match its manifest ({failed}): {store_mod.DAMAGED_HINT}")
    note(f"the store at {where} matches its manifest")


@ontology_app.command("neighbours")
def neighbours_command(
    word: str = typer.Argument(..., help="The word whose neighbourhood to list."),
    pos: str | None = typer.Option(None, "--pos", help="Only senses of this part of speech: n, v, a, r."),
    store: str | None = store_option(),
    json_out: bool = json_option(),
) -> None:
    """List N(WORD), the neighbourhood the similarity scores compare (docs/semantic-memory.md)."""
    from htask.ontology.neighbours import POS_CODES, neighbourhood

    if pos is not None and pos.lower() not in POS_CODES:
        raise UsageError(f"--pos must be one of n, v, a, r (got {pos!r})")
    from htask.core.reading import clean_text

    word, replaced = clean_text(word)
    if replaced:
        note(f"htask: note: {replaced} undecodable byte(s) in the word replaced with U+FFFD")
    if not word.strip() or any(ord(c) < 32 for c in word):
        raise InvalidInput("give a word without control characters")
    memory = _open(store)
    result = neighbourhood(memory, word, pos)
    doc = result.as_dict()
    if json_out:
        emit_json(doc)
        return
    if not result.known:
        note(f"{result.word!r} is not in the semantic memory")
        return
    stdout.print(f"N({result.word}): {len(result)} nodes from {len(result.seeds)} seeds", markup=False)
    for node in doc["nodes"]:
        stdout.print(f"  {node['hop']}  {node['weight']:>6.2f}  {node['node']}", markup=False)


@ontology_app.command("fetch-conceptnet")
def fetch_command(
    url: str | None = typer.Option(None, "--url", help="Where to download from (default: the official 5.7.0 dump)."),
    output: Path | None = typer.Option(None, "--output", help="File to write (default: in the user cache dir)."),
    sha256: str | None = typer.Option(None, "--sha256", help="Expected sha256 of the whole file."),
) -> None:
    """Download the ConceptNet assertions dump: resumable, with progress and a checksum."""
    from htask.ontology import fetch

    with _ProgressBar() as bar:
        result = fetch.fetch(url or fetch.DEFAULT_URL, output, expected_sha256=sha256, progress=bar)
    stdout.print(f"{result.path}  sha256 {result.sha256}  ({result.size:,} bytes)", markup=False)
    stdout.print(f"next: htask ontology build --conceptnet {result.path}", markup=False)


def register(app: typer.Typer) -> None:
    app.add_typer(ontology_app, name="ontology")
