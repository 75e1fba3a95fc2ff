"""Where skills and scenes come from: the user's folders first, then the built-in ones.

A person teaching the robot a skill must not have to edit the installed
package, so recipes and scenes are looked up in, in order:

1. each folder given with ``--recipes DIR`` (repeatable), in the order given;
2. the folders of ``$HTASK_RECIPES`` (separated like ``PATH``);
3. the user's config folder, ``<platformdirs user config dir>/htask/recipes``
   (``~/.config/htask/recipes`` on Linux), when it exists;
4. the recipes and scenes shipped with htask.

A folder holds recipe files (``*.yaml``) and, optionally, a ``scenes/``
folder of scene files.  The first folder that defines a skill id wins: a user
recipe with the skill id of a built-in one replaces it, with a note saying so;
two recipes of one skill id in the same folder are an error, as they are among
the built-in ones.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core.errors import InvalidInput
from htask.core.sourcefile import did_you_mean
from htask.recipes.loader import load_builtin_recipes, load_recipe, load_recipes, looks_like_path
from htask.recipes.tree import SkillTree

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.scene import Scene

ENV_VAR = "HTASK_RECIPES"


def user_config_folder() -> Path:
    import platformdirs

    return Path(platformdirs.user_config_dir("htask")) / "recipes"


def search_folders(extra: Sequence[Path | str] = ()) -> list[Path]:
    """The user folders to search, highest priority first (the built-in recipes come after them)."""
    folders = [Path(p).expanduser() for p in extra]
    env = os.environ.get(ENV_VAR, "")
    folders += [Path(p).expanduser() for p in env.split(os.pathsep) if p.strip()]
    config = user_config_folder()
    if config.is_dir():
        folders.append(config)
    for folder in folders[: len(extra)]:  # folders named on the command line must exist
        if not folder.is_dir():
            raise InvalidInput(f"--recipes {folder}: not a folder")
    return list(dict.fromkeys(f for f in folders if f.is_dir()))


@dataclass
class Library:
    """The skills and scenes a command can use, and where each came from."""

    folders: list[Path]
    recipes: dict[str, SkillTree]
    notes: list[str] = field(default_factory=list)  # e.g. which built-in skill a user recipe replaced

    def find_recipe(self, skill_or_path: str) -> SkillTree:
        """A recipe given as a file path, or as a skill id of this library."""
        if looks_like_path(skill_or_path):
            return load_recipe(skill_or_path)
        if skill_or_path in self.recipes:
            return self.recipes[skill_or_path]
        raise InvalidInput(f"no recipe file or skill named '{skill_or_path}'"
                           f"{did_you_mean(skill_or_path, self.recipes)}; skills: {', '.join(sorted(self.recipes))}")

    def scene_path(self, name: str) -> Path | None:
        """The user scene file ``<folder>/scenes/<name>.yaml`` of the first folder that has one."""
        for folder in self.folders:
            candidate = folder / "scenes" / f"{name}.yaml"
            if candidate.is_file():
                return candidate
        return None

    def resolve_scene(self, name_or_path: str | None) -> Scene:
        """A scene given as a file path, a user scene's name, or a built-in scene's name (default ``table-1``)."""
        from htask.recipes.scene import builtin_scene_names, load_scene, resolve_scene

        if name_or_path is None or looks_like_path(name_or_path):
            return resolve_scene(name_or_path)
        found = self.scene_path(name_or_path)
        if found is not None:
            return load_scene(found)
        if name_or_path in builtin_scene_names():
            return resolve_scene(name_or_path)
        raise InvalidInput(f"no scene file or scene named '{name_or_path}'"
                           f"{did_you_mean(name_or_path, self.scene_names())}; scenes: {', '.join(self.scene_names())}")

    def scene_names(self) -> list[str]:
        from htask.recipes.scene import builtin_scene_names

        names = set(builtin_scene_names())
        for folder in self.folders:
            names.update(p.stem for p in (folder / "scenes").glob("*.yaml"))
        return sorted(names)


def load_library(extra: Sequence[Path | str] = (), notify: Callable[[str], None] | None = None) -> Library:
    """Every skill: user folders' recipes over the built-in ones (each folder validated as a whole)."""
    folders = search_folders(extra)
    builtin = load_builtin_recipes()
    recipes: dict[str, SkillTree] = {}
    notes: list[str] = []
    for folder in folders:
        paths = sorted(p for p in folder.glob("*.yaml") if p.is_file())
        for skill, tree in load_recipes(paths).items() if paths else ():
            if skill in recipes:
                continue  # an earlier folder defines it
            recipes[skill] = tree
            if skill in builtin:
                notes.append(f"skill '{skill}' from {tree.source} replaces the built-in one")
    for skill, tree in builtin.items():
        recipes.setdefault(skill, tree)
    if notify is not None:
        for line in notes:
            notify(line)
    return Library(folders=folders, recipes=recipes, notes=notes)

