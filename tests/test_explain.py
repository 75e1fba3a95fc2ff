"""``--explain``: bounded bidirectional search over the neighbourhood relations, rendered with their templates."""

from __future__ import annotations

import pyoxigraph as ox
import pytest

from htask.ontology import relations, vocab
from htask.ontology.explain import find_paths, item_seeds
from htask.ontology.store import SemanticMemory

N = ox.NamedNode


def _sense(db: ox.Store, synset: str, lemma: str) -> str:
    sense = vocab.sense(synset, lemma)
    db.add(ox.Quad(N(sense), N(vocab.P_WORD), N(vocab.word(lemma))))
    db.add(ox.Quad(N(sense), N(vocab.P_SYNSET), N(vocab.synset(synset))))
    return sense


def _edge(db: ox.Store, name: str, start: str, rel: str, end: str) -> None:
    e = N(vocab.EDGE + name)
    db.add(ox.Quad(e, N(vocab.P_EDGE_SUBJECT), N(vocab.concept(start))))
    db.add(ox.Quad(e, N(vocab.P_EDGE_OBJECT), N(vocab.concept(end))))
    db.add(ox.Quad(e, N(vocab.P_EDGE_RELATION), N(vocab.conceptnet_relation(rel))))
    db.add(ox.Quad(e, N(vocab.P_WEIGHT), ox.Literal("1.0", datatype=N(vocab.XSD_DOUBLE))))
    for c in (start, end):
        db.add(ox.Quad(N(vocab.concept(c)), N(vocab.RDF_TYPE), N(vocab.CONCEPT_CLASS)))


def mini_memory(with_conceptnet: bool) -> SemanticMemory:
    """A made-up graph: thirsty -(derivation)- thirst -(attribute)- beverage <-(hypernym)- tea, plus decoys."""
    db = ox.Store()
    s_thirsty = _sense(db, "thirsty.a.02", "thirsty")
    s_thirst = _sense(db, "thirst.n.01", "thirst")
    _sense(db, "tea.n.01", "tea")
    _sense(db, "beverage.n.01", "beverage")
    db.add(ox.Quad(N(s_thirsty), N(vocab.wordnet_relation("derivation")), N(s_thirst)))
    db.add(ox.Quad(N(vocab.synset("thirst.n.01")), N(vocab.wordnet_relation("attribute")), N(vocab.synset("beverage.n.01"))))
    db.add(ox.Quad(N(vocab.synset("tea.n.01")), N(vocab.wordnet_relation("hypernym")), N(vocab.synset("beverage.n.01"))))
    # a topic-domain shortcut: stored, but not a neighbourhood relation, so never walked
    db.add(ox.Quad(N(vocab.synset("thirst.n.01")), N(vocab.wordnet_relation("topic_domain")), N(vocab.synset("tea.n.01"))))
    if with_conceptnet:
        _edge(db, "a", "thirsty", "RelatedTo", "drink")
        _edge(db, "b", "drink", "IsA", "tea")
        _edge(db, "c", "thirsty", "NotIsA", "tea")  # negated: must not be a one-step shortcut
    return SemanticMemory(location="memory", manifest={}, db=db)


SEEDS = [vocab.synset("tea.n.01"), vocab.concept("tea")]


def test_wordnet_path_is_found_and_each_step_reads_as_its_template() -> None:
    paths = find_paths(mini_memory(False), ["thirsty"], SEEDS, item="tea")
    assert len(paths) == 1
    path = paths[0]
    assert path.short() == "thirsty -> thirst -> beverage -> tea"
    assert [s.relation for s in path.steps] == ["word_sense", "wordnet:derivation", "wordnet:attribute", "wordnet:hypernym"]
    texts = [s.text for s in path.steps]
    assert texts[1] == relations.wordnet("derivation").explain("thirsty (thirsty.a.02)", "thirst (thirst.n.01)")
    assert texts[2] == "thirst.n.01 is an attribute value of beverage.n.01"
    # walked against its stored direction, the hypernym still reads as stored
    assert texts[3] == "tea.n.01 is a kind of beverage.n.01"


def test_shortest_path_wins_and_negated_edges_are_ignored() -> None:
    paths = find_paths(mini_memory(True), ["thirsty"], SEEDS, item="tea")
    assert paths[0].short() == "thirsty -> drink -> tea"
    assert [s.text for s in paths[0].steps][1:] == ["/c/en/thirsty is related to /c/en/drink",
                                                   "/c/en/drink is a kind of /c/en/tea"]
    assert all("not" not in s.relation.lower() for p in paths for s in p.steps)


def test_bounds_are_respected() -> None:
    memory = mini_memory(False)
    assert find_paths(memory, ["thirsty"], SEEDS, max_hops=3) == []
    assert find_paths(memory, ["thirsty"], SEEDS, max_hops=4)
    assert find_paths(memory, ["unheard"], SEEDS) == []


def test_item_seeds_are_the_scored_neighbourhood_seeds() -> None:
    memory = mini_memory(True)
    # noun senses of the word, plus its ConceptNet concept: what N(tea) starts from when scoring
    assert item_seeds(memory, "tea") == sorted([vocab.synset("tea.n.01"), vocab.concept("tea")])


@pytest.mark.slow
def test_explain_on_the_real_store(request) -> None:
    from _store_access import store_location

    from htask.ontology.explain import explain
    from htask.agent.choice import understand
    from htask.ontology.store import open_memory
    from htask.recipes.scene import resolve_scene

    memory = open_memory(store_location(request, "wordnet"), build_if_missing=False)
    from htask.ontology.objects import skill_uses
    from htask.recipes.loader import load_builtin_recipes

    u = understand("I need some food", resolve_scene("table-1"), memory, uses=skill_uses(load_builtin_recipes()))
    result = explain(memory, u, item="bread")
    food = [p for p in result.paths if p.word == "food"]
    assert food, result.notes
    for path in food:
        assert path.steps[0].source == vocab.word("food")
        assert path.steps[-1].target in item_seeds(memory, "bread")
        for a, b in zip(path.steps, path.steps[1:]):
            assert a.target == b.source  # a connected chain
        for step in path.steps[1:]:
            source, key = step.relation.split(":")
            assert source in ("wordnet", "conceptnet") and key


@pytest.mark.slow
def test_say_explain_json_and_text(cli, request) -> None:
    import json

    from _store_access import store_location

    location = store_location(request, "wordnet")
    result = cli("say", "I need some food", "--robot", "none", "--explain", "--store", location, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    explanation = doc["explanation"]
    assert explanation["item"] == doc["chosen_object"]
    assert explanation["paths"] and explanation["paths"][0]["word"] == "food"  # the deciding word first
    for path in explanation["paths"]:
        assert path["length"] == len(path["steps"]) and path["path"].startswith(path["word"])
    text = cli("say", "I need some food", "--robot", "none", "--explain", "--store", location)
    assert text.code == 0 and f"Why {doc['chosen_object']}:" in text.stdout
    assert explanation["paths"][0]["steps"][-1]["text"] in text.stdout
