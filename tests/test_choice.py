"""Algorithm 1 (skill choice), the paper's percentages, and the project-written object knowledge."""

from __future__ import annotations

import re

from htask.agent.choice import ScoredPair, choose, shares, skill_of
from htask.ontology.objects import load_object_concepts, objects_path, skill_use_triples, skill_uses

USES = {"tea": ("cup", "tea", "sugar"), "sandwich": ("bread", "meat", "lettuce", "cheese")}


def pairs(word: str, row: dict[str, float | None]) -> list[ScoredPair]:
    return [ScoredPair(word, item, s) for item, s in row.items()]


def test_best_object_picks_its_skill() -> None:
    c = choose(pairs("hungry", {"bread": 0.3, "cup": 0.1, "tea": 0.05}), USES)
    assert (c.chosen_object, c.skill) == ("bread", "sandwich")
    assert abs(c.confidence - 0.3 / 0.45) < 1e-9


def test_object_no_skill_uses_is_skipped() -> None:
    c = choose(pairs("hot", {"teapot": 0.9, "cup": 0.2, "bread": 0.1}), USES)
    assert c.chosen_object == "cup" and c.skill == "tea"
    assert c.skipped == ("teapot",)


def test_best_over_all_words() -> None:
    ps = pairs("need", {"bread": 0.02, "tea": 0.01}) + pairs("drink", {"bread": 0.01, "tea": 0.2})
    c = choose(ps, USES)
    assert (c.word, c.chosen_object, c.skill) == ("drink", "tea", "tea")


def test_unknown_and_unrelated_choose_nothing() -> None:
    assert choose(pairs("durst", {"bread": None, "tea": None}), USES).skill is None
    nothing = choose(pairs("x", {"bread": 0.0, "tea": 0.0}), USES)
    assert nothing.skill is None and nothing.confidence == 0.0
    only_teapot = choose(pairs("pot", {"teapot": 0.5, "bread": 0.0}), USES)
    assert only_teapot.skill is None and "teapot" in only_teapot.reason


def test_shares_are_the_papers_percentages() -> None:
    s = shares({"tea": 3.0, "cup": 1.0, "bread": None})
    assert s == {"tea": 0.75, "cup": 0.25}
    assert shares({"tea": 0.0}) == {"tea": 0.0}


def test_ties_keep_column_order() -> None:
    c = choose(pairs("w", {"cup": 0.5, "bread": 0.5}), USES)
    assert c.chosen_object == "cup"


def test_skill_uses_come_from_the_recipes() -> None:
    from htask.recipes.loader import load_builtin_recipes

    recipes = load_builtin_recipes()
    uses = skill_uses(recipes)
    assert set(uses["tea"]) == {"cup", "tea", "sugar"}
    assert set(uses["sandwich"]) == {"bread", "meat", "lettuce", "cheese"}
    assert "teapot" not in skill_of(uses)
    assert ("http://htask.invalid/skill/tea", "http://htask.invalid/schema#uses",
            "http://htask.invalid/object/cup") in skill_use_triples(recipes)


def test_every_scene_category_has_a_concept() -> None:
    from htask.recipes.scene import builtin_scene_names, resolve_scene

    concepts = load_object_concepts()
    for name in builtin_scene_names():
        for category in resolve_scene(name).categories:
            assert concepts[category].synset and concepts[category].concept, category
    assert concepts["tea"].synset == "tea.n.01"  # the beverage, by its gloss
    assert concepts["lettuce"].synset == "lettuce.n.03"  # the leaves, not the plant genus


def test_project_knowledge_never_mentions_utterance_words() -> None:
    """objects.ttl may only say what objects are; what people say is WordNet's and ConceptNet's business."""
    text = objects_path().read_text(encoding="utf-8").lower()
    body = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
    words = set(re.findall(r"[a-z]+", text))  # comments included
    for banned in ("hungry", "hunger", "thirsty", "thirst", "cold", "hot", "drink", "food", "eat",
                   "burger", "warm", "starving", "feeling"):
        assert banned not in words, banned
    # and nothing but category -> concept statements
    predicates = set(re.findall(r"\b(hs:\w+|rdfs:\w+)\b", body))
    assert predicates <= {"hs:objectcategory", "hs:synset", "hs:concept", "rdfs:label"}
