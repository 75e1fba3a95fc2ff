"""``htask analyze TEXT`` and ``htask score``: the lingual-perception and similarity stages.

``score`` prints the paper's Table 1 layout: one row per word, one column per
item category, the best item of each row in bold (and marked ``*`` so plain
text shows it too).  It is on the cold-start path, so it imports neither NLTK
nor SciPy unless ``--measure ppr`` needs them.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from htask.cli.options import check_measure, json_option, measure_option, recipes_option, scene_option, store_option
from htask.cli.output import emit_json, note
from htask.core.errors import InvalidInput
from htask.core.reading import clean_text

if TYPE_CHECKING:
    from htask.ontology.similarity import ScoreTable

DEFAULT_WORDS = ("hot", "hungry", "thirst", "sandwich", "drink", "food", "burger", "coffee", "cold")
DEFAULT_ITEMS = ("bread", "cheese", "cup", "lettuce", "meat", "sugar", "tea", "teapot")
MAX_TERMS = 5000


def split_list(text: str | None, option: str) -> list[str] | None:
    """``a,b,c`` -> ``[a, b, c]``; empty entries are an error, duplicates are dropped."""
    if text is None:
        return None
    text, replaced = clean_text(text)
    if replaced:
        note(f"htask: note: {option}: {replaced} undecodable byte(s) replaced with U+FFFD")
    parts = [p.strip() for p in text.split(",")]
    if not parts or any(not p for p in parts):
        raise InvalidInput(f"{option} takes a comma-separated list of words, e.g. {option} tea,cup")
    if any(any(ord(c) < 32 for c in p) for p in parts):
        raise InvalidInput(f"{option}: words may not contain control characters")
    if len(parts) > MAX_TERMS:
        raise InvalidInput(f"{option}: at most {MAX_TERMS} words, got {len(parts)}")
    return list(dict.fromkeys(parts))


def open_store(location: str | None):  # noqa: ANN201 - SemanticMemory, imported lazily
    """Open the store for a command, building the default one first if none exists (progress on stderr)."""
    from htask.cli.progress import ProgressBar, show_stages
    from htask.ontology.store import open_memory

    show_stages()  # the walk graph and background of a new store take seconds: say so
    with ProgressBar() as bar:
        return open_memory(location, notify=note, progress=bar)


def format_table(table: "ScoreTable", rich: bool = True) -> list[str]:
    """The table as fixed-width lines; the best cell of a row ends in ``*`` (bold with ``rich``).

    Fixed width rather than a rich Table so that the text is the same on any
    terminal width (it is compared with golden files).
    """
    from rich.markup import escape

    first = max([len("word")] + [len(r.word) + (10 if r.unknown else 0) for r in table.rows])
    widths = [max(len(i), 7) for i in table.items]
    header = "word".ljust(first) + "".join("  " + escape(i).rjust(w) for i, w in zip(table.items, widths))
    lines = [f"Similarity ({table.measure})", header if rich else header]
    for row in table.rows:
        name = row.word + (" (unknown)" if row.unknown else "")
        cells = []
        for item, width in zip(table.items, widths):
            score = row.scores[item]
            text = "?" if score is None else f"{score:.4f}"
            text = (text + ("*" if item == row.best else " ")).rjust(width + 1)
            if rich and item == row.best:
                text = f"[bold]{text}[/bold]"
            cells.append(" " + text)
        lines.append((escape(name) if rich else name).ljust(first) + "".join(cells))
    if table.unknown_items:
        lines.append(f"not in the semantic memory: {', '.join(table.unknown_items)}")
    return lines


def render_table(table: "ScoreTable") -> None:
    """Print a score table on stdout (bold best items on a terminal, ``*`` everywhere)."""
    from htask.cli.output import stdout

    for line in format_table(table):
        stdout.print(line, highlight=False)


def analyze_command(
    text: str = typer.Argument(..., help="The utterance, e.g. \"I am thirsty\"."),
    store: str | None = store_option(),
    as_json: bool = json_option(),
) -> None:
    """Tokens, part-of-speech tags, content words and lemmas of an utterance."""
    from htask.ontology.analysis import analyze, clean_utterance

    clean_utterance(text)  # an empty or over-long remark is refused before a store is opened
    open_store(store)  # lemmas and senses come from the store's WordNet (NLTK's reader takes seconds to open)
    result = analyze(text)
    if as_json:
        emit_json(result.to_json())
        return
    from htask.cli.output import stdout

    stdout.print(" ".join(f"{t.text}/{t.tag}" for t in result.tokens), markup=False)
    for w in result.words:
        extra = f" (also {', '.join(w.terms[1:])})" if len(w.terms) > 1 else ""
        stdout.print(f"{w.text}: lemma {w.lemma}, {w.pos}{extra}", markup=False)
    for line in result.notes:
        stdout.print(line, markup=False)


def score_command(
    scene: str | None = scene_option("Scene file or built-in scene name; its item categories are the columns."),
    words: str | None = typer.Option(None, "--words", help="Comma-separated rows (default: the paper's nine words)."),
    items: str | None = typer.Option(None, "--items", help="Comma-separated columns (overrides the scene's)."),
    measure: str = measure_option(),
    store: str | None = store_option(),
    as_json: bool = json_option(),
    recipes: list[Path] | None = recipes_option(),
) -> None:
    """The paper's similarity table: words x scene items, best item of each row marked."""
    from htask.ontology.similarity import Scorer

    check_measure(measure)
    rows = split_list(words, "--words") or list(DEFAULT_WORDS)
    columns = split_list(items, "--items")
    if columns is None:
        if scene is not None:
            from htask.recipes.library import load_library

            columns = load_library(recipes or []).resolve_scene(scene).categories
        else:
            columns = list(DEFAULT_ITEMS)
    memory = open_store(store)
    table = Scorer(memory, measure).table(rows, columns)
    if as_json:
        emit_json(table.to_json())
    else:
        render_table(table)


def register(app: typer.Typer) -> None:
    app.command("analyze")(analyze_command)
    app.command("score")(score_command)
