"""The cached synset pointer graph answers exactly what the store's queries answer."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from htask.ontology import store_access, synset_graph
from htask.ontology.store import open_local


@pytest.mark.slow
def test_cached_graph_equals_the_store_queries_and_survives_a_reload(wordnet_store: Path) -> None:
    memory = open_local(wordnet_store)
    access = store_access.access(memory)
    graph = synset_graph.load(memory, store_access.SYNSET_POINTERS, store_access.SENSE_POINTERS)
    assert len(graph.iris) > 100_000
    sample = random.Random(7).sample(graph.iris, 400)
    for synset in sample:
        assert set(graph.edges([synset])) == set(access.query_synset_edges([synset])), synset
    memory.cache.pop("synset.graph")
    reloaded = synset_graph.load(memory, store_access.SYNSET_POINTERS, store_access.SENSE_POINTERS)
    assert synset_graph.cache_file(memory).exists()
    assert reloaded.iris == graph.iris
    assert (reloaded.targets == graph.targets).all() and (reloaded.kinds == graph.kinds).all()


def test_a_corrupt_cache_file_is_not_used(tmp_path: Path) -> None:
    broken = tmp_path / "synsets.npz"
    broken.write_bytes(b"not a numpy archive")
    assert synset_graph._read(broken) is None
