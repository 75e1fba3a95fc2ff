"""ConceptNet import: English edges with weights, negation kept out of neighbourhoods."""

from __future__ import annotations

import gzip
from pathlib import Path

import pytest

from conftest import REPO
from htask.core.errors import StoreError
from htask.ontology import relations, vocab
from htask.ontology.conceptnet_source import ConceptNetReader
from htask.ontology.neighbours import neighbourhood
from htask.ontology.store import open_local


def _english_rows(path: Path) -> list[list[str]]:
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as fp:
        rows = [line.rstrip("\n").split("\t") for line in fp]
    return [r for r in rows if r[2].startswith("/c/en/") and r[3].startswith("/c/en/")]


# Lines in the official 5.7 layout, written here: sense suffixes, several languages, rich JSON.
OFFICIAL_LAYOUT = [
    '/a/[/r/Antonym/,/c/en/quiz/n/wikt/en_1/,/c/en/answer/]\t/r/Antonym\t/c/en/quiz/n/wikt/en_1\t/c/en/answer'
    '\t{"dataset": "/d/wiktionary/en", "license": "cc:by-sa/4.0", "sources": [{"contributor": '
    '"/s/resource/wiktionary/en"}], "weight": 1.0}',
    '/a/[/r/AtLocation/,/c/en/oats/,/c/en/farm/n/]\t/r/AtLocation\t/c/en/oats\t/c/en/farm/n\t{"dataset": '
    '"/d/conceptnet/4/en", "license": "cc:by/4.0", "surfaceText": "You find [[oats]] on [[a farm]]", "weight": 2.0}',
    '/a/[/r/IsA/,/c/fr/chat/,/c/en/cat/]\t/r/IsA\t/c/fr/chat\t/c/en/cat\t{"dataset": "/d/wiktionary/fr", "weight": 1.0}',
    '/a/[/r/Synonym/,/c/ja/猫/,/c/ja/ねこ/]\t/r/Synonym\t/c/ja/猫\t/c/ja/ねこ\t{"dataset": "/d/jmdict", "weight": 1.0}',
    '/a/[/r/RelatedTo/,/c/en/tea/n/wn/food/,/c/en/leaf/]\t/r/RelatedTo\t/c/en/tea/n/wn/food\t/c/en/leaf'
    '\t{"dataset": "/d/wordnet/3.1", "weight": 0.5}',
]


def _official_samples() -> list[Path | None]:
    """The lines above (None), and ../shared's sample of the real dump where it is present."""
    real = REPO.parent / "shared" / "conceptnet" / "conceptnet5-sample-assertions.csv"
    return [None] + ([real] if real.exists() else [])


@pytest.mark.parametrize("sample", _official_samples(), ids=lambda p: "written-here" if p is None else "shared")
def test_official_layout_keeps_english_only(sample: Path | None, tmp_path: Path) -> None:
    path = sample
    if path is None:
        path = tmp_path / "official.csv"
        path.write_text("\n".join(OFFICIAL_LAYOUT) + "\n", encoding="utf-8")
    reader = ConceptNetReader(path)
    kept = list(reader.assertions())
    english = _english_rows(path)
    assert len(kept) == len(english) and 0 < len(kept) < reader.counts.lines
    assert reader.counts.skipped_not_english == reader.counts.lines - len(english)
    # Sense suffixes are dropped: /c/en/test/n/wikt/en_1 is the concept "test".
    first = kept[0]
    assert english[0][2].startswith(f"/c/en/{first.start}/") or english[0][2] == f"/c/en/{first.start}"
    assert all("/" not in a.start and "/" not in a.end for a in kept)


def test_weights_and_negation_in_the_triples(tmp_path: Path) -> None:
    data = tmp_path / "tiny.csv.gz"
    lines = [
        "/a/[/r/IsA/,/c/en/tea/n/,/c/en/drink/]\t/r/IsA\t/c/en/tea/n\t/c/en/drink\t{\"weight\": 2.5}",
        "/a/[/r/IsA/,/c/en/tea/,/c/en/drink/]\t/r/IsA\t/c/en/tea\t/c/en/drink\t{\"weight\": 1.0}",
        "/a/[/r/NotIsA/,/c/en/tea/,/c/en/food/]\t/r/NotIsA\t/c/en/tea\t/c/en/food\t{\"weight\": 1.0}",
        "/a/[/r/UsedFor/,/c/en/cup/,/c/en/tea/]\t/r/UsedFor\t/c/en/cup\t/c/en/tea\t{\"weight\": 1.0}",
        "/a/[/r/IsA/,/c/fr/thé/,/c/en/tea/]\t/r/IsA\t/c/fr/thé\t/c/en/tea\t{\"weight\": 1.0}",
    ]
    data.write_bytes(gzip.compress(("\n".join(lines) + "\n").encode()))
    reader = ConceptNetReader(data)
    text = "".join(reader.iter_ntriples())
    assert reader.counts.edges == 4 and reader.counts.skipped_not_english == 1 and reader.counts.negated_edges == 1
    assert reader.counts.concepts == 4  # tea, drink, food, cup
    import pyoxigraph as ox

    db = ox.Store()
    db.load(text.encode(), ox.RdfFormat.N_TRIPLES)
    is_a = relations.conceptnet("/r/IsA").predicate
    tea, drink = vocab.concept("tea"), vocab.concept("drink")
    assert ox.Quad(ox.NamedNode(tea), ox.NamedNode(is_a), ox.NamedNode(drink)) in db
    weights = [q.object.value for q in db.quads_for_pattern(None, ox.NamedNode(vocab.P_WEIGHT), None, None)]
    assert sorted(float(w) for w in weights) == [1.0, 2.5]  # both assertions of tea IsA drink
    assert relations.conceptnet("/r/NotIsA").negated and not relations.conceptnet("/r/NotIsA").neighbourhood


@pytest.mark.parametrize(
    "content, message",
    [
        (b"only\tthree\tfields\n", "not a ConceptNet assertion"),
        (gzip.compress(b"/a/x\t/r/IsA\t/c/en/a\t/c/en/b\t{\"weight\": 1.0}\n" * 1000)[:-40], "cannot read"),
    ],
)
def test_corrupt_files_fail_with_the_line(tmp_path: Path, content: bytes, message: str) -> None:
    path = tmp_path / "bad.csv.gz"
    path.write_bytes(content)
    with pytest.raises(StoreError, match=message):
        list(ConceptNetReader(path).assertions())


@pytest.mark.slow
def test_conceptnet_store_neighbourhoods(conceptnet_store: Path) -> None:
    memory = open_local(conceptnet_store)
    counts = memory.manifest["counts"]
    assert counts["conceptnet_edges"] == 488_014
    assert counts["relations"]["cn:NotDesires"] == 4043
    tea = neighbourhood(memory, "tea")
    assert vocab.concept("tea") in tea.seeds and vocab.synset("tea.n.01") in tea.seeds  # both sources meet at "tea"
    assert all(not (e.relation.startswith("conceptnet:Not")) for e in tea.edges)
    # A negated edge exists for some concept, and is never followed.
    import pyoxigraph as ox

    not_desires = relations.conceptnet("/r/NotDesires").predicate
    q = next(iter(memory.db.quads_for_pattern(None, ox.NamedNode(not_desires), None, None)))
    subject = vocab.concept_text(q.subject.value)
    n = neighbourhood(memory, subject)
    assert q.object.value not in n.nodes or any(
        e.target == q.object.value and not e.relation.startswith("conceptnet:Not") for e in n.edges
    )
    weights = [w for node, w in tea.weights.items() if node.startswith(vocab.CN_CONCEPT_EN)]
    assert max(weights) > 1.0  # ConceptNet 4 vote counts come through


@pytest.mark.slow
def test_sparql_access_agrees_on_conceptnet_weights(conceptnet_store: Path) -> None:
    """The endpoint (SPARQL) form reads ConceptNet edges and weights exactly as the pattern form."""
    from dataclasses import replace

    memory = open_local(conceptnet_store)
    as_endpoint = replace(memory, db=None, cache={}, rdf=memory.graph)  # SPARQL through rdflib only
    for word in ("tea", "thirst", "cold"):
        a, b = neighbourhood(memory, word), neighbourhood(as_endpoint, word)
        assert a.hops == b.hops and a.weights == b.weights
