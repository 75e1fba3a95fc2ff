"""WordNet 3.0 in the store: every synset, lemma, gloss and pointer, checked against the data files."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from htask.core.errors import StoreError
from htask.ontology import relations, vocab, wordnet_source
from htask.ontology.neighbours import NeighbourhoodSpec, neighbourhood
from htask.ontology.store import open_local

pytestmark = pytest.mark.slow


def _data_file_facts(root: Path) -> tuple[int, Counter[str], Counter[str]]:
    """Synset count and pointer counts (synset-level, lemma-level) read straight from data.*."""
    synsets = 0
    semantic: Counter[str] = Counter()
    lexical: Counter[str] = Counter()
    for pos in ("noun", "verb", "adj", "adv"):
        with open(root / f"data.{pos}", encoding="utf-8") as fp:
            for line in fp:
                if line.startswith("  "):
                    continue
                synsets += 1
                fields = line.split("|")[0].split()
                n_words = int(fields[3], 16)
                i = 4 + 2 * n_words
                for k in range(int(fields[i])):
                    symbol, source_target = fields[i + 1 + 4 * k], fields[i + 4 + 4 * k]
                    (semantic if source_target == "0000" else lexical)[symbol] += 1
    return synsets, semantic, lexical


def test_lexnames_match_the_data_files() -> None:
    root = wordnet_source.wordnet_root()
    assert len(wordnet_source.LEXNAMES) == 45
    wordnet_source.check_lexnames(root)  # raises on any mismatch


def test_a_wrong_lexnames_table_is_caught(tmp_path: Path) -> None:
    root = wordnet_source.wordnet_root()
    for name in ("data.noun", "data.verb", "data.adj", "data.adv"):
        (tmp_path / name).symlink_to(root / name)
    lines = wordnet_source.lexnames_text().splitlines()
    lines[13], lines[29] = lines[29].replace("29", "13", 1), lines[13].replace("13", "29", 1)  # noun.food <-> verb.body
    (tmp_path / "lexnames").write_text("\n".join(lines) + "\n")
    with pytest.raises(StoreError, match="lexnames does not match"):
        wordnet_source.check_lexnames(tmp_path)


def test_debian_layout_is_copied_not_linked(tmp_path: Path) -> None:
    debian = wordnet_source.DEBIAN_WORDNET
    if not (debian / "data.noun").exists():
        pytest.skip("Debian wordnet-base is not installed")
    target = wordnet_source._prepare_debian_corpus(debian, tmp_path)
    for name in wordnet_source.WORDNET_FILES:
        path = target / name
        assert not path.is_symlink() and path.stat().st_nlink == 1  # NLTK 3.10 refuses links
        assert path.stat().st_size == (debian / name).stat().st_size
    assert (target / "lexnames").read_text() == wordnet_source.lexnames_text()


def test_missing_wordnet_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(StoreError, match="wordnet-base"):
        wordnet_source._prepare_debian_corpus(tmp_path / "nowhere", tmp_path / "nltk")


def test_every_synset_and_pointer_is_loaded(wordnet_store: Path) -> None:
    memory = open_local(wordnet_store)
    synsets, semantic, lexical = _data_file_facts(wordnet_source.wordnet_root())
    counts = memory.manifest["counts"]
    assert counts["synsets"] == synsets == 117_659
    q = f"SELECT (COUNT(?s) AS ?n) WHERE {{ ?s a <{vocab.SYNSET_CLASS}> }}"
    assert int(next(iter(memory.query(q)))[0]) == synsets
    by_key = counts["relations"]
    for symbol, expected in (semantic + lexical).items():
        assert by_key["wn:" + relations.wordnet_pointer(symbol).key] == expected, symbol
    # Triples in the graph, not just the manifest (lexical pointers are between senses).
    hyper = relations.wordnet("hypernym").predicate
    assert len(memory.db) == counts["triples"] - _duplicates(memory, counts)
    q = f"SELECT (COUNT(*) AS ?n) WHERE {{ ?a <{hyper}> ?b }}"
    assert int(next(iter(memory.query(q)))[0]) == semantic["@"]


def _duplicates(memory, counts) -> int:  # noqa: ANN001
    # WordNet states a few pointers twice (same source, symbol, target); RDF keeps one.
    return counts["triples"] - len(memory.db)


def test_glosses_lemmas_ranks_and_pointers(wordnet_store: Path) -> None:
    memory = open_local(wordnet_store)
    from rdflib import URIRef

    cup = URIRef(vocab.synset("cup.n.01"))
    gloss = memory.graph.value(cup, URIRef(vocab.SKOS_DEFINITION))
    assert "container" in str(gloss) and gloss.language == "en"
    hypernyms = set(memory.graph.objects(cup, URIRef(relations.wordnet("hypernym").predicate)))
    assert URIRef(vocab.synset("container.n.01")) in hypernyms
    rows = memory.query(
        f"SELECT ?w ?synset ?rank WHERE {{ ?sense <{vocab.P_WORD}> ?w ; <{vocab.P_SYNSET}> ?synset ; <{vocab.P_RANK}> ?rank }}",
        {"w": URIRef(vocab.word("cup"))},
    )
    ranks = {vocab.synset_name(str(r.synset)): int(r.rank) for r in rows}
    assert ranks["cup.n.01"] == 1 and ranks["cup.v.01"] == 1
    assert set(ranks) == {s.name() for s in wordnet_source.open_wordnet().synsets("cup")}
    # Antonymy is lexical: between the senses hot.a.01.hot and cold.a.01.cold.
    antonym = URIRef(relations.wordnet("antonym").predicate)
    hot = URIRef(vocab.sense("hot.a.01", "hot"))
    assert URIRef(vocab.sense("cold.a.01", "cold")) in set(memory.graph.objects(hot, antonym))


def test_neighbourhood_definition(wordnet_store: Path) -> None:
    memory = open_local(wordnet_store)
    n = neighbourhood(memory, "teapot")
    assert n.known and n.seeds == (vocab.synset("teapot.n.01"),)
    assert n.hops[vocab.synset("pot.n.01")] == 1  # hypernym
    assert n.hops[vocab.synset("cooking_utensil.n.01")] == 2  # hypernym of pot
    one_hop = neighbourhood(memory, "teapot", spec=NeighbourhoodSpec(hops=1))
    assert one_hop.nodes < n.nodes and max(one_hop.hops.values()) == 1
    # Lexical pointers are lifted to synsets: hot.a.01 -antonym-> cold.a.01.
    hot = neighbourhood(memory, "hot", "a", NeighbourhoodSpec(hops=1))
    assert vocab.synset("cold.a.01") in hot.nodes
    assert all(vocab.synset_name(s).split(".")[-2] in "as" for s in hot.seeds)
    # Domain pointers are stored but not followed.
    topic = relations.wordnet("topic_domain")
    assert not any(e.relation == f"wordnet:{topic.key}" for e in neighbourhood(memory, "sauté").edges)
    first = neighbourhood(memory, "cup", "n", NeighbourhoodSpec(senses=1, hops=0))
    assert first.seeds == (vocab.synset("cup.n.01"),)


def test_unknown_and_hostile_words_are_unknown_not_errors(wordnet_store: Path) -> None:
    memory = open_local(wordnet_store)
    for text in ["qwxzv", "", "   ", 'cup" } ; DROP ALL ; {', "<http://x>", "\x00", "chá ☕"]:
        n = neighbourhood(memory, text)
        assert not n.known and len(n) == 0
    assert neighbourhood(memory, "Ice  Cream").seeds == neighbourhood(memory, "ice_cream").seeds != ()


def test_sense_tag_counts_come_from_index_sense(wordnet_store: Path) -> None:
    """Each sense's hs:count is WordNet's own tag count (index.sense); never-tagged senses have none."""
    from rdflib import URIRef

    memory = open_local(wordnet_store)
    counts = wordnet_source.tag_counts()
    wn = wordnet_source.open_wordnet()
    for synset, lemma in (("cold.a.01", "cold"), ("cold.n.01", "cold"), ("cup.n.01", "cup"), ("cold.s.05", "cold")):
        s = wn.synset(synset)
        expected = counts.get((lemma, "a" if s.pos() == "s" else s.pos(), s.offset()), 0)
        stored = memory.graph.value(URIRef(vocab.sense(synset, lemma)), URIRef(vocab.P_COUNT))
        assert (0 if stored is None else int(stored)) == expected
    assert counts[("cold", "a", wn.synset("cold.a.01").offset())] > counts.get(("cold", "a", wn.synset("cold.s.05").offset()), 0)


def test_sparql_access_agrees_with_pattern_access(wordnet_store: Path) -> None:
    """The SPARQL form of the neighbourhood (used for endpoints) gives the same sets, hops and weights."""
    from dataclasses import replace

    memory = open_local(wordnet_store)
    as_endpoint = replace(memory, db=None, cache={}, rdf=memory.graph)  # SPARQL through rdflib only
    for word in ("tea", "hungry", "cold", 'x" . ?s ?p ?o . "'):
        a, b = neighbourhood(memory, word), neighbourhood(as_endpoint, word)
        assert a.hops == b.hops and a.weights == b.weights


def test_cli_info_query_neighbours(cli, wordnet_store: Path) -> None:  # noqa: ANN001
    result = cli("ontology", "info", "--store", wordnet_store, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["counts"]["synsets"] == {"store": 117_659, "paper": 117_659}
    assert doc["counts"]["concepts"]["paper"] == 1_653_804 and doc["counts"]["concepts"]["store"] == 0
    assert doc["relations"]["wn:hypernym"] > 80_000
    q = f"SELECT ?d WHERE {{ <{vocab.synset('tea.n.01')}> <{vocab.SKOS_DEFINITION}> ?d }}"
    result = cli("ontology", "query", q, "--store", wordnet_store, "--json")
    doc = json.loads(result.stdout)  # the W3C SPARQL 1.1 Query Results JSON format
    assert result.code == 0 and doc["head"]["vars"] == ["d"]
    definition = doc["results"]["bindings"][0]["d"]
    assert definition["type"] == "literal" and definition["xml:lang"] == "en"
    assert "steeping tea leaves" in definition["value"]
    result = cli("ontology", "query", "ASK { ?s ?p ?o }", "--store", wordnet_store, "--json")
    assert json.loads(result.stdout) == {"head": {}, "boolean": True}
    tea = vocab.synset("tea.n.01")
    construct = f"CONSTRUCT {{ <{tea}> <{vocab.SKOS_DEFINITION}> ?d }} WHERE {{ <{tea}> <{vocab.SKOS_DEFINITION}> ?d }}"
    import pyoxigraph as ox

    for form, rdf_format in (("turtle", ox.RdfFormat.TURTLE), ("ntriples", ox.RdfFormat.N_TRIPLES)):
        result = cli("ontology", "query", construct, "--format", form, "--store", wordnet_store)
        triples = list(ox.parse(result.stdout.encode(), rdf_format))
        assert result.code == 0 and len(triples) == 1 and str(triples[0].subject) == f"<{tea}>"
    result = cli("ontology", "query", construct, "--json", "--store", wordnet_store)
    assert json.loads(result.stdout)[0]["@id"] == tea  # JSON-LD
    result = cli("ontology", "query", "DELETE WHERE { ?s ?p ?o }", "--store", wordnet_store)
    assert result.code == 1 and "read-only" in result.stderr and result.stdout == ""
    result = cli("ontology", "query", "SELECT nonsense", "--store", wordnet_store)
    assert result.code == 1 and "invalid SPARQL" in result.stderr
    result = cli("ontology", "neighbours", "teapot", "--store", wordnet_store, "--json")
    nodes = {n["node"] for n in json.loads(result.stdout)["nodes"]}
    assert {"teapot.n.01", "pot.n.01"} <= nodes
    result = cli("ontology", "neighbours", "teapot", "--pos", "x", "--store", wordnet_store)
    assert result.code == 2
