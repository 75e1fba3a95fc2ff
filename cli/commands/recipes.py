"""Commands about recipe files: ``validate-recipe``, ``schema`` and ``tree``.

For ``validate-recipe`` the problems *are* the result, so they go to stdout (one
``path:line:col: error: message`` line each, or one JSON document with
``--json``); the summary goes to stderr, and the exit code says whether every
file was valid.
"""

from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import Any

import typer

from htask.cli.options import json_option, recipes_option
from htask.cli.output import emit_json, note
from htask.core.errors import InvalidInput


class TreeFormat(str, Enum):
    text = "text"
    infix = "infix"
    dot = "dot"
    mermaid = "mermaid"
    json = "json"


def _check_files(files: list[Path]) -> list[tuple[str, list[Any]]]:
    """(path, problems) per file, including duplicate skill ids across the valid ones."""
    from htask.recipes.loader import duplicate_skills, read_recipe

    reports: list[tuple[str, list[Any]]] = []
    owner: dict[int, list[Any]] = {}
    trees = []
    for path in files:
        tree, problems = read_recipe(path)
        reports.append((str(path), problems))
        if tree is not None:
            trees.append(tree)
            owner[id(tree)] = problems
    for tree, problem in duplicate_skills(trees):
        owner[id(tree)].append(problem)
    return reports


def validate_recipe(
    files: list[Path] = typer.Argument(..., help="Recipe files to check.", show_default=False),
    as_json: bool = json_option("Print one JSON document instead of problem lines."),
) -> None:
    """Check recipe files completely: one [bold]path:line:col: error: message[/] line per problem."""
    reports = _check_files(files)
    if as_json:
        emit_json({"files": [
            {"path": path, "valid": not problems,
             "problems": [{"line": p.position.line, "col": p.position.col, "message": p.message} for p in problems]}
            for path, problems in reports
        ]})
    else:
        for _, problems in reports:
            for problem in problems:
                sys.stdout.write(f"{problem}\n")
        sys.stdout.flush()
    bad = [problems for _, problems in reports if problems]
    if bad:
        count = sum(len(problems) for problems in bad)
        raise InvalidInput(f"{len(bad)} of {len(reports)} recipe file(s) invalid, {count} problem(s)")
    note(f"{len(reports)} recipe file(s) valid")


def schema(
    output: Path | None = typer.Option(None, "--output", "-o", help="Write the schema to this file instead."),
    as_json: bool = json_option("The schema is one JSON document either way; with --json an error is one too."),
) -> None:
    """Print the recipe JSON Schema (draft 2020-12), generated from the node registry."""
    from htask.recipes.schema_gen import schema_text

    text = schema_text()
    if output is None:
        sys.stdout.write(text)
        return
    from htask.core.writing import atomic_output, check_output_path

    check_output_path(output, "--output")
    with atomic_output(output, "the schema") as stream:  # whole or not at all
        stream.write(text)
    note(f"wrote {output}")


def tree(
    recipe: str = typer.Argument(..., help="A built-in skill id (tea) or a recipe file path."),
    fmt: TreeFormat = typer.Option(TreeFormat.text, "--format", "-f", help="How to draw the tree."),
    as_json: bool = json_option("Same as --format json."),
    recipes: list[Path] | None = recipes_option(),
) -> None:
    """Show a recipe's task tree: text, the paper's infix notation, Graphviz dot, Mermaid, or JSON."""
    from htask.recipes.library import load_library
    from htask.recipes.render import RENDERERS

    skill_tree = load_library(recipes or [], notify=note).find_recipe(recipe)
    chosen = TreeFormat.json if as_json else fmt
    sys.stdout.write(RENDERERS[chosen.value](skill_tree))
    sys.stdout.flush()


def register(app: typer.Typer) -> None:
    app.command("validate-recipe")(validate_recipe)
    app.command("schema")(schema)
    app.command("tree")(tree)
