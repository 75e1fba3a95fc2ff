"""docs/tutorial.md stays true: the coffee recipe validates, its tree is as shown, and `htask say` picks it."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from htask.recipes.scene import load_scene

REPO = Path(__file__).resolve().parents[1]
TUTORIAL = REPO / "docs" / "tutorial.md"
COFFEE_SCENE = REPO / "tests" / "data" / "coffee-table.yaml"


def test_tutorial_shows_the_recipe_as_shipped() -> None:
    text = TUTORIAL.read_text(encoding="utf-8")
    recipe = (REPO / "recipes" / "coffee.yaml").read_text(encoding="utf-8")
    body = recipe[recipe.index("htask_format:"):]
    assert body.strip() in text, "docs/tutorial.md's coffee recipe differs from recipes/coffee.yaml"


def test_coffee_recipe_validates_and_its_tree_is_as_documented(cli) -> None:
    result = cli("validate-recipe", "recipes/coffee.yaml")
    assert result.code == 0, result.stderr
    infix = cli("tree", "recipes/coffee.yaml", "--format", "infix")
    assert infix.code == 0
    assert infix.stdout.strip() in TUTORIAL.read_text(encoding="utf-8")


def test_coffee_scene_has_the_coffee_things() -> None:
    scene = load_scene(COFFEE_SCENE)
    assert {"mug", "coffee", "milk", "cream"} <= set(scene.categories)
    assert {o.instance for o in scene.objects} >= {"Mug", "Coffee", "Milk", "Cream"}


@pytest.mark.slow
def test_say_picks_the_taught_skill(cli, request) -> None:
    from _store_access import store_location

    location = store_location(request, "wordnet")
    result = cli("say", "I need some caffeine", "--scene", str(COFFEE_SCENE), "--robot", "none",
                 "--store", location, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["decision"]["proposed"] == "coffee" and doc["chosen_object"] in ("mug", "coffee", "milk", "cream")
    # The calibrated decision acts when it is nearly sure and otherwise offers the one likely skill.
    assert doc["reply"] in ("I'll make you a coffee.", "Shall I make you a coffee?") and doc["execution"] is None
    assert doc["skill"] == ("coffee" if doc["decision"]["kind"] == "act" else None)


@pytest.mark.slow
def test_chat_says_what_is_missing_for_coffee_on_table_1(cli, request, monkeypatch) -> None:
    from _store_access import store_location

    location = store_location(request, "wordnet")
    monkeypatch.setattr("sys.stdin", io.StringIO("Oh.\ncoffee, please\n"))
    result = cli("chat", "--robot", "none", "--store", location)
    assert result.code == 0, result.stderr
    said = [line for line in result.stdout.splitlines() if line.startswith("robot> ")]
    assert "coffee" not in said[0]  # not offered: table-1 has none of its things
    assert "any mug, coffee and milk on the table" in said[1] and "won't start" in said[1]


def _yaml_blocks_after(text: str, marker: str) -> list[str]:
    """The ```yaml blocks of the tutorial section that starts at ``marker``."""
    section = text[text.index(marker):]
    blocks, rest = [], section
    while "```yaml\n" in rest:
        rest = rest[rest.index("```yaml\n") + len("```yaml\n"):]
        blocks.append(rest[:rest.index("```")])
        rest = rest[rest.index("```") + 3:]
    return blocks


@pytest.mark.slow
def test_a_skill_from_a_folder_outside_the_checkout(cli, request, tmp_path, monkeypatch) -> None:
    """Section 7: the tutorial's own recipe and scene, in a user folder, and `htask say` picks the skill."""
    from _store_access import store_location

    recipe, scene = _yaml_blocks_after(TUTORIAL.read_text(encoding="utf-8"), "## 7. A skill of your own")
    folder = tmp_path / "my-skills"
    (folder / "scenes").mkdir(parents=True)
    (folder / "juice.yaml").write_text(recipe, encoding="utf-8")
    (folder / "scenes" / "breakfast.yaml").write_text(scene, encoding="utf-8")
    assert REPO not in folder.parents
    assert cli("validate-recipe", folder / "juice.yaml").code == 0
    infix = cli("tree", "juice", "--recipes", folder, "--format", "infix")
    assert infix.code == 0 and infix.stdout.strip() == "((PicknPlace Glass) THEN (PicknPlace Juice))"
    location = store_location(request, "conceptnet")
    result = cli("say", "I am thirsty", "--recipes", folder, "--scene", "breakfast", "--robot", "none",
                 "--store", location, "--json")
    assert result.code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["skill"] == "juice" and doc["chosen_object"] in ("glass", "juice")
    # The same folder through $HTASK_RECIPES, without --recipes.
    monkeypatch.setenv("HTASK_RECIPES", str(folder))
    again = cli("say", "I am thirsty", "--scene", "breakfast", "--robot", "none", "--store", location, "--json")
    assert again.code == 0 and json.loads(again.stdout)["skill"] == "juice"
