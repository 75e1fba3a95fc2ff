"""User recipe folders: --recipes DIR, $HTASK_RECIPES and the config folder, before the built-in skills."""

from __future__ import annotations

from pathlib import Path

import pytest

from htask.core.errors import InvalidInput
from htask.recipes.library import load_library, search_folders

REPO = Path(__file__).resolve().parents[1]


def _recipe(folder: Path, skill: str, name: str, *, file: str | None = None) -> Path:
    """A copy of the shipped tea recipe under another skill id and name."""
    text = (REPO / "recipes" / "tea.yaml").read_text(encoding="utf-8")
    text = text.replace("skill: tea", f"skill: {skill}").replace("name: Make tea", f"name: {name}")
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / (file or f"{skill}.yaml")
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(autouse=True)
def _no_user_config(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.delenv("HTASK_RECIPES", raising=False)


def test_builtin_skills_without_user_folders() -> None:
    library = load_library()
    assert {"tea", "sandwich", "coffee"} <= set(library.recipes) and library.folders == [] and library.notes == []


def test_user_folders_add_and_override_in_priority_order(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first, second = tmp_path / "first", tmp_path / "second"
    _recipe(first, "tea", "My tea")
    _recipe(second, "tea", "Second tea")
    _recipe(second, "lemonade", "Make lemonade")
    config = tmp_path / "config" / "htask" / "recipes"
    _recipe(config, "cocoa", "Make cocoa")
    monkeypatch.setenv("HTASK_RECIPES", str(second))
    notes: list[str] = []
    library = load_library([first], notify=notes.append)
    assert library.folders == [first, second, config]
    assert library.recipes["tea"].name == "My tea"  # --recipes beats $HTASK_RECIPES
    assert {"lemonade", "cocoa", "sandwich"} <= set(library.recipes)
    assert notes == [f"skill 'tea' from {first / 'tea.yaml'} replaces the built-in one"]
    assert library.find_recipe("lemonade").name == "Make lemonade"
    with pytest.raises(InvalidInput, match="did you mean 'lemonade'"):
        library.find_recipe("lemonad")


def test_user_scenes_and_bad_folders(tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    (folder / "scenes").mkdir(parents=True)
    (folder / "scenes" / "kitchen.yaml").write_text((REPO / "recipes" / "scenes" / "table-2.yaml").read_text())
    library = load_library([folder])
    assert library.resolve_scene("kitchen").name == library.resolve_scene("table-2").name
    assert "kitchen" in library.scene_names() and "table-1" in library.scene_names()
    with pytest.raises(InvalidInput, match="no scene file or scene named 'kitchn'.*kitchen"):
        library.resolve_scene("kitchn")
    with pytest.raises(InvalidInput, match="not a folder"):
        search_folders([tmp_path / "missing"])


def test_a_broken_user_recipe_is_reported_with_its_position(tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    _recipe(folder, "lemonade", "Make lemonade")
    _recipe(folder, "lemonade", "Again", file="again.yaml")
    (folder / "broken.yaml").write_text("htask_format: 1\nskill: [x\n")
    with pytest.raises(InvalidInput) as raised:
        load_library([folder])
    lines = raised.value.diagnostics
    assert any(line.startswith(f"{folder / 'broken.yaml'}:3:1: error: YAML syntax") for line in lines)
    assert any("duplicate skill id 'lemonade'" in line for line in lines)
