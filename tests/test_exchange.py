"""``htask ontology export`` and ``htask ontology serve``: the store in standard forms."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from htask.ontology import store, vocab
from htask.ontology.endpoint import open_endpoint
from htask.ontology.neighbours import neighbourhood

TRIPLES = [
    (vocab.WN + "tea.n.01", vocab.RDFS_LABEL, '"tea"@en'),
    (vocab.WN + "tea.n.01", vocab.P_POS, '"n"'),
    (vocab.CN_CONCEPT_EN + "tea", vocab.CN_REL + "IsA", vocab.CN_CONCEPT_EN + "drink"),
    (vocab.WORD + "caf%C3%A9", vocab.RDFS_LABEL, '"café"'),
]


def _tiny_store(root: Path) -> Path:
    """A store directory in the documented layout (builds/<id>, manifest, current) holding TRIPLES."""
    import pyoxigraph as ox

    build = root / "builds" / "b1"
    build.mkdir(parents=True)
    text = "".join(f"<{s}> <{p}> {o if o.startswith(chr(34)) else '<' + o + '>'} .\n" for s, p, o in TRIPLES)
    db = ox.Store(str(build / "oxigraph"))
    db.bulk_load(text.encode(), ox.RdfFormat.N_TRIPLES)
    db.flush()
    del db
    manifest = {"format": store.FORMAT_VERSION, "sources": [{"kind": "wordnet"}], "counts": {"triples": len(TRIPLES)}}
    (build / store.MANIFEST_NAME).write_text(json.dumps(manifest))
    os.symlink(os.path.relpath(build, root), root / "current")
    return root


def _parsed(data: bytes, form: str) -> set[tuple[str, str, str]]:
    import pyoxigraph as ox

    rdf = ox.RdfFormat.TURTLE if form == "turtle" else ox.RdfFormat.N_TRIPLES
    return {(str(t.subject), str(t.predicate), str(t.object)) for t in ox.parse(data, rdf)}


@pytest.mark.parametrize("form", ["turtle", "ntriples"])
def test_export_round_trips(cli, tmp_path: Path, form: str) -> None:  # noqa: ANN001
    location = _tiny_store(tmp_path / "s")
    out = tmp_path / f"store.{form}"
    result = cli("ontology", "export", "--format", form, "--output", out, "--store", location)
    assert result.code == 0, result.stderr
    exported = _parsed(out.read_bytes(), form)
    assert len(exported) == len(TRIPLES)
    assert any("café" in o for _, _, o in exported)
    if form == "turtle":
        assert b"@prefix cn: <http://conceptnet.io/c/en/>" in out.read_bytes()
    assert not list(tmp_path.glob("*.part"))


def test_export_to_stdout_and_bad_paths(cli, tmp_path: Path) -> None:  # noqa: ANN001
    location = _tiny_store(tmp_path / "s")
    result = cli("ontology", "export", "--format", "ntriples", "--store", location)
    assert result.code == 0 and len(_parsed(result.stdout.encode(), "ntriples")) == len(TRIPLES)
    bad = cli("ontology", "export", "--output", tmp_path / "missing" / "x.ttl", "--store", location)
    assert bad.code == 2 and "Traceback" not in bad.stderr and "does not exist" in bad.stderr
    assert not (tmp_path / "missing").exists()
    bind = cli("ontology", "serve", "--bind", "nonsense", "--store", location)
    assert bind.code == 2 and "HOST:PORT" in bind.stderr


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serve(location: Path) -> tuple[subprocess.Popen[bytes], str]:
    port = _free_port()
    htask = Path(sys.executable).with_name("htask")
    server = subprocess.Popen([str(htask), "ontology", "serve", "--store", str(location), "--bind", f"127.0.0.1:{port}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while True:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                return server, f"http://127.0.0.1:{port}/query"
        except OSError:
            if time.time() > deadline or server.poll() is not None:
                server.kill()
                raise RuntimeError(f"htask ontology serve did not start: {server.stderr.read().decode()}")
            time.sleep(0.1)


def _stop(server: subprocess.Popen[bytes], url: str) -> None:
    """SIGTERM, which a process in the background does not ignore (it ignores Ctrl-C); htask must stop the
    oxigraph server it started, so the port refuses connections afterwards."""
    server.send_signal(signal.SIGTERM)
    try:
        assert server.wait(timeout=20) == 130
        assert server.stderr is not None and "terminated (SIGTERM)" in server.stderr.read().decode()
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()
    port = int(url.split(":")[2].split("/")[0])
    with pytest.raises(OSError):
        socket.create_connection(("127.0.0.1", port), timeout=2).close()


def test_serve_answers_sparql_read_only(tmp_path: Path) -> None:
    location = _tiny_store(tmp_path / "s")
    server, url = _serve(location)
    try:
        remote = open_endpoint(url)
        rows = list(remote.query("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }"))
        assert int(rows[0][0]) == len(TRIPLES)
        import urllib.error
        import urllib.request

        update = urllib.request.Request(url.replace("/query", "/update"), data=b"update=DROP ALL", method="POST",
                                        headers={"Content-Type": "application/x-www-form-urlencoded"})
        with pytest.raises(urllib.error.HTTPError):
            urllib.request.urlopen(update, timeout=10)
        assert int(list(remote.query("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }"))[0][0]) == len(TRIPLES)
    finally:
        _stop(server, url)


@pytest.mark.slow
def test_served_store_gives_the_local_neighbourhoods(wordnet_store: Path) -> None:
    server, url = _serve(wordnet_store)
    try:
        remote, local = open_endpoint(url), store.open_local(wordnet_store)
        assert remote.manifest == local.manifest
        for word in ("thirst", "teapot"):
            assert neighbourhood(remote, word).nodes == neighbourhood(local, word).nodes
    finally:
        _stop(server, url)
