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
from htask.ontology.store_access import StoreAccess, access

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


def _relation_key(predicate: str) -> str:
    row = relations.by_predicate(predicate)
    return f"{row.source}:{row.key}" if row is not None else predicate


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
    result = _compute(access(memory), norm, pos_code, spec)
    memory.cache[key] = result
    return result


def _compute(store: StoreAccess, norm: str, pos: str | None, spec: NeighbourhoodSpec) -> Neighbourhood:
    seeds: list[str] = []
    if norm:
        for synset, rank in sorted(store.senses(vocab.word(norm))):
            if pos is not None and _synset_pos(synset) != pos:
                continue
            if spec.senses is not None and rank > spec.senses:
                continue
            seeds.append(synset)
        concept = vocab.concept(norm)
        if store.has_concept(concept):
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
        for s, p, o in store.synset_edges(synsets):
            result.edges.append(Edge(s, _relation_key(p), o, 1.0))
            if o not in result.hops:
                found[o] = max(found.get(o, 0.0), 1.0)
        for c, rel, other, weight in store.concept_edges(concepts):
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
