"""One store-access layer: the semantic memory read the same way from a local store or a SPARQL endpoint.

A local store answers with pyoxigraph quad patterns (microseconds, no SPARQL
parsing; synset pointers from :mod:`htask.ontology.synset_graph`'s arrays); an
endpoint (``--store http://...``, :mod:`htask.ontology.endpoint`) answers the
same lookups as SPARQL through rdflib.  :func:`access` is the one place that
chooses; the neighbourhoods (:mod:`htask.ontology.neighbours`) and the walk
graph (:mod:`htask.ontology.ppr`) read through it and never ask which store
they have.  Readers that need more of a local store than these lookups
(explanations, exports) get it from :func:`local_db`, and say so when there is
none.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Any, Protocol

from htask.ontology import relations, vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory


SYNSET_POINTERS = frozenset(
    r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "synset"
)
SENSE_POINTERS = frozenset(
    r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "sense"
)


def _iri_list(iris: frozenset[str]) -> str:
    return ", ".join(f"<{i}>" for i in sorted(iris))


# %VALUES% is replaced by IRIs serialised by pyoxigraph (NamedNode.__str__), never by user text.
_SYNSET_EDGE_QUERY = f"""SELECT ?s ?p ?o WHERE {{
  VALUES ?s {{ %VALUES% }}
  {{ ?s ?p ?o . FILTER(?p IN ({_iri_list(SYNSET_POINTERS)})) }}
  UNION
  {{ ?sense <{vocab.P_SYNSET}> ?s . ?sense ?p ?t . FILTER(?p IN ({_iri_list(SENSE_POINTERS)}))
     ?t <{vocab.P_SYNSET}> ?o . }}
}}"""


# Two queries, not one with OPTIONAL: Oxigraph evaluates such an OPTIONAL as a
# join against every edge node of the store, which takes seconds per query.
_CONCEPT_EDGE_QUERY = f"""SELECT ?c ?rel ?other ?s ?o WHERE {{
  VALUES ?c {{ %VALUES% }}
  {{ ?c ?rel ?other . BIND(?c AS ?s) BIND(?other AS ?o) }}
  UNION {{ ?other ?rel ?c . BIND(?other AS ?s) BIND(?c AS ?o) }}
  FILTER(STRSTARTS(STR(?rel), "{vocab.CN_REL}"))
}}"""
_EDGE_WEIGHT_QUERY = f"""SELECT ?s ?rel ?o ?w WHERE {{
  VALUES ?c {{ %VALUES% }}
  {{ ?e <{vocab.P_EDGE_SUBJECT}> ?c }} UNION {{ ?e <{vocab.P_EDGE_OBJECT}> ?c }}
  ?e <{vocab.P_EDGE_SUBJECT}> ?s ; <{vocab.P_EDGE_RELATION}> ?rel ; <{vocab.P_EDGE_OBJECT}> ?o ; <{vocab.P_WEIGHT}> ?w .
}}"""


def _weighted(
    edges: Any, weights: Any
) -> list[tuple[str, str, str, float]]:
    """(concept, relation, other, s, o) edges + (s, relation, o, weight) rows -> edges with their weight.

    A triple's weight is 1.0 without an edge node, else the largest weight on its node.
    """
    best: dict[tuple[str, str, str], float] = {}
    for s, rel, o, w in weights:
        key = (s, rel, o)
        best[key] = max(best.get(key, w), w)
    seen: set[tuple[str, str, str, str, str]] = set()
    out = []
    for c, rel, other, s, o in edges:
        if (c, rel, other, s, o) in seen:
            continue
        seen.add((c, rel, other, s, o))
        out.append((c, rel, other, best.get((s, rel, o), 1.0)))
    return out




class StoreAccess(Protocol):
    """The lookups the semantic memory's readers need, from a local store or an endpoint alike."""

    def senses(self, word_iri: str) -> list[tuple[str, int]]:
        """(synset IRI, rank) of each WordNet sense of the word node."""
        ...

    def has_concept(self, concept_iri: str) -> bool:
        ...

    def synset_edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        """(synset, pointer predicate, target synset) for every neighbourhood pointer leaving ``synsets``."""
        ...

    def concept_edges(self, concepts: list[str]) -> list[tuple[str, str, str, float]]:
        """(concept, relation, other end, weight) for every ConceptNet edge touching ``concepts``."""
        ...

    def pairs(self, predicate: str) -> Iterator[tuple[str, str]]:
        """(subject, object) text of every triple with ``predicate``, ordered the same from either source."""
        ...

    def objects(self, subject_iri: str, predicate: str) -> list[str]:
        """The IRIs that ``subject_iri`` points to with ``predicate``, sorted."""
        ...


class LocalAccess:
    """pyoxigraph quad patterns on a local store: no SPARQL parsing, a few microseconds each.

    Synset pointers come from :mod:`htask.ontology.synset_graph`, the same edges
    read out of the store once and kept as arrays (a query per hop cost ~9 ms).
    """

    def __init__(self, db: Any, memory: SemanticMemory | None = None) -> None:
        import pyoxigraph as ox

        self.ox = ox
        self.db = db
        self.memory = memory
        n = ox.NamedNode
        self.p_word, self.p_synset, self.p_rank = n(vocab.P_WORD), n(vocab.P_SYNSET), n(vocab.P_RANK)
        self.p_subj, self.p_obj = n(vocab.P_EDGE_SUBJECT), n(vocab.P_EDGE_OBJECT)
        self.p_rel, self.p_weight = n(vocab.P_EDGE_RELATION), n(vocab.P_WEIGHT)
        self.rdf_type = n(vocab.RDF_TYPE)

    def _objects(self, s: Any, p: Any) -> list[Any]:
        return [q.object for q in self.db.quads_for_pattern(s, p, None, None)]

    def senses(self, word_iri: str) -> list[tuple[str, int]]:
        out = []
        for q in self.db.quads_for_pattern(None, self.p_word, self.ox.NamedNode(word_iri), None):
            sense = q.subject
            if not sense.value.startswith(vocab.WN_SENSE):
                continue
            synsets = self._objects(sense, self.p_synset)
            ranks = self._objects(sense, self.p_rank)
            if synsets:
                out.append((synsets[0].value, int(ranks[0].value) if ranks else 10**6))
        return out

    def has_concept(self, concept_iri: str) -> bool:
        node = self.ox.NamedNode(concept_iri)
        return any(True for _ in self.db.quads_for_pattern(node, self.rdf_type, None, None))

    def synset_edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        if self.memory is not None:
            from htask.ontology import synset_graph

            return synset_graph.load(self.memory, SYNSET_POINTERS, SENSE_POINTERS).edges(synsets)
        return self.query_synset_edges(synsets)

    def query_synset_edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        # One SPARQL query per frontier, evaluated inside Oxigraph: a synset has
        # many triples that are not pointers (gloss, labels, senses), and
        # filtering them in Rust is several times faster than in Python.
        out: list[tuple[str, str, str]] = []
        for i in range(0, len(synsets), 500):
            values = " ".join(str(self.ox.NamedNode(iri)) for iri in synsets[i : i + 500])
            query = _SYNSET_EDGE_QUERY.replace("%VALUES%", values)
            for row in self.db.query(query):
                out.append((row[0].value, row[1].value, row[2].value))
        return out

    def concept_edges(self, concepts: list[str]) -> list[tuple[str, str, str, float]]:
        out = []
        db = self.db
        cn_rel = vocab.CN_REL
        for iri in concepts:
            node = self.ox.NamedNode(iri)
            weights: dict[tuple[str, str, str], float] = {}
            for here in (self.p_subj, self.p_obj):
                for eq in db.quads_for_pattern(None, here, node, None):
                    e = eq.subject
                    s, rel, o = self._objects(e, self.p_subj), self._objects(e, self.p_rel), self._objects(e, self.p_obj)
                    ws = [float(w.value) for w in self._objects(e, self.p_weight)]
                    if s and rel and o and ws:
                        weights[(s[0].value, rel[0].value, o[0].value)] = max(ws)
            # Edges leaving the concept, then edges into it: (relation, other end, the stored triple).
            touching = [(q.predicate.value, q.object.value, (iri, q.predicate.value, q.object.value))
                        for q in db.quads_for_pattern(node, None, None, None)]
            touching += [(q.predicate.value, q.subject.value, (q.subject.value, q.predicate.value, iri))
                         for q in db.quads_for_pattern(None, None, node, None)]
            out.extend((iri, rel, other, weights.get(triple, 1.0)) for rel, other, triple in touching
                       if rel.startswith(cn_rel))
        return out

    def pairs(self, predicate: str) -> Iterator[tuple[str, str]]:
        for q in self.db.quads_for_pattern(None, self.ox.NamedNode(predicate), None, None):
            yield q.subject.value, q.object.value

    def objects(self, subject_iri: str, predicate: str) -> list[str]:
        node, pred = self.ox.NamedNode(subject_iri), self.ox.NamedNode(predicate)
        return sorted({q.object.value for q in self.db.quads_for_pattern(node, pred, None, None)
                       if isinstance(q.object, self.ox.NamedNode)})


class EndpointAccess:
    """The same lookups as SPARQL through rdflib (used for endpoints).

    The word is bound with ``initBindings``; frontier nodes go into a VALUES
    block written by rdflib (``URIRef.n3()``) - never user text pasted in.
    """

    def __init__(self, memory: SemanticMemory) -> None:
        self.memory = memory

    def _values(self, var: str, iris: list[str]) -> str:
        from rdflib import URIRef

        return f"VALUES ?{var} {{ " + " ".join(URIRef(i).n3() for i in iris) + " }"

    def senses(self, word_iri: str) -> list[tuple[str, int]]:
        from rdflib import URIRef

        q = f"""SELECT ?w ?sense ?synset ?rank WHERE {{
            ?sense <{vocab.P_WORD}> ?w ; <{vocab.P_SYNSET}> ?synset .
            OPTIONAL {{ ?sense <{vocab.P_RANK}> ?rank }} }}"""
        rows = self.memory.query(q, {"w": URIRef(word_iri)})
        return [(str(r.synset), int(r.rank) if r.rank is not None else 10**6) for r in rows]

    def has_concept(self, concept_iri: str) -> bool:
        from rdflib import URIRef

        q = f"SELECT ?c ?t WHERE {{ ?c <{vocab.RDF_TYPE}> ?t }} LIMIT 1"
        return bool(list(self.memory.query(q, {"c": URIRef(concept_iri)})))

    def _chunks(self, iris: list[str], size: int = 200) -> list[list[str]]:
        return [iris[i : i + size] for i in range(0, len(iris), size)]

    def synset_edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        out = []
        for chunk in self._chunks(synsets):
            q = f"""SELECT ?s ?p ?o WHERE {{ {self._values('s', chunk)}
                {{ ?s ?p ?o . FILTER(isIRI(?o) && STRSTARTS(STR(?p), "{vocab.WN_REL}")) }}
                UNION
                {{ ?sense <{vocab.P_SYNSET}> ?s . ?sense ?p ?t . ?t <{vocab.P_SYNSET}> ?o .
                   FILTER(STRSTARTS(STR(?p), "{vocab.WN_REL}")) }} }}"""
            for r in self.memory.query(q):
                p = str(r.p)
                if p in SYNSET_POINTERS or p in SENSE_POINTERS:
                    out.append((str(r.s), p, str(r.o)))
        return out

    def concept_edges(self, concepts: list[str]) -> list[tuple[str, str, str, float]]:
        from rdflib import URIRef

        out: list[tuple[str, str, str, float]] = []
        for chunk in self._chunks(concepts):
            values = " ".join(URIRef(i).n3() for i in chunk)
            edges = [tuple(str(t) for t in r) for r in self.memory.query(_CONCEPT_EDGE_QUERY.replace("%VALUES%", values))]
            weights = [
                (str(r.s), str(r.rel), str(r.o), float(r.w))
                for r in self.memory.query(_EDGE_WEIGHT_QUERY.replace("%VALUES%", values))
            ]
            out.extend(_weighted(edges, weights))
        return out

    def pairs(self, predicate: str) -> Iterator[tuple[str, str]]:
        """Read in pages ordered by subject and object, so a walk graph built from an endpoint is the
        one built from a local store with the same triples."""
        from rdflib import URIRef

        page, offset = 200_000, 0
        while True:
            rows = list(self.memory.query(
                f"SELECT ?s ?o WHERE {{ ?s ?p ?o }} ORDER BY ?s ?o LIMIT {page} OFFSET {offset}",
                {"p": URIRef(predicate)}))
            for row in rows:
                yield str(row.s), str(row.o)
            if len(rows) < page:
                return
            offset += page

    def objects(self, subject_iri: str, predicate: str) -> list[str]:
        from rdflib import URIRef

        rows = self.memory.query("SELECT ?o WHERE { ?s ?p ?o . FILTER(isIRI(?o)) }",
                                 {"s": URIRef(subject_iri), "p": URIRef(predicate)})
        return sorted({str(r.o) for r in rows})


def access(memory: SemanticMemory) -> StoreAccess:
    """The one place that chooses between a local store and an endpoint (kept per open store)."""
    found = memory.cache.get("_access")
    if found is None:
        found = LocalAccess(memory.db, memory) if memory.db is not None else EndpointAccess(memory)
        memory.cache["_access"] = found
    return found


def local_db(memory: SemanticMemory) -> Any:
    """The local Oxigraph store, or None behind an endpoint: for readers whose quad patterns the
    :class:`StoreAccess` lookups do not cover (explanations, exports), which are local-only."""
    return memory.db
