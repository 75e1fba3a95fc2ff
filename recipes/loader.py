"""Recipe files in, skill trees out: the public entry points for everything else.

``validate_recipe_file`` reports; ``load_recipe`` validates completely and then
compiles, or raises :class:`InvalidInput` carrying every problem line.  The
built-in recipes ship as package data (``htask.recipes/*.yaml``); their skill
ids must be unique, because a skill id is how the rest of htask names a skill.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path

from htask.core.errors import InvalidInput
from htask.core.sourcefile import Diagnostic, SourceError, did_you_mean, read_yaml
from htask.recipes.compiler import compile_document
from htask.recipes.tree import SkillTree
from htask.recipes.validate import check_document


def read_recipe(path: Path | str) -> tuple[SkillTree | None, list[Diagnostic]]:
    """The compiled tree, or None and every problem; never raises for bad input."""
    try:
        doc = read_yaml(path)
    except SourceError as exc:
        return None, [exc.diagnostic]
    problems = check_document(doc)
    if problems:
        return None, problems
    return compile_document(doc), []


def validate_recipe_file(path: Path | str) -> list[Diagnostic]:
    """Every problem in the recipe file at ``path`` (empty when it is valid); never raises for bad input."""
    return read_recipe(path)[1]


def load_recipe(path: Path | str) -> SkillTree:
    """Validate and compile one recipe file; raise :class:`InvalidInput` listing every problem."""
    tree, problems = read_recipe(path)
    if tree is None:
        raise InvalidInput(f"{path}: {len(problems)} problem(s) in recipe", [str(p) for p in problems])
    return tree


def builtin_recipe_paths() -> list[Path]:
    """The recipe files shipped with htask, sorted by file name."""
    folder = resources.files("htask.recipes")
    return sorted(Path(str(p)) for p in folder.iterdir() if p.name.endswith(".yaml"))


def duplicate_skills(trees: list[SkillTree]) -> list[tuple[SkillTree, Diagnostic]]:
    """Each recipe whose skill id an earlier one already uses, with the problem to report.

    The same file given twice is one recipe, not a duplicate.
    """
    first: dict[str, Path] = {}
    found = []
    for tree in trees:
        where = Path(tree.source).resolve()
        if tree.skill not in first:
            first[tree.skill] = where
        elif first[tree.skill] != where:
            problem = read_yaml(tree.source).error(("skill",), f"duplicate skill id '{tree.skill}' (also in {first[tree.skill]})")
            found.append((tree, problem))
    return found


def load_recipes(paths: list[Path]) -> dict[str, SkillTree]:
    """Load several recipes as one set: every file's problems, and duplicate skill ids, at once."""
    trees: list[SkillTree] = []
    lines: list[str] = []
    for path in paths:
        tree, problems = read_recipe(path)
        lines.extend(str(p) for p in problems)
        if tree is not None:
            trees.append(tree)
    lines.extend(str(problem) for _, problem in duplicate_skills(trees))
    if lines:
        raise InvalidInput(f"{len(lines)} problem(s) in recipes", lines)
    return {tree.skill: tree for tree in trees}


@lru_cache(maxsize=1)
def _builtin() -> tuple[tuple[str, SkillTree], ...]:
    return tuple(load_recipes(builtin_recipe_paths()).items())


def load_builtin_recipes() -> dict[str, SkillTree]:
    """Skill id -> compiled tree for every built-in recipe (cached; trees are immutable)."""
    return dict(_builtin())


def looks_like_path(text: str) -> bool:
    return text.endswith((".yaml", ".yml")) or "/" in text or Path(text).exists()


def find_recipe(skill_or_path: str) -> SkillTree:
    """A recipe given as a file path or as the skill id of a built-in recipe."""
    if looks_like_path(skill_or_path):
        return load_recipe(skill_or_path)
    recipes = load_builtin_recipes()
    if skill_or_path in recipes:
        return recipes[skill_or_path]
    raise InvalidInput(f"no recipe file or built-in skill named '{skill_or_path}'"
                       f"{did_you_mean(skill_or_path, recipes)}; built-in skills: {', '.join(sorted(recipes))}")
