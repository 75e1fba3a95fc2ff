"""The ``ppr`` measure's profiles: what a word and an item keep of their walks, and their cosine.

Why this module exists: the cosine of two personalized PageRank vectors needs
a walk from each term, and a walk over the whole store graph costs about
0.2 s (WordNet) to 0.5 s (with ConceptNet) - far too slow to answer a remark.
Two facts make it cheap without changing what is computed:

* The walk is linear in its restart vector: ``walk(s) = L s``.  So the dot
  product of a word's walk with an item's walk ``p`` is ``s · (Lᵀ p)``.  An
  item keeps its *field* ``Lᵀ p`` (one backward walk, done once and cached on
  disk for the object categories), and a word's overlap with it is a sum over
  the word's few seed synsets: exact, and microseconds.
* The cosine also needs the word walk's norm.  The norm is dominated by the
  mass near the seeds, which a local push (:meth:`WalkGraph.push`) settles
  while visiting only a few thousand nodes, in milliseconds.  The push
  under-estimates the far mass, so the norm comes out slightly low (about 1%
  at ``PUSH_EPSILON``; ``python -m bench.scoring`` measures it against full
  walks).  The norm is the same for every item of a row, so which item a word
  is closest to - and so the skill chosen - does not depend on it at all.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core import progress
from htask.ontology.cache import read_arrays, write_arrays

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

    from htask.ontology.ppr import WalkGraph
    from htask.ontology.store import SemanticMemory

ITEM_CACHE_FORMAT = 2


@dataclass(frozen=True)
class ItemWalk:
    """An item's walk, kept as its field Lᵀp and its norm |p|."""

    field: np.ndarray
    norm: float


@dataclass(frozen=True)
class WordWalk:
    """A word's restart vector (seed nodes, mass) and the near part of its walk (from the push)."""

    nodes: np.ndarray
    mass: np.ndarray
    near_nodes: np.ndarray
    near_mass: np.ndarray
    norm: float  # |near_mass|: the walk's norm, as the push estimates it


def _word(nodes: np.ndarray, mass: np.ndarray, near_nodes: np.ndarray, near_mass: np.ndarray) -> WordWalk:
    import numpy as np

    return WordWalk(nodes, mass, near_nodes, near_mass, float(np.linalg.norm(near_mass)))


def word_walk(graph: WalkGraph, seeds: dict[str, float]) -> WordWalk | None:
    """The word side of the cosine; None when no seed is in the graph."""
    import numpy as np

    known = graph.seed_rows(seeds)
    pushed = graph.push_rows(known)  # None exactly when no seed is in the graph
    if pushed is None:
        return None
    nodes = np.fromiter(known.keys(), dtype=np.int64, count=len(known))
    mass = np.fromiter(known.values(), dtype=np.float64, count=len(known))
    return _word(nodes, mass / mass.sum(), *pushed)


def combine(walks: list[tuple[float, WordWalk]]) -> WordWalk | None:
    """The walk from several words at once (weight, walk), by linearity: no further push."""
    import numpy as np

    walks = [(w, walk) for w, walk in walks if walk is not None and w > 0]
    if not walks:
        return None
    total = sum(w for w, _ in walks)

    def merge(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
        nodes, inverse = np.unique(np.concatenate([n for n, _ in parts]), return_inverse=True)
        return nodes, np.bincount(inverse, weights=np.concatenate([v for _, v in parts]), minlength=nodes.size)

    seeds = merge([(walk.nodes, walk.mass * (w / total)) for w, walk in walks])
    near = merge([(walk.near_nodes, walk.near_mass * (w / total)) for w, walk in walks])
    return _word(seeds[0], seeds[1], near[0], near[1])


def cosine(word: WordWalk | None, item: ItemWalk | None) -> float | None:
    """cos(walk(word), walk(item)) = (s · Lᵀp) / (|walk(word)| |p|); None when either is unknown."""
    if word is None or item is None:
        return None
    if word.norm == 0 or item.norm == 0:
        return 0.0
    return float(word.mass @ item.field[word.nodes]) / (word.norm * item.norm)


OBJECT_FIELDS_STAGE = "object fields (once per store)"


def item_walks(memory: SemanticMemory, graph: WalkGraph, seeds: list[dict[str, float]],
               persist: list[bool]) -> list[ItemWalk | None]:
    """Item profiles for each seed set, batched; those marked ``persist`` are cached on disk.

    Object categories are scored in every remark, so their fields are kept
    under the cache directory (keyed by the store's manifest and the seeds);
    other words given as ``--items`` are computed per process.
    """
    import numpy as np

    out: list[ItemWalk | None] = [None] * len(seeds)
    todo: list[int] = []
    for i, seed in enumerate(seeds):
        if not any(iri in graph.index for iri in seed):
            continue
        cached = _read(_path(memory, seed)) if persist[i] else None
        if cached is not None and cached.field.shape[0] == graph.size:
            out[i] = cached
        else:
            todo.append(i)
    # The objects' fields are made once per store, and even a table's eight take seconds (30 steps
    # of a 2.7-million-edge product, forward and back), so they are a stage; --items words are quick.
    announce = any(persist[i] for i in todo)
    for start in range(0, len(todo), 32):
        if announce:
            progress.report(OBJECT_FIELDS_STAGE, start, len(todo))
        chunk = todo[start:start + 32]
        walks = graph.personalized_many([seeds[i] for i in chunk])
        fields = graph.fields(walks)
        for col, i in enumerate(chunk):
            item = ItemWalk(fields[:, col].astype(np.float32), float(np.linalg.norm(walks[:, col])))
            out[i] = item
            if persist[i]:
                _write(item, _path(memory, seeds[i]))
    if announce:
        progress.report(OBJECT_FIELDS_STAGE, len(todo), len(todo))
    return out


def _path(memory: SemanticMemory, seeds: dict[str, float]) -> Path:
    from htask.ontology.ppr import GRAPH_FORMAT

    text = json.dumps({"seeds": sorted(seeds.items()), "graph": GRAPH_FORMAT}, sort_keys=True)
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    return memory.derived_cache_file("ppr", f"item-{digest}", ITEM_CACHE_FORMAT)


def _read(path: Path) -> ItemWalk | None:
    arrays = read_arrays(path, ("field", "norm"))
    return None if arrays is None else ItemWalk(arrays["field"], float(arrays["norm"]))


def _write(item: ItemWalk, path: Path) -> None:
    write_arrays(path, {"field": item.field, "norm": item.norm})
