"""WordNet's pointer graph as compact arrays, so neighbourhoods expand without a query per hop.

Expanding N(term) through Oxigraph costs one SPARQL query per hop and
frontier (about 9 ms each here), which kept one utterance against eight items
near 60 ms.  The graph those queries walk is small - 117,659 synsets and about
357,000 pointer edges, the lexical (sense-level) pointers already lifted to
their synsets exactly as :mod:`htask.ontology.neighbours` defines - so it is
read out of the store once, kept as arrays in the user's cache directory keyed
by the store's manifest, and loaded in tens of milliseconds afterwards.

The store stays the source of truth: the arrays are a derived cache, rebuilt
whenever the manifest (sources, checksums, counts) changes, written atomically,
and only used for local stores (SPARQL endpoints keep the query path).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from htask.ontology import vocab
from htask.ontology.cache import load_derived, read_arrays, write_arrays

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory

GRAPH_FORMAT = 1


@dataclass(frozen=True)
class SynsetGraph:
    """Outgoing pointer edges of every synset, in CSR form over synset IRIs."""

    iris: tuple[str, ...]
    index: dict[str, int]
    predicates: tuple[str, ...]
    indptr: np.ndarray  # int64, len(iris) + 1
    targets: np.ndarray  # int32 synset indexes
    kinds: np.ndarray  # uint8 indexes into predicates

    def edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        """(synset, predicate IRI, target synset) for every pointer leaving ``synsets``."""
        out: list[tuple[str, str, str]] = []
        iris, predicates = self.iris, self.predicates
        for s in synsets:
            i = self.index.get(s)
            if i is None:
                continue
            lo, hi = int(self.indptr[i]), int(self.indptr[i + 1])
            for t, k in zip(self.targets[lo:hi].tolist(), self.kinds[lo:hi].tolist()):
                out.append((s, predicates[k], iris[t]))
        return out


def build(memory: "SemanticMemory", synset_predicates: frozenset[str],
          sense_predicates: frozenset[str]) -> SynsetGraph:
    """Read the pointer graph out of a local store (about 10 s for WordNet 3.0)."""
    import pyoxigraph as ox

    db = memory.db
    pairs: dict[str, list[tuple[str, str]]] = {}
    for p in sorted(synset_predicates):
        for q in db.quads_for_pattern(None, ox.NamedNode(p), None, None):
            if isinstance(q.object, ox.NamedNode):
                pairs.setdefault(q.subject.value, []).append((p, q.object.value))
    synset_of = {q.subject.value: q.object.value
                 for q in db.quads_for_pattern(None, ox.NamedNode(vocab.P_SYNSET), None, None)}
    for p in sorted(sense_predicates):
        for q in db.quads_for_pattern(None, ox.NamedNode(p), None, None):
            s, o = synset_of.get(q.subject.value), synset_of.get(q.object.value)
            if s is not None and o is not None:
                pairs.setdefault(s, []).append((p, o))
    nodes = sorted(set(pairs) | {o for edges in pairs.values() for _, o in edges})
    index = {iri: i for i, iri in enumerate(nodes)}
    predicates = tuple(sorted(synset_predicates | sense_predicates))
    kind_of = {p: k for k, p in enumerate(predicates)}
    indptr = np.zeros(len(nodes) + 1, dtype=np.int64)
    targets: list[int] = []
    kinds: list[int] = []
    for i, iri in enumerate(nodes):
        for p, o in pairs.get(iri, ()):
            targets.append(index[o])
            kinds.append(kind_of[p])
        indptr[i + 1] = len(targets)
    return SynsetGraph(tuple(nodes), index, predicates, indptr,
                       np.asarray(targets, dtype=np.int32), np.asarray(kinds, dtype=np.uint8))


def cache_file(memory: "SemanticMemory") -> Path:
    return memory.derived_cache_file("neighbours", "synsets", GRAPH_FORMAT)


def _write(graph: SynsetGraph, path: Path) -> None:
    write_arrays(path, {"iris": np.array("\n".join(graph.iris)), "predicates": np.array("\n".join(graph.predicates)),
                        "indptr": graph.indptr, "targets": graph.targets, "kinds": graph.kinds})


def _read(path: Path) -> SynsetGraph | None:
    data = read_arrays(path, ("iris", "predicates", "indptr", "targets", "kinds"))
    if data is None:
        return None  # unreadable cache: rebuilt from the store
    iris = tuple(str(data["iris"]).split("\n"))
    predicates = tuple(str(data["predicates"]).split("\n"))
    graph = SynsetGraph(iris, {iri: i for i, iri in enumerate(iris)}, predicates,
                        data["indptr"], data["targets"], data["kinds"])
    return graph if len(graph.indptr) == len(iris) + 1 else None


def load(memory: "SemanticMemory", synset_predicates: frozenset[str],
         sense_predicates: frozenset[str]) -> SynsetGraph:
    """The graph of ``memory``: from the open store, the disk cache, or built from the store."""
    return load_derived(memory, lambda: cache_file(memory), _read,
                        lambda: build(memory, synset_predicates, sense_predicates), _write, name="synset.graph",
                        usable=lambda graph: set(graph.predicates) == synset_predicates | sense_predicates)
