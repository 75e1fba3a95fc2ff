"""A semantic memory behind a SPARQL endpoint (``--store http://host:port/query``).

The endpoint is read through rdflib's ``SPARQLStore``, so every caller keeps
using ``memory.graph``; neighbourhoods switch to their SPARQL form (see
:class:`htask.ontology.store_access.EndpointAccess`).  Any SPARQL 1.1 server with
the store's data works; ``oxigraph serve-read-only --location <build>/oxigraph``
serves a local store as it is, and :func:`export_for` writes the part of a store
that given words' neighbourhoods read, for loading into a fresh server.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core.errors import StoreError
from htask.ontology import vocab
from htask.ontology.store_access import local_db

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.neighbours import NeighbourhoodSpec
    from htask.ontology.store import SemanticMemory


def open_endpoint(url: str, timeout: float = 30.0) -> SemanticMemory:
    """Connect to a SPARQL endpoint and read the store manifest it holds."""
    import rdflib
    from rdflib.graph import DATASET_DEFAULT_GRAPH_ID
    from rdflib.plugins.stores.sparqlstore import SPARQLStore

    from htask.ontology.store import SemanticMemory

    store = SPARQLStore(query_endpoint=url, returnFormat="json", method="POST", timeout=timeout)
    graph = rdflib.Graph(store=store, identifier=DATASET_DEFAULT_GRAPH_ID)
    # Query the endpoint's own default graph: without this rdflib sends the
    # graph's identifier as default-graph-uri, and the server answers from an empty graph.
    graph.default_union = True
    memory = SemanticMemory(location=url, manifest={}, db=None, rdf=graph)
    query = f"SELECT ?m ?json WHERE {{ ?m <{vocab.schema('manifestJson')}> ?json }}"
    try:
        rows = list(memory.query(query, {"m": rdflib.URIRef(vocab.MANIFEST)}))
    except Exception as exc:  # urllib/HTTP errors, bad responses: all mean "not usable"
        raise StoreError(f"cannot query the SPARQL endpoint {url}: {exc}") from exc
    if rows:
        try:
            memory.manifest = json.loads(str(rows[0].json))
        except ValueError:
            memory.manifest = {}
    return memory


def export_for(
    memory: SemanticMemory, words: Iterable[str], out: Path, spec: NeighbourhoodSpec | None = None
) -> int:
    """Write, as N-Triples, every triple the neighbourhoods of ``words`` read; return the count.

    An endpoint loaded with this file gives the same neighbourhoods for those
    words as the full store: the words' sense nodes, every reached node's own
    triples, the senses of reached synsets and the synsets their lexical
    pointers reach, ConceptNet edges into reached concepts, their weight nodes,
    and the manifest.
    """
    import pyoxigraph as ox

    from htask.ontology import neighbours

    db = local_db(memory)
    if db is None:
        raise StoreError("export needs a local store")
    spec = spec or neighbours.DEFAULT_SPEC
    n = ox.NamedNode
    p_word, p_synset = n(vocab.P_WORD), n(vocab.P_SYNSET)
    subjects: set[str] = {vocab.MANIFEST}
    objects: set[str] = set()
    for word in words:
        result = neighbours.neighbourhood(memory, word, None, spec)
        w = vocab.word(result.word)
        subjects.add(w)
        subjects.update(q.subject.value for q in db.quads_for_pattern(None, p_word, n(w), None))
        for node in result.hops:
            subjects.add(node)
            if node.startswith(vocab.CN_CONCEPT_EN):
                objects.add(node)
                for pred in (vocab.P_EDGE_SUBJECT, vocab.P_EDGE_OBJECT):
                    subjects.update(q.subject.value for q in db.quads_for_pattern(None, n(pred), n(node), None))
            else:
                for sq in db.quads_for_pattern(None, p_synset, n(node), None):
                    subjects.add(sq.subject.value)
                    for q in db.quads_for_pattern(sq.subject, None, None, None):
                        if q.object.value.startswith(vocab.WN_SENSE):
                            subjects.add(q.object.value)
    count = 0
    seen: set[str] = set()
    with open(out, "w", encoding="utf-8") as fp:
        for iri in sorted(subjects):
            for q in db.quads_for_pattern(n(iri), None, None, None):
                line = f"{q.subject} {q.predicate} {q.object} .\n"
                if line not in seen:
                    seen.add(line)
                    fp.write(line)
                    count += 1
        for iri in sorted(objects):
            for q in db.quads_for_pattern(None, None, n(iri), None):
                line = f"{q.subject} {q.predicate} {q.object} .\n"
                if line not in seen:
                    seen.add(line)
                    fp.write(line)
                    count += 1
    return count
