"""What a typical object and a typical word look like to the ``ppr`` walk: the yardstick of the policy's lift.

Why this module exists: a raw ppr cosine mixes three things.  How related the
two terms are; how broad the word's walk is (a common word such as "buy",
"make" or "new" spreads over the well-connected middle of the graph and
overlaps a little with every object); and how central the object is.
Algorithm 1 compares objects within one remark, where the word's breadth is
the same for every object and cancels.  Deciding *whether to act* compares a
remark with remarks in general, where it does not: a threshold on raw scores
set from rare random lemmas lets almost any everyday sentence through.

So the policy asks how much more related the remark is to an object than
chance pairing predicts, in the form of pointwise mutual information::

    lift(W, I) = cos(W, I) · c̄ / (cos(W, ·) · cos(·, I))

``cos(W, ·)`` is the remark's mean cosine with random objects, ``cos(·, I)``
the object's mean cosine with random words, ``c̄`` the mean over both.  A lift
of 1 is what an unrelated pair gets; "I want to make a sandwich" gives bread a
lift over 30 on the WordNet + ConceptNet store.

Both margins are exact by linearity, with no walk per sample.  For objects
``J`` with restart vectors ``s_J`` and walks ``L s_J``::

    mean_J cos(W, J) = s_W · Lᵀ L s̄ / |L s_W|,   s̄ = mean_J s_J / |L s_J|

so the object side is one walk and one field from ``s̄``; the word side is
``v̄ = mean_W s_W / |L s_W|``, a sparse vector over seed nodes, and an item's
margin is ``v̄ · f_I / |p_I|``.  The norms of the samples are the local push's
estimates, as for any word the robot hears.

The samples are seeded and drawn from the walk graph itself: random *words*
are WordNet lemmas (nouns, verbs, adjectives; alphabetic, lower case, at least
three letters) weighted as :func:`~htask.ontology.measures.walk_seeds`
weights any word; random *objects* are nouns made the way ``objects.ttl``
makes an object - the noun's most often tagged sense, plus its ConceptNet
concept on a store that has ConceptNet (then only nouns that have one are
drawn, as every object on the table has one).  The result is cached under the
store's cache directory, keyed by its manifest.
"""

from __future__ import annotations

import json
import random
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core import progress
from htask.ontology import vocab
from htask.ontology.cache import Memo, load_derived, read_arrays, write_arrays

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

    from htask.ontology.ppr import WalkGraph
    from htask.ontology.store import SemanticMemory
    from htask.ontology.ppr_profiles import ItemWalk, WordWalk

BACKGROUND_FORMAT = 1
"""Bump when the samples or the way a word is seeded (:func:`~htask.ontology.measures.walk_seeds`) change: cached backgrounds are then stale."""
OBJECT_SAMPLE = 2000
WORD_SAMPLE = 1000
OBJECT_SEED = 1214
WORD_SEED = 1215
CONTENT_POS = frozenset("nvas")  # synset name letters: noun, verb, adjective, adjective satellite


@dataclass(frozen=True)
class Background:
    """The margins of the lift: the mean object (as a field) and the mean word (as seed mass)."""

    object_field: np.ndarray  # Lᵀ L s̄, one value per graph node
    word_nodes: np.ndarray  # the nodes v̄ puts mass on
    word_mass: np.ndarray  # v̄ there
    grand: float  # v̄ · object_field: a random word's mean cosine with a random object
    objects: int  # how many random objects s̄ averages
    words: int  # how many random words v̄ averages

    def word_baseline(self, walk: WordWalk) -> float:
        """The remark's mean cosine with a random object."""
        if walk.norm == 0:
            return 0.0
        return float(walk.mass @ self.object_field[walk.nodes]) / walk.norm

    def item_baseline(self, item: ItemWalk) -> float:
        """The object's mean cosine with a random word."""
        if item.norm == 0:
            return 0.0
        return float(self.word_mass @ item.field[self.word_nodes]) / item.norm

    def lift(self, cosine: float | None, word_base: float, item_base: float) -> float | None:
        """Observed cosine over what the two margins predict; None when a margin is empty."""
        if cosine is None or word_base <= 0 or item_base <= 0:
            return None
        return cosine * self.grand / (word_base * item_base)


# --------------------------------------------------------------------------- the samples


Senses = dict[str, list[tuple[str, int]]]
"""lemma -> its WordNet senses in the graph, (synset IRI, tag count)."""


def lemma_senses(graph: WalkGraph) -> Senses:
    """Every eligible WordNet lemma of the graph, sorted, with its senses: a seed always draws the same sample.

    It walks the index in row order and reads each word's senses by row: a
    lookup by IRI is a binary search of the memory-mapped names, and the
    graph has a quarter of a million words.
    """
    found: Senses = {}
    for row, iri in enumerate(graph.index):  # a NodeIndex, like the dict a build makes, iterates in row order
        if not iri.startswith(vocab.WORD):
            continue
        text = vocab.word_text(iri)
        if len(text) < 3 or not text.isalpha() or not text.islower():
            continue
        senses = graph.row_senses(row)
        if any(vocab.synset_parts(synset)[1] in CONTENT_POS for synset, _ in senses):
            found[text] = senses
    return dict(sorted(found.items()))


def random_lemmas(graph: WalkGraph, size: int, seed: int, exclude: frozenset[str] = frozenset(),
                  senses: Senses | None = None) -> list[str]:
    """A seeded sample of :func:`lemma_senses`' lemmas, leaving out ``exclude`` (a scene's item names)."""
    population = [w for w in (senses if senses is not None else lemma_senses(graph)) if w not in exclude]
    return random.Random(seed).sample(population, min(size, len(population)))


def random_objects(graph: WalkGraph, size: int, seed: int,
                   senses: Senses | None = None) -> list[tuple[str, dict[str, float]]]:
    """A seeded sample of nouns made into objects: (noun, restart seeds), as ``objects.ttl`` makes them."""
    with_concepts = any(iri.startswith(vocab.CN_CONCEPT_EN) for iri in graph.index)
    rng = random.Random(seed)
    noun_senses: dict[str, list[tuple[str, int]]] = {}  # noun -> its noun senses (synset, tag count)
    for word, word_senses in (senses if senses is not None else lemma_senses(graph)).items():
        nouns_of = [(s, c) for s, c in word_senses if vocab.synset_parts(s)[1] == "n"]
        if nouns_of:
            noun_senses[word] = nouns_of
    nouns = list(noun_senses)
    rng.shuffle(nouns)
    out: list[tuple[str, dict[str, float]]] = []
    for noun in nouns:
        synset = min(noun_senses[noun], key=lambda sc: (-sc[1], vocab.synset_parts(sc[0])[2]))[0]
        seeds = {synset: 1.0}
        if with_concepts:
            if vocab.concept(noun) not in graph.index:
                continue
            seeds[vocab.concept(noun)] = 1.0
        out.append((noun, {iri: w / len(seeds) for iri, w in seeds.items()}))
        if len(out) == size:
            break
    return out


# --------------------------------------------------------------------------- computing and caching


def compute_background(graph: WalkGraph, seeds_of: Callable[[str], dict[str, float]],
                       objects: int = OBJECT_SAMPLE, words: int = WORD_SAMPLE) -> Background:
    """The two margins from the seeded samples (``seeds_of`` gives a word's restart seeds, as the scorer does)."""
    senses = lemma_senses(graph)
    return margins(graph, [seeds for _, seeds in random_objects(graph, objects, OBJECT_SEED, senses)],
                   [seeds_of(word) for word in random_lemmas(graph, words, WORD_SEED, senses=senses)])


def margins(graph: WalkGraph, object_seeds: list[dict[str, float]], word_seeds: list[dict[str, float]]) -> Background:
    """The background of given samples: s̄ and v̄ from each sample's pushed walk norm, then one walk and one field."""
    import numpy as np

    from htask.ontology.ppr_profiles import word_walk

    def mean_of(samples: list[dict[str, float]]) -> tuple[np.ndarray, int]:
        total, count = np.zeros(graph.size), 0
        for seeds in samples:
            walk = word_walk(graph, seeds)
            if walk is None or walk.norm == 0:
                continue
            np.add.at(total, walk.nodes, walk.mass / walk.norm)
            count += 1
        return total / max(count, 1), count

    mean_object, drawn = mean_of(object_seeds)
    object_field = graph.fields(graph.walk_from(mean_object)[:, None])[:, 0].astype(np.float32)
    mean_word, heard = mean_of(word_seeds)
    nodes = np.flatnonzero(mean_word)
    mass = mean_word[nodes]
    return Background(object_field, nodes, mass, float(mass @ object_field[nodes]), drawn, heard)


_MEMO: Memo[Background] = Memo()
"""Backgrounds read in this process, by cache file (the file's name carries the store's key)."""


def load_background(memory: SemanticMemory, graph: WalkGraph,
                    seeds_of: Callable[[str], dict[str, float]]) -> Background:
    """The store's background: from this process, the disk cache, or computed (seconds) and cached."""
    def build() -> Background:
        with progress.stage("chance background (once per store)"):
            return compute_background(graph, seeds_of)

    return load_derived(memory, lambda: cache_file(memory), _read, build, _write, memo=_MEMO,
                        usable=lambda found: found.object_field.shape[0] == graph.size)


def cache_file(memory: SemanticMemory) -> Path:
    import hashlib

    from htask.ontology.ppr import GRAPH_FORMAT

    sample = json.dumps({"objects": [OBJECT_SAMPLE, OBJECT_SEED], "words": [WORD_SAMPLE, WORD_SEED],
                         "graph": GRAPH_FORMAT}, sort_keys=True)
    return memory.derived_cache_file("ppr", "background-" + hashlib.sha256(sample.encode()).hexdigest()[:12],
                                     BACKGROUND_FORMAT)


_FIELDS = ("object_field", "word_nodes", "word_mass", "grand", "objects", "words")


def _read(path: Path) -> Background | None:
    a = read_arrays(path, _FIELDS)
    if a is None:
        return None
    return Background(a["object_field"], a["word_nodes"], a["word_mass"], float(a["grand"]),
                      int(a["objects"]), int(a["words"]))


def _write(found: Background, path: Path) -> None:
    write_arrays(path, {name: getattr(found, name) for name in _FIELDS})
