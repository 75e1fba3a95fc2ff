"""``--store URL``: a real ``oxigraph serve`` on 127.0.0.1 gives the local store's neighbourhoods and scores."""

from __future__ import annotations

import socket
import subprocess
import time
from pathlib import Path

import pytest

from htask.ontology import store
from htask.ontology.endpoint import export_for, open_endpoint
from htask.ontology.neighbours import neighbourhood

pytestmark = pytest.mark.slow

WORDS = ("thirst", "drink", "tea", "cup", "sugar")


def _oxigraph() -> str:
    from htask.core.errors import StoreError
    from htask.ontology.exchange import oxigraph_binary

    try:
        return oxigraph_binary()
    except StoreError:
        pytest.skip("the oxigraph server (pip install oxigraph) is not installed")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def endpoint(wordnet_store: Path, tmp_path_factory: pytest.TempPathFactory):  # noqa: ANN201
    """An ``oxigraph serve-read-only`` loaded with the part of the store the test words read."""
    work = tmp_path_factory.mktemp("endpoint")
    local = store.open_local(wordnet_store)
    data = work / "subset.nt"
    assert export_for(local, WORDS, data) > 100
    binary = _oxigraph()
    subprocess.run([binary, "load", "--location", str(work / "db"), "--file", str(data)], check=True, capture_output=True)
    port = _free_port()
    server = subprocess.Popen(
        [binary, "serve-read-only", "--location", str(work / "db"), "--bind", f"127.0.0.1:{port}"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    url = f"http://127.0.0.1:{port}/query"
    try:
        deadline = time.time() + 30
        while True:
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                    break
            except OSError:
                if time.time() > deadline or server.poll() is not None:
                    raise RuntimeError("oxigraph serve did not start")
                time.sleep(0.1)
        yield local, url
    finally:
        server.terminate()
        server.wait(timeout=10)


def _jaccard(a: frozenset[str], b: frozenset[str]) -> float:
    return len(a & b) / len(a | b) if a | b else 0.0


def test_endpoint_neighbourhoods_and_scores_equal_the_local_store(endpoint) -> None:  # noqa: ANN001
    local, url = endpoint
    remote = open_endpoint(url)
    assert remote.is_endpoint and remote.manifest == local.manifest
    for word in WORDS:
        a, b = neighbourhood(local, word), neighbourhood(remote, word)
        assert a.known and a.hops == b.hops and a.weights == b.weights
    for word in ("thirst", "drink"):
        for item in ("tea", "cup", "sugar"):
            here = _jaccard(neighbourhood(local, word).nodes, neighbourhood(local, item).nodes)
            there = _jaccard(neighbourhood(remote, word).nodes, neighbourhood(remote, item).nodes)
            assert here == there
    assert not neighbourhood(remote, 'tea" } DROP ALL { "').known


def test_cli_takes_an_endpoint_url(cli, endpoint) -> None:  # noqa: ANN001
    import json

    _local, url = endpoint
    result = cli("ontology", "neighbours", "tea", "--store", url, "--json")
    assert result.code == 0, result.stderr
    assert "tea.n.01" in {n["node"] for n in json.loads(result.stdout)["nodes"]}
    result = cli("ontology", "query", "ASK { ?s ?p ?o }", "--store", url)
    assert result.code == 0 and result.stdout.strip() == "true"


def test_an_unreachable_endpoint_is_a_store_error(cli) -> None:  # noqa: ANN001
    result = cli("ontology", "info", "--store", f"http://127.0.0.1:{_free_port()}/query")
    assert result.code == 1 and "cannot query the SPARQL endpoint" in result.stderr


def test_ppr_over_the_endpoint_equals_ppr_over_a_local_store_of_the_same_triples(
        endpoint, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:  # noqa: ANN001
    """The default measure works on ``--store URL``: its walk graph is read through SPARQL."""
    import pyoxigraph as ox

    from htask.ontology.similarity import Scorer
    from htask.ontology.store import SemanticMemory

    local, url = endpoint
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path / "cache"))  # fresh derived caches for both
    data = tmp_path / "subset.nt"
    export_for(local, WORDS, data)
    db = ox.Store(str(tmp_path / "db"))
    db.bulk_load(path=str(data), format=ox.RdfFormat.N_TRIPLES)
    same = SemanticMemory(str(tmp_path / "db"), local.manifest, db)
    words, items = ["thirst", "drink"], ["tea", "cup", "sugar"]
    here = Scorer(same, "ppr").table(words, items).to_json()
    there = Scorer(open_endpoint(url), "ppr").table(words, items).to_json()
    assert [r["best"] for r in here["rows"]] == [r["best"] for r in there["rows"]]
    for a, b in zip(here["rows"], there["rows"]):
        assert a["scores"] == pytest.approx(b["scores"], rel=1e-6)
    assert any(v for r in there["rows"] for v in r["scores"].values())


def test_objects_of_a_node_are_the_same_from_the_endpoint(endpoint) -> None:  # noqa: ANN001
    from htask.ontology import vocab
    from htask.ontology.store_access import access

    local, url = endpoint
    remote = open_endpoint(url)
    hypernym = vocab.wordnet_relation("hypernym")
    here = access(local).objects(vocab.synset("tea.n.01"), hypernym)
    assert here and access(remote).objects(vocab.synset("tea.n.01"), hypernym) == here
