"""Personalized PageRank over the semantic memory: the ``ppr`` measure's graph and walk.

Why: the paper's Jaccard only sees overlap between two neighbourhoods, so two
words one or two hops further apart score 0 however strongly they are tied.
Agirre et al. (2009, "A study on similarity and relatedness using
distributional and WordNet-based approaches", the source of the WS-353
relatedness split this project evaluates on) relate two words by the cosine of
their personalized PageRank vectors over WordNet, with gloss links added.
This module builds that graph from the store and runs the walk.

The graph (undirected, one node per synset, word and ConceptNet concept):

* word -- synset, for every sense (WordNet's lemma-to-synset link);
* synset -- synset, for every WordNet pointer the relation table counts for
  neighbourhoods (lexical pointers between senses are lifted to their synsets);
* synset -- word, for every content word of the synset's gloss (WordNet's own
  definition text, tokenised and reduced with WordNet's morphology): the
  undisambiguated form of the gloss relation Agirre et al. use;
* concept -- concept for every non-negated ConceptNet edge the relation table
  counts, weighted by the edge's weight, and concept -- word for the concept's
  text, which is where ConceptNet and WordNet meet.

Edge weights are normalised per node (a random walk), so a node's degree does
not make it important by itself.  The matrix is cached under the htask cache
directory, keyed by the store's manifest (sources and checksums), because
building it reads every gloss once (tens of seconds); later processes load it
in well under a second.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from htask.core.errors import StoreError
from htask.ontology import relations, vocab

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
    import scipy.sparse as sp

    from htask.ontology.store import SemanticMemory

DAMPING = 0.85
ITERATIONS = 30
GRAPH_FORMAT = 2
_GLOSS_TOKEN = re.compile(r"[a-z][a-z'-]*[a-z]|[a-z]")
# Closed-class words of glosses, which WordNet's morphology would otherwise map
# to unrelated senses ("a" the vitamin, "an" the letter name, "or" gold).
GLOSS_STOPWORDS = frozenset(
    "a an the of or and to in on for with by as from at is be are was were that which this these those it its "
    "their his her not no any some e.g. i.e. etc such than into out up down over under used usually especially "
    "something someone one other".split()
)


@dataclass
class WalkGraph:
    """The row-normalised transition matrix and the node index of a store."""

    index: dict[str, int]
    transition: sp.csr_matrix  # column-stochastic: transition @ x is one step of the walk

    @property
    def size(self) -> int:
        return len(self.index)

    def personalized(self, seeds: dict[str, float], damping: float = DAMPING, iterations: int = ITERATIONS) -> np.ndarray | None:
        """The stationary distribution of a walk that restarts at ``seeds`` (IRI -> weight)."""
        import numpy as np

        known = {self.index[iri]: w for iri, w in seeds.items() if iri in self.index and w > 0}
        if not known:
            return None
        restart = np.zeros(self.size)
        for i, w in known.items():
            restart[i] += w
        restart /= restart.sum()
        x = restart.copy()
        for _ in range(iterations):
            x = (1 - damping) * restart + damping * (self.transition @ x)
        return x

    def personalized_many(self, seeds: list[dict[str, float]], damping: float = DAMPING,
                          iterations: int = ITERATIONS) -> np.ndarray:
        """Many walks at once (one column each); a seed set with no known node gives a zero column."""
        import numpy as np

        restart = np.zeros((self.size, len(seeds)))
        for col, seed in enumerate(seeds):
            for iri, w in seed.items():
                i = self.index.get(iri)
                if i is not None and w > 0:
                    restart[i, col] += w
        totals = restart.sum(axis=0)
        totals[totals == 0] = 1.0
        restart /= totals
        x = restart.copy()
        for _ in range(iterations):
            x = (1 - damping) * restart + damping * (self.transition @ x)
        return x


def cache_file(memory: SemanticMemory) -> Path:
    return memory.derived_cache_file("ppr", "graph", GRAPH_FORMAT)


def load_graph(memory: SemanticMemory) -> WalkGraph:
    """The walk graph of ``memory``: from the per-process cache, the disk cache, or built."""
    cached = memory.cache.get("ppr.graph")
    if cached is not None:
        return cached
    if memory.db is None:
        raise StoreError("the ppr measure needs a local store (a SPARQL endpoint cannot be walked efficiently)")
    path = cache_file(memory)
    graph = _read(path) if path.exists() else None
    if graph is None:
        graph = build_graph(memory)
        _write(graph, path)
    memory.cache["ppr.graph"] = graph
    return graph


def _read(path: Path) -> WalkGraph | None:
    import numpy as np
    import scipy.sparse as sp

    try:
        with np.load(path, allow_pickle=False) as data:
            names = data["names"].tolist()
            matrix = sp.csr_matrix((data["data"], data["indices"], data["indptr"]), shape=tuple(data["shape"]))
    except (OSError, ValueError, KeyError):
        return None
    return WalkGraph({n: i for i, n in enumerate(names)}, matrix)


def _write(graph: WalkGraph, path: Path) -> None:
    import numpy as np

    path.parent.mkdir(parents=True, exist_ok=True)
    names = [""] * graph.size
    for name, i in graph.index.items():
        names[i] = name
    m = graph.transition
    tmp = path.with_name(f".{path.name}.{os.getpid()}.npz")
    np.savez(tmp, names=np.array(names), data=m.data, indices=m.indices, indptr=m.indptr, shape=np.array(m.shape))
    os.replace(tmp, path)


def _gloss_words(text: str, morphy: Any, known_words: set[str]) -> set[str]:
    out: set[str] = set()
    for token in _GLOSS_TOKEN.findall(text.lower()):
        if token in GLOSS_STOPWORDS or len(token) < 2:
            continue
        for pos in ("n", "v", "a", "r"):
            forms = morphy(token, pos)
            if forms:
                base = min(forms, key=len)
                if base in known_words:
                    out.add(base)
                break
    return out


def build_graph(memory: SemanticMemory) -> WalkGraph:
    """Read the store's senses, pointers, glosses and ConceptNet edges into a walk matrix."""
    import numpy as np
    import pyoxigraph as ox
    import scipy.sparse as sp

    from htask.ontology.wordnet_source import open_wordnet

    db = memory.db
    assert db is not None
    index: dict[str, int] = {}
    rows: list[int] = []
    cols: list[int] = []
    weights: list[float] = []

    def node(iri: str) -> int:
        i = index.get(iri)
        if i is None:
            i = index[iri] = len(index)
        return i

    def link(a: str, b: str, w: float = 1.0) -> None:
        if a == b:
            return
        ia, ib = node(a), node(b)
        rows.extend((ia, ib))
        cols.extend((ib, ia))
        weights.extend((w, w))

    def pattern(p: str) -> Any:
        return db.quads_for_pattern(None, ox.NamedNode(p), None, None)

    sense_synset = {q.subject.value: q.object.value for q in pattern(vocab.P_SYNSET)}
    known_words: set[str] = set()
    for q in pattern(vocab.P_WORD):
        s, w = q.subject.value, q.object.value
        if w.startswith(vocab.WORD):
            known_words.add(vocab.word_text(w))
        if s in sense_synset:
            link(w, sense_synset[s])
        elif s.startswith(vocab.CN_CONCEPT_EN):
            link(w, s)
    for rel in relations.WORDNET_RELATIONS:
        if not rel.neighbourhood:
            continue
        for q in pattern(rel.predicate):
            a, b = q.subject.value, q.object.value
            if rel.level == "sense":
                a, b = sense_synset.get(a, a), sense_synset.get(b, b)
            link(a, b)
    reader = open_wordnet()
    for q in pattern(vocab.SKOS_DEFINITION):
        synset_iri = q.subject.value
        for word in _gloss_words(q.object.value, reader._morphy, known_words):
            link(synset_iri, vocab.word(word))
    _conceptnet_links(memory, link)

    n = len(index)
    adjacency = sp.csr_matrix((np.asarray(weights, dtype=np.float64), (rows, cols)), shape=(n, n))
    adjacency.sum_duplicates()
    out_weight = np.asarray(adjacency.sum(axis=1)).ravel()
    out_weight[out_weight == 0] = 1.0
    # Column-stochastic transition: column j spreads node j's mass over its neighbours.
    transition = (sp.diags(1.0 / out_weight) @ adjacency).T.tocsr()
    return WalkGraph(index, transition)


def _conceptnet_links(memory: SemanticMemory, link: Any) -> None:
    """ConceptNet edges between concepts, with their weights; negated relations never count."""
    import pyoxigraph as ox

    db = memory.db
    assert db is not None
    counted = {r.predicate for r in relations.CONCEPTNET_RELATIONS if r.neighbourhood and not r.negated}
    subjects: dict[str, str] = {}
    objects: dict[str, str] = {}
    rel_of: dict[str, str] = {}
    weight_of: dict[str, float] = {}
    for p, target in ((vocab.P_EDGE_SUBJECT, subjects), (vocab.P_EDGE_OBJECT, objects), (vocab.P_EDGE_RELATION, rel_of)):
        for q in db.quads_for_pattern(None, ox.NamedNode(p), None, None):
            target[q.subject.value] = q.object.value
    for q in db.quads_for_pattern(None, ox.NamedNode(vocab.P_WEIGHT), None, None):
        try:
            weight_of[q.subject.value] = float(q.object.value)
        except ValueError:
            continue
    for edge, relation in rel_of.items():
        if relation not in counted:
            continue
        a, b = subjects.get(edge), objects.get(edge)
        w = weight_of.get(edge, 1.0)
        if a and b and w > 0:
            link(a, b, w)
