"""The store in standard forms: an RDF export, and a read-only SPARQL endpoint.

Both go through Oxigraph itself rather than through rdflib: pyoxigraph's
serialisers stream millions of triples in Rust (rdflib would hold them all as
Python objects), and the ``oxigraph`` wheel ships a real SPARQL 1.1 server that
opens the very database a build wrote, read-only.
"""

from __future__ import annotations

import shutil
import sys
from enum import Enum
from pathlib import Path
from typing import IO

from htask.core.errors import StoreError, Terminated, UsageError
from htask.ontology import vocab

PREFIXES = {
    "hs": vocab.SCHEMA,
    "wn": vocab.WN,
    "wnsense": vocab.WN_SENSE,
    "word": vocab.WORD,
    "wnrel": vocab.WN_REL,
    "edge": vocab.EDGE,
    "cn": vocab.CN_CONCEPT_EN,
    "cnrel": vocab.CN_REL,
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "skos": "http://www.w3.org/2004/02/skos/core#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
}
"""Prefixes a Turtle export declares, so that the file reads like the docs' tables."""

DEFAULT_BIND = "127.0.0.1:7878"


class ExportFormat(str, Enum):
    turtle = "turtle"
    ntriples = "ntriples"


def export(build_dir: Path, form: ExportFormat, output: Path | IO[bytes]) -> None:
    """Write the store's default graph as Turtle or N-Triples to a path (atomically) or a binary stream."""
    import pyoxigraph as ox

    rdf_format = ox.RdfFormat.TURTLE if form is ExportFormat.turtle else ox.RdfFormat.N_TRIPLES
    prefixes = PREFIXES if form is ExportFormat.turtle else None
    try:
        db = ox.Store.read_only(str(build_dir / "oxigraph"))
    except OSError as exc:
        raise StoreError(f"cannot open the store at {build_dir}: {exc}") from exc
    if not isinstance(output, Path):
        db.dump(output, rdf_format, from_graph=ox.DefaultGraph(), prefixes=prefixes)
        return
    from htask.core.writing import atomic_output

    with atomic_output(output, "the export") as stream:  # whole or not at all
        stream.flush()
        db.dump(stream.buffer, rdf_format, from_graph=ox.DefaultGraph(), prefixes=prefixes)


def oxigraph_binary() -> str:
    """The ``oxigraph`` server executable of this environment (the ``oxigraph`` wheel)."""
    beside = Path(sys.executable).with_name("oxigraph")
    if beside.exists():
        return str(beside)
    found = shutil.which("oxigraph")
    if found is None:
        raise StoreError("the oxigraph server is not installed (pip install oxigraph)")
    return found


def run_server(command: list[str], stop_wait_s: float = 10.0) -> int:
    """Run the server ``command`` until it exits (its status is returned) or this process is interrupted
    (KeyboardInterrupt) or terminated (:class:`~htask.core.errors.Terminated`); then stop it first.

    Why not ``subprocess.call``: it kills the child only when Python raises in
    its wait, and a process started in the background ignores Ctrl-C, while
    SIGTERM (``kill PID``, a supervisor) ends Python without any cleanup.
    Either way the server was orphaned and kept its port.  Here SIGTERM
    raises too, and the server is always stopped before this returns.
    """
    import signal
    import subprocess

    def terminated(signum: int, frame: object) -> None:
        raise Terminated("terminated (SIGTERM); the SPARQL server was stopped")

    server = subprocess.Popen(command)
    previous = signal.signal(signal.SIGTERM, terminated)
    try:
        return server.wait()
    finally:
        signal.signal(signal.SIGTERM, previous)
        if server.poll() is None:
            server.terminate()
            try:
                server.wait(timeout=stop_wait_s)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait()


def serve_command(build_dir: Path, bind: str = DEFAULT_BIND) -> list[str]:
    """The command line of a read-only SPARQL server on a built store; its query URL is ``http://BIND/query``."""
    host, _, port = bind.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise UsageError(f"--bind takes HOST:PORT, e.g. {DEFAULT_BIND}; got {bind!r}")
    return [oxigraph_binary(), "serve-read-only", "--location", str(build_dir / "oxigraph"), "--bind", bind]
