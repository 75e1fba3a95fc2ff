"""THE neighbourhood N(term) that the similarity scores compare.

Definition (docs/semantic-memory.md holds the same text; keep them in step):

1. The term is normalised (:func:`htask.ontology.vocab.normalise_word`) to a word node.
2. Seeds: the WordNet synsets of that word's senses - of the given part of speech
   when one is given (``n``, ``v``, ``a`` with satellites, ``r``), and only senses of
   rank <= ``spec.senses`` within their part of speech (rank 1 = WordNet's most
   frequent sense; ``senses=None`` takes them all) - plus the ConceptNet concept
   ``/c/en/<word>`` when the store has it.  Seeds are at hop 0.
3. Expansion from the nodes of the previous hop, ``spec.hops`` (default 2) times
   for WordNet and ``spec.conceptnet_hops`` (default 1) times for ConceptNet:
   * synset -> synset over every WordNet pointer whose row in
     :mod:`htask.ontology.relations` has ``neighbourhood=True``, followed in the
     direction WordNet states it (WordNet stores each inverse explicitly);
   * synset -> synset over the lexical pointers (antonym, derivation,
     pertainym) of the synset's senses, lifted to the target sense's synset;
   * concept <-> concept over ConceptNet edges in both directions, except
     negated (``/r/Not...``) and ``neighbourhood=False`` relations, and except
     edges whose weight is below ``spec.min_weight``.
4. N(term) is the set of synset and concept IRIs reached, seeds included.  Each
   node records the hop it was first reached at and a weight: 1.0 for seeds and
   WordNet edges, the ConceptNet edge weight otherwise (the largest over the
   edges that first reach it; a triple's weight is 1.0 unless its edge node
   gives weights, then their maximum - see :mod:`htask.ontology.conceptnet_source`).

WordNet and ConceptNet meet at the word node: ``cup`` seeds both ``cup.n.01``...
and ``/c/en/cup``, so an intersection can come from either source.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from htask.ontology import relations, vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory

POS_CODES = {"n": "n", "v": "v", "a": "a", "s": "a", "r": "r"}


@dataclass(frozen=True)
class NeighbourhoodSpec:
    """The knobs of the definition above; the defaults are what scoring uses."""

    senses: int | None = None  # senses per part of speech (by rank); None = all
    hops: int = 2  # WordNet hops
    conceptnet_hops: int = 1  # ConceptNet hubs (food, person) reach tens of thousands of nodes at 2
    min_weight: float = 0.0  # ConceptNet edges lighter than this are not followed


DEFAULT_SPEC = NeighbourhoodSpec()


@dataclass(frozen=True)
class Edge:
    """One edge followed while expanding: source node, relation key, target node, weight."""

    source: str
    relation: str  # "wordnet:hypernym", "conceptnet:IsA"
    target: str
    weight: float


@dataclass
class Neighbourhood:
    """N(term): node IRI -> (hop, weight), plus the edges that reached the nodes."""

    word: str
    pos: str | None
    known: bool
    seeds: tuple[str, ...]
    hops: dict[str, int] = field(default_factory=dict)
    weights: dict[str, float] = field(default_factory=dict)
    edges: list[Edge] = field(default_factory=list)

    @property
    def nodes(self) -> frozenset[str]:
        return frozenset(self.hops)

    def __len__(self) -> int:
        return len(self.hops)

    def as_dict(self) -> dict[str, Any]:
        return {
            "word": self.word,
            "pos": self.pos,
            "known": self.known,
            "seeds": [vocab.label(s) for s in self.seeds],
            "size": len(self.hops),
            "nodes": [
                {"node": vocab.label(n), "iri": n, "hop": h, "weight": self.weights[n]}
                for n, h in sorted(self.hops.items(), key=lambda kv: (kv[1], vocab.label(kv[0])))
            ],
        }


def _synset_pos(iri: str) -> str:
    return POS_CODES.get(vocab.synset_parts(iri)[1], "?")


_SYNSET_PREDICATES = frozenset(
    r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "synset"
)
_SENSE_PREDICATES = frozenset(
    r.predicate for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "sense"
)


def _iri_list(iris: frozenset[str]) -> str:
    return ", ".join(f"<{i}>" for i in sorted(iris))


# %VALUES% is replaced by IRIs serialised by pyoxigraph (NamedNode.__str__), never by user text.
_SYNSET_EDGE_QUERY = f"""SELECT ?s ?p ?o WHERE {{
  VALUES ?s {{ %VALUES% }}
  {{ ?s ?p ?o . FILTER(?p IN ({_iri_list(_SYNSET_PREDICATES)})) }}
  UNION
  {{ ?sense <{vocab.P_SYNSET}> ?s . ?sense ?p ?t . FILTER(?p IN ({_iri_list(_SENSE_PREDICATES)}))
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


def _relation_key(predicate: str) -> str:
    row = relations.by_predicate(predicate)
    return f"{row.source}:{row.key}" if row is not None else predicate


# --------------------------------------------------------------------------- access


class _Access:
    """The few lookups a neighbourhood needs, answered by pyoxigraph patterns or by SPARQL."""

    def senses(self, word_iri: str) -> list[tuple[str, int]]:  # (synset IRI, rank)
        raise NotImplementedError

    def has_concept(self, concept_iri: str) -> bool:
        raise NotImplementedError

    def synset_edges(self, synsets: list[str]) -> list[tuple[str, str, str]]:
        raise NotImplementedError

    def concept_edges(self, concepts: list[str]) -> list[tuple[str, str, str, float]]:
        raise NotImplementedError


class _LocalAccess(_Access):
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

            return synset_graph.load(self.memory, _SYNSET_PREDICATES, _SENSE_PREDICATES).edges(synsets)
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
            for q in db.quads_for_pattern(node, None, None, None):
                p = q.predicate.value
                if p.startswith(cn_rel):
                    o = q.object.value
                    out.append((iri, p, o, weights.get((iri, p, o), 1.0)))
            for q in db.quads_for_pattern(None, None, node, None):
                p = q.predicate.value
                if p.startswith(cn_rel):
                    s = q.subject.value
                    out.append((iri, p, s, weights.get((s, p, iri), 1.0)))
        return out


class _SparqlAccess(_Access):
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
                if p in _SYNSET_PREDICATES or p in _SENSE_PREDICATES:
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


def _access(memory: SemanticMemory) -> _Access:
    found = memory.cache.get("_access")
    if found is None:
        found = _LocalAccess(memory.db, memory) if memory.db is not None else _SparqlAccess(memory)
        memory.cache["_access"] = found
    return found


# --------------------------------------------------------------------------- public


def is_known(memory: SemanticMemory, word: str, pos: str | None = None) -> bool:
    """Whether the store has the word (as a WordNet lemma of that part of speech, or a concept)."""
    return bool(neighbourhood(memory, word, pos, NeighbourhoodSpec(hops=0)).seeds)


def neighbourhood(
    memory: SemanticMemory, word: str, pos: str | None = None, spec: NeighbourhoodSpec = DEFAULT_SPEC
) -> Neighbourhood:
    """N(word) as defined in this module's docstring; cached per open store."""
    norm = vocab.normalise_word(word)
    pos_code = POS_CODES.get(pos.lower()[:1]) if pos else None
    key = ("N", norm, pos_code, spec)
    cached = memory.cache.get(key)
    if cached is not None:
        return cached
    result = _compute(_access(memory), norm, pos_code, spec)
    memory.cache[key] = result
    return result


def _compute(access: _Access, norm: str, pos: str | None, spec: NeighbourhoodSpec) -> Neighbourhood:
    seeds: list[str] = []
    if norm:
        for synset, rank in sorted(access.senses(vocab.word(norm))):
            if pos is not None and _synset_pos(synset) != pos:
                continue
            if spec.senses is not None and rank > spec.senses:
                continue
            seeds.append(synset)
        concept = vocab.concept(norm)
        if access.has_concept(concept):
            seeds.append(concept)
    seeds = sorted(set(seeds))
    result = Neighbourhood(word=norm, pos=pos, known=bool(seeds), seeds=tuple(seeds))
    for s in seeds:
        result.hops[s] = 0
        result.weights[s] = 1.0
    frontier = seeds
    for hop in range(1, spec.hops + 1):
        synsets = [n for n in frontier if n.startswith(vocab.WN)]
        concepts = [n for n in frontier if n.startswith(vocab.CN_CONCEPT_EN)] if hop <= spec.conceptnet_hops else []
        found: dict[str, float] = {}
        for s, p, o in access.synset_edges(synsets):
            result.edges.append(Edge(s, _relation_key(p), o, 1.0))
            if o not in result.hops:
                found[o] = max(found.get(o, 0.0), 1.0)
        for c, rel, other, weight in access.concept_edges(concepts):
            row = relations.by_predicate(rel)
            if row is None or row.negated or not row.neighbourhood or weight < spec.min_weight:
                continue
            if not other.startswith(vocab.CN_CONCEPT_EN):
                continue
            result.edges.append(Edge(c, f"conceptnet:{row.key}", other, weight))
            if other not in result.hops:
                found[other] = max(found.get(other, 0.0), weight)
        for node, weight in found.items():
            result.hops[node] = hop
            result.weights[node] = weight
        frontier = sorted(found)
        if not frontier:
            break
    return result
