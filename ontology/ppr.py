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
  text, which is where ConceptNet and WordNet meet;
* phrase concept -- word, for every content word of a phrase concept's text
  ("hot_drink" -- hot, drink), the phrase's words sharing one edge's weight;
  and multi-word word -- word alike (WordNet's compounds, "sore_throat" --
  sore, throat, and the words of ConceptNet's phrase texts).

Edge weights are normalised per node (a random walk), so a node's degree does
not make it important by itself.  The matrix is cached under the htask cache
directory, keyed by the store's manifest (sources and checksums), because
building it reads every gloss once (tens of seconds); later processes load it
in well under a second.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from htask.core import progress
from htask.ontology import relations, vocab
from htask.ontology.cache import Memo, load_derived, read_array_folder, write_array_folder
from htask.ontology.node_index import NodeIndex

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
    import scipy.sparse as sp

    from htask.ontology.store import SemanticMemory

DAMPING = 0.85
ITERATIONS = 30
# A word's walk norm comes from a local push down to this residual per unit of
# out-degree (Andersen, Chung & Lang 2006); bench.scoring reports its error.
PUSH_EPSILON = 3e-5
GRAPH_FORMAT = 9  # 9: WordNet compounds linked to their words; 8: phrase concepts linked to their words; 7: nodes numbered in IRI order, however the graph is made; 6: in build order; 5: .npy folder
_GLOSS_TOKEN = re.compile(r"[a-z][a-z'-]*[a-z]|[a-z]")
# Closed-class words of glosses, which WordNet's morphology would otherwise map
# to unrelated senses ("a" the vitamin, "an" the letter name, "or" gold).
GLOSS_STOPWORDS = frozenset(
    "a an the of or and to in on for with by as from at is be are was were that which this these those it its "
    "their his her not no any some e.g. i.e. etc such than into out up down over under used usually especially "
    "something someone one other".split()
)


class CsrRows(Protocol):
    """A sparse matrix by rows (compressed sparse row arrays): what the local push reads.

    SciPy's ``csr_matrix`` is one; so is :class:`CsrArrays`, the arrays as read
    from the cache, without importing SciPy (a quarter of a second per
    process, which a remark's push does not need).
    """

    data: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    shape: tuple[int, int]


@dataclass(frozen=True)
class CsrArrays:
    data: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    shape: tuple[int, int]

    def consistent(self) -> bool:
        """The checks SciPy makes of CSR arrays it is given (lengths and dimensions; not every index)."""
        n_rows, n_cols = self.shape
        return (self.indptr.ndim == 1 and len(self.indptr) == n_rows + 1 and len(self.indices) == len(self.data)
                and int(self.indptr[0]) == 0 and int(self.indptr[-1]) == len(self.indices) and n_cols >= 0)


@dataclass
class WalkGraph:
    """The walk's one-step matrix over the store's nodes, and the node index.

    ``rows`` is row-stochastic: row ``u`` says where node ``u``'s mass goes in
    one step.  A forward walk multiplies by its transpose; the *field* of a
    walk (below) multiplies by the matrix itself (:attr:`spread`, SciPy's, made
    on first use); the local push reads its rows.
    """

    index: Mapping[str, int]  # a dict while built, a NodeIndex over the cache's arrays once read
    rows: CsrRows
    # word node -> its senses' synset nodes and tag counts, so a word's seeds
    # need no store lookup: (indptr over nodes, synset indexes, counts).
    senses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
    _scratch: Any = field(default=None, repr=False, compare=False)  # push buffers, reused
    _names: list[str] | None = field(default=None, repr=False, compare=False)
    _batch: dict[str, Any] | None = field(default=None, repr=False, compare=False)
    _matrix: Any = field(default=None, repr=False, compare=False)

    @property
    def spread(self) -> sp.csr_matrix:
        """:attr:`rows` as SciPy's matrix, for the matrix products of whole walks."""
        if self._matrix is None:
            if hasattr(self.rows, "tocsr"):
                self._matrix = self.rows
            else:
                import scipy.sparse as sp

                r = self.rows
                self._matrix = sp.csr_matrix((r.data, r.indices, r.indptr), shape=r.shape, copy=False)
        return self._matrix

    def word_senses(self, word_iri: str) -> list[tuple[str, int]]:
        """(synset IRI, tag count) for each WordNet sense of the word node ``word_iri``."""
        i = self.index.get(word_iri)
        return [] if i is None else self.row_senses(i)

    def row_senses(self, i: int) -> list[tuple[str, int]]:
        """:meth:`word_senses` of the node in row ``i`` (none for a node that is not a word)."""
        if self.senses is None:
            return []
        indptr, synsets, counts = self.senses
        lo, hi = int(indptr[i]), int(indptr[i + 1])
        return [(self.name(j), int(c)) for j, c in zip(synsets[lo:hi].tolist(), counts[lo:hi].tolist())]

    def name(self, row: int) -> str:
        """The IRI of node ``row``."""
        if isinstance(self.index, NodeIndex):
            return self.index.name(row)
        if self._names is None:
            self._names = _names_in_order(self.index)
        return self._names[row]

    @property
    def size(self) -> int:
        return len(self.index)

    @property
    def transition(self) -> Any:
        """Column-stochastic one-step matrix: ``transition @ x`` is one step of the walk."""
        return self.spread.T

    def restart_vector(self, seeds: dict[str, float]) -> np.ndarray | None:
        """``seeds`` (IRI -> weight) as a distribution over the nodes; None when none is known."""
        import numpy as np

        restart = np.zeros(self.size)
        for iri, w in seeds.items():
            i = self.index.get(iri)
            if i is not None and w > 0:
                restart[i] += w
        total = restart.sum()
        return restart / total if total > 0 else None

    def personalized(self, seeds: dict[str, float], damping: float = DAMPING, iterations: int = ITERATIONS) -> np.ndarray | None:
        """The stationary distribution of a walk that restarts at ``seeds`` (IRI -> weight)."""
        restart = self.restart_vector(seeds)
        return None if restart is None else self.walk_from(restart, damping, iterations)

    def walk_from(self, restart: np.ndarray, damping: float = DAMPING, iterations: int = ITERATIONS) -> np.ndarray:
        """The walk from a restart vector taken as given, not normalised: the walk is linear in it."""
        return self._iterate(restart, self.transition, damping, iterations)

    def personalized_many(self, seeds: list[dict[str, float]], damping: float = DAMPING,
                          iterations: int = ITERATIONS) -> np.ndarray:
        """Many walks at once (one column each, single precision); a seed set with no known node gives a zero column."""
        import numpy as np

        restart = np.zeros((self.size, len(seeds)), dtype=np.float32)
        for col, seed in enumerate(seeds):
            vector = self.restart_vector(seed)
            if vector is not None:
                restart[:, col] = vector
        return self._iterate(restart, self._single("forward"), damping, iterations)

    def fields(self, walks: np.ndarray, damping: float = DAMPING, iterations: int = ITERATIONS) -> np.ndarray:
        """Lᵀ applied to each column of ``walks``, where L is the walk operator (seeds -> walk).

        The walk is linear in its restart vector, ``walk(s) = L s``, so for an
        item's walk ``p`` and its field ``f = Lᵀ p`` the dot product of any
        walk with ``p`` is ``walk(s) · p = s · f``: a word's overlap with an
        item needs only the word's seed weights, not its walk.  Lᵀ is the same
        polynomial in ``spread`` (the transpose of the step), so this is the
        walk's own iteration run on the transposed matrix.
        """
        return self._iterate(walks.astype("float32", copy=False), self._single("backward"), damping, iterations)

    def _single(self, direction: str) -> Any:
        """Single-precision CSR copies for batched walks: a sparse-dense product over many columns
        is memory-bound, and halving the bytes nearly halves its time (1e-7 relative error)."""
        import numpy as np

        if self._batch is None:
            self._batch = {}
        if direction not in self._batch:
            matrix = self.transition.tocsr() if direction == "forward" else self.spread
            self._batch[direction] = matrix.astype(np.float32)
        return self._batch[direction]

    @staticmethod
    def _iterate(restart: np.ndarray, step: Any, damping: float, iterations: int) -> np.ndarray:
        x = restart.copy()
        for _ in range(iterations):
            x = (1 - damping) * restart + damping * (step @ x)
        return x

    def seed_rows(self, seeds: dict[str, float]) -> dict[int, float]:
        """{row: weight} of the seeds the graph holds with a positive weight, in the seeds' order (one lookup each)."""
        out: dict[int, float] = {}
        get = self.index.get
        for iri, weight in seeds.items():
            if weight > 0:
                row = get(iri)
                if row is not None:
                    out[row] = weight
        return out

    def push(self, seeds: dict[str, float], epsilon: float = PUSH_EPSILON,
             damping: float = DAMPING) -> tuple[np.ndarray, np.ndarray] | None:
        """:meth:`push_rows` from seeds given by IRI; None when the graph holds none of them."""
        return self.push_rows(self.seed_rows(seeds), epsilon, damping)

    def push_rows(self, known: dict[int, float], epsilon: float = PUSH_EPSILON,
                  damping: float = DAMPING) -> tuple[np.ndarray, np.ndarray] | None:
        """An under-estimate of the walk from the seed rows ``known`` ({row: weight}, :meth:`seed_rows`),
        as (node indexes, mass), near the seeds only.

        Local push (Andersen, Chung & Lang 2006): each node's residual mass is
        settled - a (1 - damping) share kept, the rest spread to its
        neighbours - until no node holds more than ``epsilon`` per out-edge.
        Far, thinly spread mass stays unsettled, so the result is below the
        walk everywhere; its norm, which the near mass dominates, is what the
        scorer takes from it (about 1% low at the default epsilon).
        """
        import numpy as np

        if not known:
            return None
        indptr, indices, data = self.rows.indptr, self.rows.indices, self.rows.data
        if self._scratch is None:
            self._scratch = (np.zeros(self.size), np.zeros(self.size), {}, np.zeros(self.size, dtype=np.int64))
        residual, estimate, thresholds, slot = self._scratch

        def distinct(nodes: np.ndarray) -> np.ndarray:
            # Each node once, without hashing: the last position that claims a node's slot keeps it.
            positions = np.arange(nodes.size)
            slot[nodes] = positions
            return nodes[slot[nodes] == positions]

        threshold = thresholds.get(epsilon)
        if threshold is None:
            threshold = thresholds[epsilon] = epsilon * np.maximum(np.diff(indptr), 1)
        total = sum(known.values())
        active = np.fromiter(known.keys(), dtype=np.int64, count=len(known))
        residual[active] = np.fromiter(known.values(), dtype=np.float64, count=len(known)) / total
        touched = [active]
        active = active[residual[active] > threshold[active]]
        settled = [active]
        keep = 1 - damping
        while active.size:
            mass = residual[active]
            residual[active] = 0.0
            estimate[active] += keep * mass
            starts = indptr[active]
            lengths = indptr[active + 1] - starts
            ends = np.cumsum(lengths)
            count = int(ends[-1])
            if count == 0:
                break
            offsets = np.arange(count) + np.repeat(starts - ends + lengths, lengths)
            targets = indices[offsets]
            np.add.at(residual, targets, data[offsets] * np.repeat(damping * mass, lengths))
            touched.append(targets)
            candidates = targets[residual[targets] > threshold[targets]]
            active = distinct(candidates) if candidates.size > 1 else candidates
            settled.append(active)
        nodes = np.sort(distinct(np.concatenate(settled)))
        values = estimate[nodes]
        # Leave the scratch arrays zeroed for the next push.
        residual[np.concatenate(touched)] = 0.0
        estimate[nodes] = 0.0
        return nodes, values


_MEMO: Memo[WalkGraph] = Memo(keep=1)
"""The graph last loaded in this process: one at a time, they are large."""


def cache_file(memory: SemanticMemory) -> Path:
    """The graph's cache folder (``graph@<store key>.v<GRAPH_FORMAT>``)."""
    return memory.derived_cache_file("ppr", "graph", GRAPH_FORMAT).with_suffix("")


GRAPH_STAGE = "walk graph (once per store)"


def graph_from_pairs(pairs: PairSource) -> WalkGraph:
    """The walk graph of the triples a build kept (:mod:`htask.ontology.triple_tap`), as a progress stage."""
    with progress.stage(GRAPH_STAGE):
        return build_graph(None, pairs)


def load_graph(memory: SemanticMemory, pairs: PairSource | None = None, made: WalkGraph | None = None) -> WalkGraph:
    """The walk graph of ``memory``: from the open store, this process, the disk cache, or built.

    A build passes ``pairs``, the triples it kept on their way into the new
    store (:mod:`htask.ontology.triple_tap`), so the graph is made without
    reading them back out - or ``made``, the graph it already made of them
    while Oxigraph loaded its last pieces.
    """
    def build() -> WalkGraph:
        if made is not None:
            return made
        with progress.stage(GRAPH_STAGE):
            return build_graph(memory, pairs)

    return load_derived(memory, lambda: cache_file(memory), _read, build, _write, name="ppr.graph", memo=_MEMO)


_ARRAYS = ("data", "indices", "indptr", "shape", "names_blob", "names_offsets", "names_order",
           "sense_indptr", "sense_synsets", "sense_counts")


def _read(path: Path) -> WalkGraph | None:
    """The graph from its cache folder, memory-mapped: pages are read as a remark touches them."""
    a = read_array_folder(path, _ARRAYS)
    if a is None:
        return None
    import numpy as np

    # Plain ndarray views of the memory maps (no copy): numpy's memmap routes every fancy index
    # through a Python-level hook, which cost the local push two fifths of its time.
    a = {name: np.asarray(array) for name, array in a.items()}
    rows = CsrArrays(a["data"], a["indices"], a["indptr"], tuple(int(n) for n in a["shape"]))  # type: ignore[arg-type]
    if len(rows.shape) != 2 or not rows.consistent():
        return None
    index = NodeIndex(a["names_blob"], a["names_offsets"], a["names_order"])
    senses = (a["sense_indptr"], a["sense_synsets"], a["sense_counts"])
    if len(index) != rows.shape[0] or len(senses[0]) != len(index) + 1:
        return None
    return WalkGraph(index, rows, senses)


def _write(graph: WalkGraph, path: Path) -> None:
    """One ``.npy`` per array in a folder (:func:`htask.ontology.cache.write_array_folder`)."""
    import numpy as np

    index = graph.index if isinstance(graph.index, NodeIndex) else NodeIndex.from_names(_names_in_order(graph.index))
    m = graph.rows
    assert graph.senses is not None
    write_array_folder(path, {
        "data": m.data, "indices": m.indices, "indptr": m.indptr, "shape": np.array(m.shape),
        "names_blob": index.blob, "names_offsets": index.offsets, "names_order": index.order,
        "sense_indptr": graph.senses[0], "sense_synsets": graph.senses[1], "sense_counts": graph.senses[2]})


def _names_in_order(index: Mapping[str, int]) -> list[str]:
    names = [""] * len(index)
    for name, i in index.items():
        names[i] = name
    return names


def _gloss_words(text: str, morphy: Any, known_words: set[str], memo: dict[str, str | None] | None = None) -> set[str]:
    """The known base forms of a gloss's words; ``memo`` keeps each token's answer across glosses.

    WordNet's 117,659 glosses hold about a million tokens but only tens of
    thousands of distinct ones, and morphology is the costly part.
    """
    out: set[str] = set()
    memo = {} if memo is None else memo
    for token in _GLOSS_TOKEN.findall(text.lower()):
        if token in memo:
            base = memo[token]
        else:
            base = memo[token] = _gloss_base(token, morphy, known_words)
        if base is not None:
            out.add(base)
    return out


def _gloss_base(token: str, morphy: Any, known_words: set[str]) -> str | None:
    if token in GLOSS_STOPWORDS or len(token) < 2:
        return None
    for pos in ("n", "v", "a", "r"):
        forms = morphy(token, pos)
        if forms:
            base = min(forms, key=len)
            return base if base in known_words else None
    return None


def graph_predicates() -> frozenset[str]:
    """Every predicate :func:`build_graph` reads: what a build's :class:`~htask.ontology.triple_tap.PredicateTap` keeps."""
    wordnet = {rel.predicate for rel in relations.WORDNET_RELATIONS if rel.neighbourhood}
    return frozenset({vocab.P_SYNSET, vocab.P_COUNT, vocab.P_WORD, vocab.SKOS_DEFINITION, vocab.P_EDGE_SUBJECT,
                      vocab.P_EDGE_OBJECT, vocab.P_WEIGHT, vocab.P_EDGE_RELATION, *wordnet})


PairSource = Callable[[str], Iterable[tuple[str, str]]]
"""(subject, object) text of every triple with a predicate: the store's, or a build's tap."""


def build_graph(memory: SemanticMemory | None, pairs: PairSource | None = None) -> WalkGraph:
    """Read the store's senses, pointers, glosses and ConceptNet edges into a walk matrix.

    ``pairs`` gives the triples of each predicate when they are at hand already
    (a build's tap); by default they are read from ``memory``.
    """
    if memory is None and pairs is None:
        raise ValueError("build_graph needs a store or the triples' pairs")
    import numpy as np
    import scipy.sparse as sp

    from htask.ontology.wordnet_source import open_wordnet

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

    def pattern(p: str) -> Iterable[tuple[str, str]]:
        return pairs(p) if pairs is not None else _pairs(memory, p)  # type: ignore[arg-type]

    sense_synset = dict(pattern(vocab.P_SYNSET))
    sense_count = {s: int(c) for s, c in pattern(vocab.P_COUNT)}
    known_words: set[str] = set()
    word_senses: list[tuple[int, int, int]] = []  # (word node, synset node, tag count)
    for s, w in pattern(vocab.P_WORD):
        if w.startswith(vocab.WORD):
            known_words.add(vocab.word_text(w))
        if s in sense_synset:
            link(w, sense_synset[s])
            word_senses.append((node(w), node(sense_synset[s]), sense_count.get(s, 0)))
        elif s.startswith(vocab.CN_CONCEPT_EN):
            link(w, s)
    for rel in relations.WORDNET_RELATIONS:
        if not rel.neighbourhood:
            continue
        for a, b in pattern(rel.predicate):
            if rel.level == "sense":
                a, b = sense_synset.get(a, a), sense_synset.get(b, b)
            link(a, b)
    reader = open_wordnet()
    memo: dict[str, str | None] = {}
    for synset_iri, gloss in pattern(vocab.SKOS_DEFINITION):
        for word in _gloss_words(gloss, reader._morphy, known_words, memo):
            link(synset_iri, vocab.word(word))
    concepts = _conceptnet_links(pattern, link)
    _phrase_links(concepts, reader._morphy, known_words, memo, link)
    _compound_links(known_words, reader._morphy, memo, link)

    n = len(index)
    index, renumber = _canonical(index)
    adjacency = sp.csr_matrix((np.asarray(weights, dtype=np.float64), (renumber[rows], renumber[cols])), shape=(n, n))
    adjacency.sum_duplicates()
    out_weight = np.asarray(adjacency.sum(axis=1)).ravel()
    out_weight[out_weight == 0] = 1.0
    # Row-stochastic: row j spreads node j's mass over its neighbours.
    spread = (sp.diags(1.0 / out_weight) @ adjacency).tocsr()
    word_senses = sorted((int(renumber[w]), int(renumber[t]), c) for w, t, c in word_senses)
    sense_indptr = np.zeros(n + 1, dtype=np.int64)
    np.add.at(sense_indptr, np.asarray([w for w, _, _ in word_senses], dtype=np.int64) + 1, 1)
    senses = (np.cumsum(sense_indptr), np.asarray([t for _, t, _ in word_senses], dtype=np.int32),
              np.asarray([c for _, _, c in word_senses], dtype=np.int32))
    return WalkGraph(index, spread, senses)


def _canonical(index: dict[str, int]) -> tuple[dict[str, int], np.ndarray]:
    """Nodes numbered in the order of their IRIs, and the map from the order they were met in.

    The walk's local push settles nodes in index order, and the background
    sums in it, so the numbering shows in the last digits of every score and
    in about 0.1% of a lift: numbered as met, a graph read from the store and
    one from a build's tap gave different lifts for the same store.  Sorted
    by IRI, every way of making a store's graph gives the same matrix.
    """
    import numpy as np

    names = _names_in_order(index)
    order = sorted(range(len(names)), key=names.__getitem__)
    renumber = np.empty(len(names), dtype=np.int64)
    renumber[np.asarray(order, dtype=np.int64)] = np.arange(len(names), dtype=np.int64)
    return {names[old]: new for new, old in enumerate(order)}, renumber


def _conceptnet_links(pattern: PairSource, link: Any) -> set[str]:
    """ConceptNet edges between concepts, with their weights; negated relations never count.  Returns the
    concepts linked."""
    counted = {r.predicate for r in relations.CONCEPTNET_RELATIONS if r.neighbourhood and not r.negated}
    concepts: set[str] = set()
    subjects = dict(pattern(vocab.P_EDGE_SUBJECT))
    objects = dict(pattern(vocab.P_EDGE_OBJECT))
    weight_of: dict[str, float] = {}
    for edge, text in pattern(vocab.P_WEIGHT):
        try:
            weight = float(text)
        except ValueError:
            continue
        # An edge asserted by several sources with different weights keeps its strongest, whatever
        # order the triples come in (a store's index order, a build's stream order).
        weight_of[edge] = max(weight, weight_of.get(edge, weight))
    for edge, relation in pattern(vocab.P_EDGE_RELATION):
        if relation not in counted:
            continue
        a, b = subjects.get(edge), objects.get(edge)
        w = weight_of.get(edge, 1.0)
        if a and b and w > 0:
            link(a, b, w)
            concepts.update((a, b))
    return concepts


def _phrase_links(concepts: Iterable[str], morphy: Any, known_words: set[str], memo: dict[str, str | None],
                  link: Any) -> None:
    """Each phrase concept -- the words it is made of ("hot_drink" -- hot, drink), sharing one edge's weight.

    Nine in ten of ConceptNet 4's English concepts are phrases ("sip_tea_honey",
    "shovel_snow", "get_warm"), and a phrase concept meets WordNet only through
    its own text, which no word is: without these links ConceptNet's knowledge
    of them ("sip tea honey is done for a cold") could not be reached from the
    words a person says.
    """
    _part_links(((c, vocab.concept_text(c)) for c in sorted(concepts)), morphy, known_words, memo, link)


def _compound_links(known_words: set[str], morphy: Any, memo: dict[str, str | None], link: Any) -> None:
    """Each multi-word word node -- the words it is made of ("sore_throat" -- sore, throat), as a phrase's.

    A compound's word node reached its senses only; linked to its parts, a walk
    from "throat" can reach pharyngitis through "sore throat".  The word nodes
    are WordNet's compounds and, on a store with ConceptNet, the texts of its
    phrase concepts too (each concept is linked to the word of its text), so a
    phrase reaches its parts from its concept and from its word alike.
    """
    _part_links(((vocab.word(t), t) for t in sorted(known_words)), morphy, known_words, memo, link)


def _part_links(nodes: Iterable[tuple[str, str]], morphy: Any, known_words: set[str], memo: dict[str, str | None],
                link: Any) -> None:
    """Link each (node, text) whose text has several words to those words, the words sharing one edge's weight;
    the words are reduced as a gloss's are (closed-class words dropped, WordNet's base forms, known words)."""
    for node, text in nodes:
        if "_" not in text:
            continue
        words = _gloss_words(text.replace("_", " "), morphy, known_words, memo)
        for word in sorted(words):
            link(node, vocab.word(word), 1.0 / len(words))


def _pairs(memory: SemanticMemory, predicate: str) -> Iterator[tuple[str, str]]:
    """(subject, object) text of every triple with ``predicate``, from a local store or an endpoint alike."""
    from htask.ontology.store_access import access

    return access(memory).pairs(predicate)
